#pragma once
// The seed scene's across-the-wall query, shared by the planning tests: from the tool 0.2 m above the block
// stacks to the tool 0.2 m above the destination (both pointing down, right-shoulder elbow-up branch).

#include <cmath>
#include <cstdint>
#include <memory>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/common/data_paths.h"
#include "puma_blocks/common/types.h"
#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/planning/motion_planner.h"
#include "puma_blocks/scenario/scenario.h"

namespace puma_blocks::testing_support {

inline JointVector degrees(double a, double b, double c, double d, double e, double f) {
  const double k = M_PI / 180.0;
  return {a * k, b * k, c * k, d * k, e * k, f * k};
}

inline JointVector aboveBlocks() { return degrees(85.289333963, 49.510059074, -176.220683043, 0, -53.289376031, -94.710666037); }
inline JointVector aboveDestination() {
  return degrees(124.931443043, 45.608418954, -168.993444429, 0, -56.614974525, -55.068556957);
}

/// One motion planned the way a task's transfers are, in short: the straight motion first, then 120 via-point
/// candidates a spread, 20 partial shortcuts; waypoints only.
inline PlanOptions viaPointOptions(std::uint64_t seed) {
  PlanOptions o;
  o.seed = seed;
  o.interpolate = false;
  o.direct_first = true;
  o.via_points = 120;
  o.partial_shortcuts = 20;
  return o;
}

/// The across-the-wall query planned with RRTConnect (seed 3), waypoints only: a path with corners round the wall,
/// for the blend tests (blended wide, its arcs clip the wall; its polyline does not).
inline PlanResult roundTheWall(const std::shared_ptr<const CollisionChecker>& checker) {
  PlanOptions plan;
  plan.seed = 3;
  plan.interpolate = false;
  return planMotion(checker, aboveBlocks(), aboveDestination(), plan);
}

/// The shipped seed-5 scenario's checker (loaded from its YAML, as `bench` and `plan` load it), built once.
inline std::shared_ptr<const CollisionChecker> seedScenarioChecker() {
  static const Scenario scenario = loadScenario(dataPath("scenarios/seed-5-two-stacks.yaml"));
  static const auto robot = std::make_shared<const RobotModel>(RobotModel::fromUrdfFile(scenario.urdf));
  static const auto checker = std::make_shared<const CollisionChecker>(
      robot, scenario, WorldState::initial(scenario), SelfCollisionMatrix::load(SelfCollisionMatrix::defaultPath()));
  return checker;
}

}  // namespace puma_blocks::testing_support
