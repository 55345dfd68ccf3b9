#pragma once
// The convenience layer for integrators: everything a scenario needs loaded in one call, with the files
// shipped with the package as defaults. Thin wrappers over RobotModel, loadScenario, SelfCollisionMatrix and
// loadKinematicLimits; nothing here that those cannot do.

#include <memory>
#include <string>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/scenario/scenario.h"
#include "puma_blocks/task/task_solver.h"
#include "puma_blocks/trajectory/kinematic_limits.h"

namespace puma_blocks {

/// \brief A loaded scenario with its robot, the robot's self-collision matrix and its joint speed limits:
/// the inputs of solveTask() and of a CollisionChecker.
///
/// A plain value; the robot is shared and immutable, so copies are cheap and may be used from several threads.
struct Workcell {
  Scenario scenario;                         ///< the scene and task, world frame, metres
  std::shared_ptr<const RobotModel> robot;   ///< the arm the scenario names (never null after loadWorkcell)
  SelfCollisionMatrix self_collision;        ///< link pairs never checked against each other
  KinematicLimits limits;                    ///< joint velocity / acceleration limits for timing
};

/// \brief Reads and checks a URDF into a shared, immutable model (what CollisionChecker and solveTask take).
/// \param urdf_path a URDF file; default: the Puma 560 shipped with the package (defaultUrdfPath()).
/// \throws InputError naming the file and the problem. Thread safe.
std::shared_ptr<const RobotModel> loadRobot(const std::string& urdf_path = defaultUrdfPath());

/// \brief The shipped self-collision matrix (SelfCollisionMatrix::defaultPath()), validated against `robot`.
/// \throws InputError naming the file and the entry. Thread safe.
SelfCollisionMatrix loadSelfCollisionMatrix(const RobotModel& robot);

/// \brief Loads a scenario file, the robot it names (its `robot.urdf`, else the shipped Puma 560), the shipped
/// self-collision matrix and the shipped joint limits (defaultLimitsPath()). The scenario's planner is checked
/// with its parameters and renamed to its name in plannerNames() (OMPL's own, "RRTConnect", are taken too).
/// \param scenario_path a scenario YAML file (see loadScenario() for the format).
/// \throws InputError for any invalid file, with the same message the CLI prints. Thread safe.
Workcell loadWorkcell(const std::string& scenario_path);

/// \brief A collision checker for the workcell's scene with the blocks where the scenario puts them
/// (WorldState::initial), shared so that planMotion() can hold it.
/// \throws InputError if the workcell has no robot. Thread safe.
std::shared_ptr<const CollisionChecker> makeCollisionChecker(const Workcell& workcell);

/// \brief Task options for the workcell: the scenario's planner settings (planner, parameters, time limit per
/// transfer, seed) and the workcell's joint limits; every other field at its TaskOptions default.
TaskOptions defaultTaskOptions(const Workcell& workcell);

}  // namespace puma_blocks
