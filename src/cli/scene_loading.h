#pragma once
// What the scene commands (check, plan, solve, bench) share: loading a scenario with its robot, and reading
// the planner options from the command line over the scenario's defaults.

#include <memory>
#include <string>

#include "options.h"
#include "puma_blocks/api/workcell.h"
#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/planning/motion_planner.h"
#include "puma_blocks/scenario/scenario.h"

namespace puma_blocks::cli {

/// A loaded scenario, the robot it names, its self-collision matrix and joint limits: the library's Workcell.
using Scene = Workcell;

/// Loads the workcell of the scenario named by the positional "scenario" argument (loadWorkcell).
/// \throws UsageError when absent.
Scene loadScene(const po::variables_map& vm);

/// Planner, parameters, time limit, seed and state checker: the command line's where given, else the scenario's.
/// Checks the planner name and parameters (UsageError listing the valid ones) and the time limit (> 0).
PlanOptions planOptionsFrom(const po::variables_map& vm, const Scene& scene);

/// The state checker named by --checker (fcl or spheres). \throws UsageError for another name.
StateChecker checkerFrom(const po::variables_map& vm);

/// The help line of --checker, the same for plan, solve and bench.
inline const char* kCheckerHelp =
    "how planners check motions: spheres (a conservative sphere model, 8 states at a time with AVX2, FCL "
    "confirming what it calls colliding: the same answers and paths) or fcl (FCL with conservative advancement)";

/// UsageError naming the option and the joint when q is outside the robot's limits.
void requireWithinLimits(const RobotModel& robot, const JointVector& q, const std::string& option);

/// "abitstar, aitstar, ..." for help texts.
std::string joinedPlannerNames();

}  // namespace puma_blocks::cli
