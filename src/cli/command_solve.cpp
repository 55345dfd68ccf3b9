// puma-blocks solve: build the scenario's goal tower with the arm.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <cmath>
#include <iostream>
#include <limits>

#include "command.h"
#include "options.h"
#include "puma_blocks/common/cancellation.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/io/atomic_file.h"
#include "puma_blocks/io/solution_writer.h"
#include "puma_blocks/io/viewer_html.h"
#include "puma_blocks/model/inverse_kinematics.h"
#include "puma_blocks/task/strategy.h"
#include "puma_blocks/task/task_solver.h"
#include "puma_blocks/trajectory/kinematic_limits.h"
#include "scene_loading.h"

namespace puma_blocks::cli {

namespace {

double ratio(double duration, double bound) { return bound > 0.0 ? duration / bound : 0.0; }

void printMoves(const TaskResult& r, const TaskOptions& o) {
  std::printf("\n  #  block     from                    to                      onto      plan ms  joint rad  tool m"
              "  motion s  bound s  ratio  zoned s  ratio  clear mm  arms (pick/place)\n");
  for (const MoveRecord& m : r.moves) {
    double joint = 0.0, tool = 0.0, clearance = std::numeric_limits<double>::infinity();
    for (const MotionRecord& x : m.motions) {
      joint += x.joint_length;
      tool += x.tool_length;
      if (!isToolLine(x.kind)) clearance = std::min(clearance, x.min_clearance);
    }
    const std::string arms = m.arms.pick < 0 ? "-" : armName(m.arms.pick) + "/" + armName(m.arms.place);
    std::printf("%3d  %-8s  (%6.3f, %6.3f, %6.3f)  (%6.3f, %6.3f, %6.3f)  %-8s %7.2f %10.3f %7.3f %9.2f %8.2f %6.2f %8.2f %6.2f %9.1f  %s\n",
                m.index + 1, m.block.c_str(), m.from.x(), m.from.y(), m.from.z(), m.to.x(), m.to.y(), m.to.z(),
                m.onto.c_str(), m.planning_time_s * 1e3, joint, tool, m.duration_s, m.bound_s,
                ratio(m.duration_s, m.bound_s), m.zone_bound_s, ratio(m.duration_s, m.zone_bound_s),
                std::isfinite(clearance) ? clearance * 1e3 : 0.0, arms.c_str());
  }
  for (const MoveRecord& m : r.moves)
    if (m.margin < o.margin)
      std::printf("move %d kept a %.1f mm margin: its grasp or placement leaves no room for %.1f mm\n", m.index + 1,
                  m.margin * 1e3, o.margin * 1e3);
  if (r.home_duration_s > 0.0)
    std::printf("     home%91.2f %8.2f %6.2f %8.2f %6.2f\n", r.home_duration_s, r.home_bound_s,
                ratio(r.home_duration_s, r.home_bound_s), r.home_zone_bound_s, ratio(r.home_duration_s, r.home_zone_bound_s));
}

// The recovery's tries, when there was more than the first.
void printAttempts(const TaskResult& r) {
  if (r.attempts.size() < 2) return;
  std::printf("tried %zu ways (--task-time-limit):\n", r.attempts.size());
  for (const TaskAttempt& a : r.attempts) {
    if (a.solved)
      std::printf("  %-28s solved in %d moves (%d beyond the fewest), %.2f s\n", a.what.c_str(), a.moves,
                  a.moves - r.lower_bound, a.seconds);
    else
      std::printf("  %-28s failed at move %d, %.2f s: %s\n", a.what.c_str(), a.moves, a.seconds, a.failure.c_str());
  }
}

// Its duration against the two lower bounds, and the clearance kept.
void printMotion(const TaskResult& r, const TaskOptions& o) {
  std::printf("motion %.2f s, rest-to-rest lower bound %.2f s (%.2fx), %s timing, minimum clearance %.1f mm "
              "(margin %.1f mm)\n",
              r.duration_s, r.bound_s, ratio(r.duration_s, r.bound_s), o.timing.blend ? "blended" : "stop",
              r.min_clearance * 1e3, o.margin * 1e3);
  std::printf("lower bound with the straight zones at the grasps and releases %.2f s (%.2fx)\n", r.zone_bound_s,
              ratio(r.duration_s, r.zone_bound_s));
}

void printSummary(const TaskResult& r, const TaskOptions& o) {
  std::printf("\n%s: %zu moves (fewest possible: %d), strategy %s, planner %s, seed %llu\n",
              r.solved ? "solved" : "FAILED", r.moves.size(), r.lower_bound,
              (r.strategy.empty() ? o.strategy : r.strategy).c_str(),
              o.plan.planner.c_str(), static_cast<unsigned long long>(o.plan.seed));
  if (!r.strategy_rule.empty()) std::printf("seed rule: %s\n", r.strategy_rule.c_str());
  if (!r.solved) std::printf("reason: %s\n", r.failure.c_str());
  printAttempts(r);
  if (!r.solved && r.duration_s <= 0.0)
    std::printf("motion: none timed (the task failed before any was)\n");
  else
    printMotion(r, o);
  if (r.arm_search.solves > 0)
    std::printf("arm search: %d solves, %d arm change%s kept, motion %.2f s -> %.2f s (%+.1f %%%s)\n",
                r.arm_search.solves, r.arm_search.changes, r.arm_search.changes == 1 ? "" : "s",
                r.arm_search.initial_duration_s, r.duration_s,
                100.0 * (r.duration_s / r.arm_search.initial_duration_s - 1.0),
                o.polish > 0 ? ", the arms kept then polished" : "");
  if (o.polish > 0)
    std::printf("polish: %d transfer%s changed, %.2f s taken off their spans, %d timings in %.1f ms\n",
                r.polish.changed, r.polish.changed == 1 ? "" : "s", r.polish.saved_s, r.polish.timings,
                r.polish.time_s * 1e3);
  std::printf("planning time %.1f ms (grasps %.1f ms)\n", r.timing.planning_s * 1e3, r.timing.grasps_s * 1e3);
  std::printf("wall time %.1f ms: strategy %.2f, grasps %.1f (scenes %.1f, IK %.1f, straight segments %.1f), "
              "planning %.1f, timing %.1f, re-check %.1f (%llu bounds, %llu states, %d blends reduced)\n",
              r.timing.total_s * 1e3, r.timing.strategy_s * 1e3, r.timing.grasps_s * 1e3, r.timing.scenes_s * 1e3,
              r.timing.ik_s * 1e3, r.timing.tool_lines_s * 1e3, r.timing.planning_s * 1e3, r.timing.timing_s * 1e3,
              r.timing.check_s * 1e3, static_cast<unsigned long long>(r.recheck_bounds),
              static_cast<unsigned long long>(r.checked_states), r.blends_reduced);
}

// The outermost folder of `dir` that does not exist yet ("" when `dir` exists).
std::filesystem::path firstMissingFolder(const std::string& dir) {
  std::filesystem::path missing;
  for (std::filesystem::path p = std::filesystem::absolute(dir).lexically_normal(); !p.empty() && !std::filesystem::exists(p);
       p = p.parent_path()) {
    missing = p;
    if (p == p.parent_path()) break;
  }
  return missing;
}

// Bad input must leave no output behind, not even the folders made for it: removes `created` again if it holds
// no file (nothing is written before the solve ends).
void removeCreatedFolders(const std::filesystem::path& created) {
  if (created.empty()) return;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(created, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
    if (!it->is_directory()) return;
  std::filesystem::remove_all(created, ec);
}

/// Planner runs per transfer by default. Kept by their blended time, 2, 4 and 8 runs take the 29 scenes of
/// benchmarks/motion_quality.py from 1,467 s of motion to 1,436, 1,422 and 1,417 s (seed-5: 65.9 to 66.0, 65.9
/// and 66.1 s); side by side on two threads seed-5's solve takes 27, 37 and 56 ms instead of 22: more attempts are
/// an option.
constexpr int kSolveAttempts = 1;

TimingOptions timingFrom(const po::variables_map& vm) {
  TimingOptions t = taskTiming();
  const std::string mode = vm["timing"].as<std::string>();
  if (mode != "blend" && mode != "stop") throw UsageError("--timing: expected blend or stop, got '" + mode + "'");
  t.blend = mode == "blend";
  t.max_deviation = vm["max-deviation"].as<double>();
  if (!(std::isfinite(t.max_deviation) && t.max_deviation > 0.0))
    throw UsageError("--max-deviation: expected a positive number of radians, got " + std::to_string(t.max_deviation));
  t.dt = vm["sample-period"].as<double>();
  if (!(std::isfinite(t.dt) && t.dt >= 1e-4 && t.dt <= 1.0))
    throw UsageError("--sample-period: expected seconds in [0.0001, 1], got " + std::to_string(t.dt));
  return t;
}

}  // namespace

int runSolve(const std::vector<std::string>& args) {
  po::options_description options("Options");
  options.add_options()
      ("help", "show this help")
      ("strategy", po::value<std::string>()->default_value("optimal"), "optimal | seed | table | seed-rule (the seed report's choice between seed and table: "
       "seed when N^2 < L x B, the table's area in spot cells)")
      ("planner", po::value<std::string>(), "OMPL planner for the transfers (default: the scenario's, else rrtconnect)")
      ("param", po::value<std::vector<std::string>>()->composing(), "planner parameter K=V (repeatable)")
      ("time-limit", po::value<double>(), "planning time limit per transfer, seconds (default: the scenario's)")
      ("seed", po::value<std::uint64_t>(), "random seed (default: the scenario's)")
      ("checker", po::value<std::string>()->default_value("spheres"), kCheckerHelp)
      ("attempts", po::value<int>()->default_value(kSolveAttempts),
       "planner runs per transfer, side by side on the threads, each simplified, the fastest kept (timed blended "
       "into the tool lines it joins)")
      ("fallback-attempts", po::value<int>()->default_value(TaskOptions{}.fallback_attempts),
       "planner runs, the fastest kept, for a transfer with a single attempt that neither the straight motion nor "
       "a via point could make (1: just the one)")
      ("timing", po::value<std::string>()->default_value("blend"),
       "blend: stop only at the start, each grasp and release, and the end, corners rounded; stop: rest-to-rest "
       "at every waypoint (the old timing, for comparison)")
      ("max-deviation", numberDefaulting(kTaskMaxDeviation),
       "largest distance of a blend from the planned path, rad (joint space)")
      ("margin", numberDefaulting(TaskOptions{}.margin),
       "clearance kept from the obstacles, the table and other blocks outside the straight tool lines, m")
      ("approach-height", numberDefaulting(TaskOptions{}.approach_height),
       "length of each tool line to a grasp or release, m: the last 5 cm straight, the rest free to round into "
       "the transfer (0.06 to 0.3)")
      ("task-time-limit", numberDefaulting(TaskOptions{}.task_time_limit),
       "when geometry refuses a move, try the task again with alternatives (roomy set-aside spots, the table "
       "strategy) started within this many seconds of the start; 0: no retries")
      ("top-down-only", "grasp and place every block from above only (no side or angled grasps where that fails)")
      ("planner-only", "plan every transfer with the planner (no straight-motion or via-point try first)")
      ("compare-arms", "also plan each move with the other arm (shoulder, elbow) at the pick and the place, and "
                       "keep the faster transfers (shorter motion on most scenes with the wall, 1.5-2x the planning)")
      ("arm-search", po::value<int>()->default_value(0),
       "after solving, spend up to N more solves changing the arm (shoulder, elbow) of a pick or a place, "
       "keeping each change that shortens the motion (200 is enough for the shipped scenes); 0: none")
      ("polish", po::value<int>()->default_value(0),
       "timings each transfer may spend moving its vertices to where the blended motion is fastest (400: seed-5 "
       "3.8 % faster for about 0.1 s more); 0: none")
      ("strict-margin", "a move that cannot keep the margin fails (default: it keeps half, then none, and says so)")
      ("sample-period", numberDefaulting(TimingOptions{}.dt), "trajectory sample period, s")
      ("threads", po::value<long>()->default_value(0),
       "threads for the final re-check, the clearances and the planner attempts (--attempts), and with two or more "
       "the motions timed while the next are planned and the via-point candidates checked side by side (0: one a "
       "core, at most 4); the output is the same with any")
      ("out", po::value<std::string>(), "write DIR/solution.json and DIR/trajectory.csv")
      ("html", po::value<std::string>(), "write a self-contained 3D view of the solution (HTML) to this file")
      ("quiet", "print only the summary")
      ("scenario", po::value<std::string>(), "scenario file");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  const po::variables_map vm = parseArguments(args, options, positional);
  if (vm.count("help")) {
    printCommandHelp(std::cout, "solve",
                     "SCENARIO [--strategy optimal|seed|table|seed-rule] [--planner NAME] [--param K=V]... [--time-limit S] "
                     "[--seed N] [--attempts N] [--fallback-attempts N] [--checker spheres|fcl] [--task-time-limit S] [--top-down-only] [--planner-only] [--compare-arms] [--arm-search N] [--polish N] [--timing blend|stop] [--max-deviation R] [--margin M] "
                     "[--approach-height M] [--strict-margin] [--sample-period S] [--threads K] "
                     "[--out DIR] [--html FILE.html] [--quiet]",
                     "Builds the scenario's goal tower: decides the moves, plans every motion, times the trajectory and\n"
                     "re-checks it. Exit 0 solved, 1 not solved (the failing move is reported), 2 bad input.",
                     options);
    return kExitOk;
  }
  const Scene scene = loadScene(vm);
  TaskOptions task;
  task.strategy = vm["strategy"].as<std::string>();
  const std::vector<std::string>& names = strategyNames();
  if (std::find(names.begin(), names.end(), task.strategy) == names.end())
    throw UsageError("--strategy: expected optimal, seed, table or seed-rule, got '" + task.strategy + "'");
  task.plan = planOptionsFrom(vm, scene);
  task.timing = timingFrom(vm);
  task.margin = vm["margin"].as<double>();
  task.approach_height = vm["approach-height"].as<double>();
  task.strict_margin = vm.count("strict-margin") > 0;
  task.planner_only = vm.count("planner-only") > 0;
  task.side_grasps = vm.count("top-down-only") == 0;
  task.task_time_limit = vm["task-time-limit"].as<double>();
  if (!(std::isfinite(task.task_time_limit) && task.task_time_limit >= 0.0))
    throw UsageError("--task-time-limit: expected seconds >= 0, got " + std::to_string(task.task_time_limit));
  task.compare_arms = vm.count("compare-arms") > 0;
  task.arm_search = vm["arm-search"].as<int>();
  if (task.arm_search < 0 || task.arm_search > 100000)
    throw UsageError("--arm-search: expected a number of solves from 0 to 100000, got " + std::to_string(task.arm_search));
  task.fallback_attempts = vm["fallback-attempts"].as<int>();
  if (task.fallback_attempts < 1 || task.fallback_attempts > 64)
    throw UsageError("--fallback-attempts: expected a whole number from 1 to 64, got " +
                     std::to_string(task.fallback_attempts));
  task.polish = vm["polish"].as<int>();
  if (task.polish < 0 || task.polish > 100000)
    throw UsageError("--polish: expected a number of timings from 0 to 100000, got " + std::to_string(task.polish));
  if (!(std::isfinite(task.margin) && task.margin >= 0.0))
    throw UsageError("--margin: expected a distance >= 0 in metres, got " + std::to_string(task.margin));
  // At least a centimetre above the straight zone: the corner into the transfer is rounded within the part above.
  if (!(task.approach_height >= task.straight_height + 0.01 - 1e-9 && task.approach_height <= 0.3))
    throw UsageError("--approach-height: expected metres from 0.06 to 0.3 (the last 0.05 are straight), got " +
                     std::to_string(task.approach_height));
  task.threads = threadsFrom(vm);
  task.limits = scene.limits;
  const std::string out = vm.count("out") ? vm["out"].as<std::string>() : "";
  // The folder is made now so that an unwritable one fails before minutes of planning.
  const std::filesystem::path created_out = out.empty() ? std::filesystem::path() : firstMissingFolder(out);
  if (!out.empty()) ensureWritableDirectory(out);
  const bool quiet = vm.count("quiet") > 0;
  if (!quiet) task.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  if (!scene.scenario.goal) throw UsageError("the scenario has no 'goal': solve needs a goal tower");

  TaskResult result;
  try {
    result = solveTask(scene.robot, scene.scenario, scene.self_collision, task);
  } catch (const InputError&) {
    // e.g. a start configuration in collision, found once the robot and scene are known.
    removeCreatedFolders(created_out);
    throw;
  }
  if (cancelRequested()) {
    // Interrupted (Ctrl-C): the result is partial, so nothing is written.
    std::fprintf(stderr, "puma-blocks solve: interrupted%s%s; nothing written\n", result.failure.empty() ? "" : ": ",
                 result.failure.c_str());
    return kExitInterrupted;
  }
  if (!quiet) printMoves(result, task);
  printSummary(result, task);
  std::string solution_json;  // made once for both outputs
  if (!out.empty()) {
    writeSolution(out, *scene.robot, scene.scenario, task, result, vm.count("html") ? &solution_json : nullptr);
    std::printf("wrote %s/solution.json and %s/trajectory.csv\n", out.c_str(), out.c_str());
  }
  if (vm.count("html")) {
    const std::string html = vm["html"].as<std::string>();
    if (solution_json.empty()) solution_json = solutionJson(*scene.robot, scene.scenario, task, result);
    writeViewerHtml(*scene.robot, scene.scenario, solution_json, html, "solution.json", SolutionCheck::Trusted);
    std::printf("wrote %s\n", html.c_str());
  }
  return result.solved ? kExitOk : kExitNotSolved;
}

}  // namespace puma_blocks::cli
