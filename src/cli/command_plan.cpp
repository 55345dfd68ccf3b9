// puma-blocks plan: one collision-free joint-space motion on a scenario's scene, with any OMPL planner.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>

#include <nlohmann/json.hpp>

#include "command.h"
#include "options.h"
#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/planning/motion_planner.h"
#include "puma_blocks/planning/planner_registry.h"
#include "scene_loading.h"

namespace puma_blocks::cli {

namespace {

nlohmann::json pathJson(const std::vector<JointVector>& path) {
  nlohmann::json out = nlohmann::json::array();
  for (const JointVector& q : path) out.push_back(q);
  return out;
}

void printText(const PlanResult& r, const PlanOptions& o) {
  std::printf("status: %s\nplanner: %s\nplanning time: %.6f s (simplification %.6f s)\npath length: %.6f rad\n"
              "waypoints: %zu, interpolated states: %zu (max %.4f m of motion between states)\n"
              "validity checks: %llu (%s), motion checks: %llu\n",
              toString(r.status), o.planner.c_str(), r.planning_time, r.simplify_time, r.path_length,
              r.waypoints.size(), r.dense.size(), o.max_step, static_cast<unsigned long long>(r.validity_checks),
              toString(o.checker), static_cast<unsigned long long>(r.motion_checks));
  if (!r.message.empty()) std::printf("reason: %s\n", r.message.c_str());
  if (!r.waypoints.empty()) std::printf("path (waypoints, rad):\n");
  for (const JointVector& q : r.waypoints)
    std::printf("  %10.6f %10.6f %10.6f %10.6f %10.6f %10.6f\n", q[0], q[1], q[2], q[3], q[4], q[5]);
}

}  // namespace

int runPlan(const std::vector<std::string>& args) {
  po::options_description options("Options");
  options.add_options()
      ("help", "show this help")
      ("from", po::value<std::vector<double>>()->multitoken(), "start configuration Q1..Q6")
      ("to", po::value<std::vector<double>>()->multitoken(), "goal configuration Q1..Q6")
      ("deg", "joint values are in degrees (default radians)")
      ("planner", po::value<std::string>(), "OMPL planner name (default: the scenario's, else rrtconnect)")
      ("param", po::value<std::vector<std::string>>()->composing(), "planner parameter K=V (repeatable)")
      ("time-limit", po::value<double>(), "planning time limit in seconds (default: the scenario's)")
      ("seed", po::value<std::uint64_t>(), "random seed (default: the scenario's)")
      ("no-simplify", "keep the planner's raw path (no shortcutting)")
      ("attempts", po::value<int>(), "planner runs, each simplified, the shortest path kept (default 1)")
      ("threads", po::value<long>()->default_value(0),
       "threads the attempts run on side by side (0: one a core, at most 4); the path is the same with any")
      ("checker", po::value<std::string>()->default_value("spheres"), kCheckerHelp)
      ("margin", numberDefaulting(PlanOptions{}.max_step / 2.0),
       "clearance kept from the obstacles, the table and the blocks, m; at least half the motion resolution "
       "(0.0025) makes the checks every 5 mm prove the whole motion free (0: the shapes as they are)")
      ("json", "print the result as JSON")
      ("scenario", po::value<std::string>(), "scenario file");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  const po::variables_map vm = parseArguments(args, options, positional);
  if (vm.count("help")) {
    printCommandHelp(std::cout, "plan",
                     "SCENARIO --from Q1..Q6 --to Q1..Q6 [--deg] [--planner NAME] [--param K=V]... [--time-limit S] "
                     "[--seed N] [--attempts N] [--threads K] [--checker spheres|fcl] [--margin M] [--no-simplify] [--json]",
                     "Plans one collision-free motion on the scenario's scene (blocks where the file puts them).\n"
                     "Exit 0 solved, 1 not solved in time, 2 bad input.\nPlanners: " + joinedPlannerNames(),
                     options);
    return kExitOk;
  }
  const Scene scene = loadScene(vm);
  const bool deg = vm.count("deg") > 0;
  const JointVector from = jointVectorFrom(vm, "from", deg);
  const JointVector to = jointVectorFrom(vm, "to", deg);
  requireWithinLimits(*scene.robot, from, "--from");
  requireWithinLimits(*scene.robot, to, "--to");
  PlanOptions plan = planOptionsFrom(vm, scene);
  plan.attempt_threads = threadsFrom(vm);
  CollisionOptions margin;
  margin.padding = vm["margin"].as<double>();
  if (!(std::isfinite(margin.padding) && margin.padding >= 0.0))
    throw UsageError("--margin: expected a distance >= 0 in metres, got " + std::to_string(margin.padding));
  auto checker = std::make_shared<const CollisionChecker>(scene.robot, scene.scenario, WorldState::initial(scene.scenario),
                                                          scene.self_collision, margin);
  const PlanResult result = planMotion(checker, from, to, plan);
  if (result.status == PlanResult::Status::InvalidStart || result.status == PlanResult::Status::InvalidGoal) {
    std::cerr << "puma-blocks plan: error: " << result.message;
    if (margin.padding > 0.0 && result.message.find("joint limits") == std::string::npos)
      std::cerr << " (within the " << margin.padding * 1e3 << " mm margin; --margin 0 tests the shapes as they are)";
    std::cerr << "\n";
    return kExitBadInput;
  }
  if (vm.count("json")) {
    nlohmann::json out = {{"status", toString(result.status)},
                          {"planner", plan.planner},
                          {"seed", plan.seed},
                          {"checker", toString(plan.checker)},
                          {"planning_time_s", result.planning_time},
                          {"simplify_time_s", result.simplify_time},
                          {"path_length", result.path_length},
                          {"states", result.dense.size()},
                          {"validity_checks", result.validity_checks},
                          {"motion_checks", result.motion_checks},
                          {"message", result.message},
                          {"waypoints", pathJson(result.waypoints)},
                          {"path", pathJson(result.dense)}};
    std::cout << out.dump() << "\n";
  } else {
    printText(result, plan);
  }
  return result.solved() ? kExitOk : kExitNotSolved;
}

}  // namespace puma_blocks::cli
