#pragma once
// Shared by the end-to-end task tests: a seed scene loaded with its robot, matrix and options, and the checks
// every solved task must pass (tower built, limits respected, grasps and releases at rest, back home).

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/common/data_paths.h"
#include "puma_blocks/model/forward_kinematics.h"
#include "puma_blocks/scenario/scenario.h"
#include "puma_blocks/task/grasp_candidates.h"
#include "puma_blocks/task/task_solver.h"
#include "puma_blocks/trajectory/limit_check.h"

namespace puma_blocks::test {

struct Fixture {
  Scenario scenario;
  std::shared_ptr<const RobotModel> robot;
  SelfCollisionMatrix matrix;
  TaskOptions options;
};

inline Fixture load(const std::string& name, const std::string& planner = "rrtconnect", std::uint64_t seed = 1) {
  Fixture f;
  f.scenario = loadScenario(dataPath("scenarios/" + name + ".yaml"));
  f.robot = std::make_shared<const RobotModel>(RobotModel::fromUrdfFile(f.scenario.urdf));
  f.matrix = SelfCollisionMatrix::load(SelfCollisionMatrix::defaultPath());
  f.options.plan.planner = planner;
  f.options.plan.seed = seed;
  f.options.plan.time_limit = 5.0;
  f.options.limits = loadKinematicLimits(defaultLimitsPath());
  return f;
}

inline void expectTowerBuilt(const Fixture& f, const TaskResult& r) {
  const double h = f.scenario.block_height;
  for (std::size_t k = 0; k < f.scenario.goal->tower.size(); ++k) {
    const int b = f.scenario.blockIndex(f.scenario.goal->tower[k]);
    const Eigen::Vector3d want(f.scenario.goal->at.x(), f.scenario.goal->at.y(), f.scenario.tableTop() + h * (0.5 + k));
    EXPECT_LT((r.final_positions[static_cast<std::size_t>(b)] - want).norm(), 1e-9) << f.scenario.goal->tower[k];
  }
}

inline void expectTrajectorySound(const Fixture& f, const TaskResult& r) {
  ASSERT_FALSE(r.trajectory.points.empty());
  const LimitCheck check = checkLimits(r.trajectory, f.options.limits, 1e-3);
  EXPECT_TRUE(check.ok()) << "limits exceeded or not at rest at a span end";
  // Every move attaches and detaches its block once, in that order, at instants where the arm is at rest.
  ASSERT_EQ(r.events.size(), 2 * r.moves.size());
  for (std::size_t i = 0; i < r.events.size(); i += 2) {
    EXPECT_EQ(r.events[i].kind, "attach");
    EXPECT_EQ(r.events[i + 1].kind, "detach");
    EXPECT_EQ(r.events[i].block, r.events[i + 1].block);
    EXPECT_LT(r.events[i].t, r.events[i + 1].t);
    for (double t : {r.events[i].t, r.events[i + 1].t}) {
      const TrajectoryPoint p = r.trajectory.at(t);
      for (double v : p.qd) EXPECT_NEAR(v, 0.0, 1e-9) << "not at rest at a grasp or release, t = " << t;
    }
  }
  // The trajectory starts and ends at the start configuration (the arm returns home).
  const JointVector start = f.scenario.startConfiguration();
  for (std::size_t j = 0; j < kDof; ++j) {
    EXPECT_NEAR(r.trajectory.points.front().q[j], start[j], 1e-9);
    EXPECT_NEAR(r.trajectory.points.back().q[j], start[j], 1e-9);
  }
}

// At every grasp and release the tool, placed by the URDF's chain (not the DH kinematics the IK inverts), holds the
// block upright at the move's pick or place, as the move's grasp kind says.
inline void expectBlocksHeldAsReported(const Fixture& f, const TaskResult& r) {
  ASSERT_EQ(r.events.size(), 2 * r.moves.size());
  const Pose base = f.scenario.basePose();
  for (std::size_t k = 0; k < r.moves.size(); ++k) {
    const MoveRecord& m = r.moves[k];
    const std::optional<GraspKind> kind = graspKindNamed(m.grasp);
    ASSERT_TRUE(kind) << m.grasp;
    for (const TaskEvent* e : {&r.events[2 * k], &r.events[2 * k + 1]}) {
      EXPECT_EQ(e->block, m.block);
      LinkPoses poses;
      computeLinkPoses(*f.robot, r.trajectory.at(e->t).q, poses);
      const Pose tool = base * poses.pose[static_cast<std::size_t>(f.robot->toolLink())];
      const Eigen::Vector3d& centre = e == &r.events[2 * k] ? m.from : m.to;
      EXPECT_LT((e->position - centre).norm(), 1e-9);
      const Pose held = tool * heldInTool(*kind);
      EXPECT_LT((held.translation() - centre).norm(), 1e-6) << "move " << k + 1 << " " << e->kind;
      EXPECT_GT(std::abs(held.linear().col(2).z()), 1.0 - 1e-6) << "move " << k + 1 << ": block not upright";
    }
  }
}

}  // namespace puma_blocks::test
