#include "puma_blocks/planning/motion_planner.h"

#include <chrono>
#include <optional>
#include <cmath>
#include <sstream>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

#include "puma_blocks/common/cancellation.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/common/parallel_for.h"
#include "puma_blocks/planning/arm_motion_validator.h"
#include "puma_blocks/planning/arm_validity_checker.h"
#include "puma_blocks/planning/joint_space.h"
#include "puma_blocks/planning/ompl_logging.h"
#include "puma_blocks/planning/partial_shortcut.h"
#include "puma_blocks/planning/planning_setup.h"
#include "puma_blocks/planning/seed_sequence.h"
#include "puma_blocks/planning/via_point_search.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace puma_blocks {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string describeEndpoint(const CollisionChecker& checker, const JointVector& q, const char* which) {
  const RobotModel& robot = checker.robot();
  std::ostringstream msg;
  for (std::size_t j = 0; j < kDof; ++j) {
    const Joint& joint = robot.joints()[j];
    if (!std::isfinite(q[j]) || q[j] < joint.lower || q[j] > joint.upper) {
      msg << which << " configuration outside the joint limits: " << joint.name << " = " << q[j] << " rad, limits ["
          << joint.lower << ", " << joint.upper << "]";
      return msg.str();
    }
  }
  if (checker.isValid(q)) return "";
  const CollisionReport report = checker.report(q);
  msg << which << " configuration in collision:";
  for (const CollisionPair& p : report.pairs) msg << " " << p.first << "-" << p.second;
  return msg.str();
}

void fillStates(const og::PathGeometric& path, std::vector<JointVector>& out) {
  out.clear();
  for (std::size_t i = 0; i < path.getStateCount(); ++i) out.push_back(toJointVector(path.getState(i)));
}

// Fixed-effort rounds of OMPL's simplifier (not a time budget, so that the result does not depend on the
// machine's speed), repeated while a round still shortens the path by more than 1 %.
void shorten(og::PathSimplifier& simplifier, og::PathGeometric& path) {
  constexpr int kMaxRounds = 3;
  constexpr double kProgress = 0.99;
  for (int round = 0; round < kMaxRounds; ++round) {
    const double before = path.length();
    simplifier.reduceVertices(path);
    simplifier.shortcutPath(path);
    simplifier.collapseCloseVertices(path);
    simplifier.reduceVertices(path);
    if (path.length() > kProgress * before) break;
  }
}

// The seed of each of `attempts` attempts: the first is `seed` itself (one attempt is the single run it always was).
std::vector<std::uint64_t> attemptSeeds(std::uint64_t seed, int attempts) {
  std::vector<std::uint64_t> seeds{seed};
  for (int k = 1; k < attempts; ++k) seeds.push_back(deriveSeed(seed, static_cast<std::uint64_t>(k)));
  return seeds;
}

// The path as the result: waypoints, their length and, if asked, their interpolation at the checking resolution.
void setPath(PlanResult& result, std::vector<JointVector> waypoints, const ArmMotionValidator& motion,
             bool interpolate) {
  result.waypoints = std::move(waypoints);
  result.path_length = pathLength(result.waypoints);
  result.dense.clear();
  for (std::size_t i = 1; interpolate && i < result.waypoints.size(); ++i)
    interpolateSegment(motion, result.waypoints[i - 1], result.waypoints[i], result.dense, i == 1);
}

// The checks a run's setup has counted so far.
void countChecks(PlanResult& result, const PlanningSetup& setup) {
  result.validity_checks = setup.validity->checks();
  result.motion_checks = setup.motion->motionChecks();
  result.displacement_queries = setup.motion->displacementQueries();
}

// One planner run (after the endpoint checks): the straight line first if asked, else the planner, then the
// simplification.
PlanResult planOnce(const std::shared_ptr<const CollisionChecker>& checker, const JointVector& from,
                    const JointVector& to, const PlanOptions& options, bool direct_first, PlanningSetup& setup_out,
                    bool direct_only = false) {
  PlanResult result;
  const PlanningSetup setup = makePlanningSetup(checker, from, to, options);
  setup_out = setup;
  const ob::PlannerPtr& planner = setup.planner;
  const ob::ProblemDefinitionPtr& pdef = setup.simple->getProblemDefinition();
  og::PathSimplifier* simplifier = setup.simple->getPathSimplifier().get();
  const ArmMotionValidator* motion = setup.motion.get();

  if (direct_first) {
    // A straight motion that is free needs no planner, and no path is shorter.
    ob::ScopedState<> a(setup.simple->getStateSpace()), b(setup.simple->getStateSpace());
    fromJointVector(from, a.get());
    fromJointVector(to, b.get());
    const Clock::time_point t0 = Clock::now();
    const bool free = setup.simple->getSpaceInformation()->checkMotion(a.get(), b.get());
    result.planning_time = secondsSince(t0);
    if (free) {
      result.status = PlanResult::Status::Exact;
      result.direct = true;
      result.method = PlanResult::Method::Direct;
      setPath(result, {from, to}, *motion, options.interpolate);
      countChecks(result, setup);
      return result;
    }
    if (direct_only) {
      result.message = "the straight motion is blocked";
      countChecks(result, setup);
      return result;
    }
  }
  if (options.via_points > 0) {
    ViaPointOptions via;
    via.samples_per_spread = options.via_points;
    via.seed = deriveSeed(options.seed, 4);
    via.time_limit = options.time_limit;
    via.screen = setup.motion.get();
    via.threads = options.threads;
    const Clock::time_point t0 = Clock::now();
    std::optional<std::vector<JointVector>> path = viaPointPath(*setup.simple->getSpaceInformation(), from, to, via);
    result.planning_time += secondsSince(t0);
    if (path) {
      result.status = PlanResult::Status::Exact;
      result.method = PlanResult::Method::ViaPoint;
      setPath(result, std::move(*path), *motion, options.interpolate);
      countChecks(result, setup);
      return result;
    }
  }

  const Clock::time_point t0 = Clock::now();
  // Ctrl-C (requestCancel) ends the search at the planner's next termination check, like the time limit.
  const ob::PlannerStatus status = planner->solve(ob::plannerOrTerminationCondition(
      ob::timedPlannerTerminationCondition(options.time_limit),
      ob::PlannerTerminationCondition([] { return cancelRequested(); })));
  result.planning_time += secondsSince(t0);
  if (cancelRequested()) {
    result.status = PlanResult::Status::Failed;
    result.message = "interrupted";
    countChecks(result, setup);
    return result;
  }

  const bool has_path = pdef->hasSolution();
  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    result.status = PlanResult::Status::Exact;
  } else if (status == ob::PlannerStatus::APPROXIMATE_SOLUTION) {
    result.status = PlanResult::Status::Approximate;
    result.solution_difference = pdef->getSolutionDifference();
    std::ostringstream msg;
    msg << "only an approximate solution in " << options.time_limit << " s (" << result.solution_difference
        << " rad short of the goal)";
    result.message = msg.str();
  } else {
    result.status = PlanResult::Status::Failed;
    result.message = std::string("no solution: ") + status.asString() + " after " + std::to_string(result.planning_time) + " s";
  }

  if (has_path) {
    auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
    if (options.simplify && result.status == PlanResult::Status::Exact) {
      const Clock::time_point t1 = Clock::now();
      shorten(*simplifier, path);
      result.simplify_time = secondsSince(t1);
    }
    std::vector<JointVector> waypoints;
    fillStates(path, waypoints);
    setPath(result, std::move(waypoints), *motion, options.interpolate);
  }
  countChecks(result, setup);
  return result;
}

// Partial shortcuts on the chosen path, then OMPL's simplifier again (they leave vertices a full shortcut can take).
void partiallyShortcut(const PlanningSetup& setup, const PlanOptions& options, PlanResult& result) {
  const Clock::time_point t0 = Clock::now();
  const std::uint64_t checks = setup.validity->checks(), motions = setup.motion->motionChecks(),
                      queries = setup.motion->displacementQueries();
  std::vector<JointVector> waypoints = result.waypoints;
  PartialShortcutOptions partial;
  // A planner's path wanders more than a via-point path: it gets five times the partial shortcuts.
  partial.iterations = options.partial_shortcuts * (result.method == PlanResult::Method::Planner ? 5 : 1);
  partial.seed = deriveSeed(options.seed, 3);
  bool changed = false;
  if (partialShortcut(*setup.simple->getSpaceInformation(), waypoints, partial) > 0) {
    og::PathGeometric path(setup.simple->getSpaceInformation());
    ob::ScopedState<> state(setup.simple->getStateSpace());
    for (const JointVector& q : waypoints) {
      fromJointVector(q, state.get());
      path.append(state.get());
    }
    shorten(*setup.simple->getPathSimplifier(), path);
    fillStates(path, waypoints);
    changed = true;
  }
  // A path no partial shortcut improved can still overshoot at a vertex the planner left: clamp either way.
  if (clampOvershoots(*setup.simple->getSpaceInformation(), waypoints) > 0) changed = true;
  if (changed && pathLength(waypoints) < result.path_length)
    setPath(result, std::move(waypoints), *setup.motion, options.interpolate);
  result.simplify_time += secondsSince(t0);
  result.validity_checks += setup.validity->checks() - checks;
  result.motion_checks += setup.motion->motionChecks() - motions;
  result.displacement_queries += setup.motion->displacementQueries() - queries;
}

}  // namespace

const char* toString(StateChecker checker) { return checker == StateChecker::Spheres ? "spheres" : "fcl"; }

StateChecker stateCheckerNamed(const std::string& name) {
  if (name == "fcl") return StateChecker::Fcl;
  if (name == "spheres") return StateChecker::Spheres;
  throw InputError("planning", "checker", "expected fcl or spheres, got '" + name + "'");
}

const char* toString(PlanResult::Status status) {
  switch (status) {
    case PlanResult::Status::Exact: return "exact";
    case PlanResult::Status::Approximate: return "approximate";
    case PlanResult::Status::Failed: return "failed";
    case PlanResult::Status::InvalidStart: return "invalid-start";
    case PlanResult::Status::InvalidGoal: return "invalid-goal";
  }
  return "failed";
}

double pathLength(const std::vector<JointVector>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    double s = 0.0;
    for (std::size_t j = 0; j < kDof; ++j) s += (path[i][j] - path[i - 1][j]) * (path[i][j] - path[i - 1][j]);
    length += std::sqrt(s);
  }
  return length;
}

bool straightMotionValid(const CollisionChecker& checker, const JointVector& from, const JointVector& to,
                         double max_step) {
  double sweep = 0.0;
  for (std::size_t j = 0; j < kDof; ++j) sweep += std::abs(to[j] - from[j]) * checker.jointReach()[j];
  const auto n = static_cast<unsigned int>(std::max(1.0, std::ceil(sweep / max_step)));
  for (unsigned int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    JointVector q{};
    for (std::size_t j = 0; j < kDof; ++j) q[j] = from[j] + t * (to[j] - from[j]);
    if (!checker.isValid(q)) return false;
  }
  return true;
}

PlanResult planMotion(std::shared_ptr<const CollisionChecker> checker, const JointVector& from, const JointVector& to,
                      const PlanOptions& options) {
  configureOmplLogging();
  PlanResult result;
  if (cancelRequested()) {
    result.message = "interrupted";
    return result;
  }
  if (std::string why = describeEndpoint(*checker, from, "start"); !why.empty()) {
    result.status = PlanResult::Status::InvalidStart;
    result.message = why;
    return result;
  }
  if (std::string why = describeEndpoint(*checker, to, "goal"); !why.empty()) {
    result.status = PlanResult::Status::InvalidGoal;
    result.message = why;
    return result;
  }

  std::vector<std::uint64_t> seeds = attemptSeeds(options.seed, options.attempts);
  // One finished attempt: planned, simplified and, when it solved, partially shortcut and costed (only when there
  // is something to compare with: one attempt stays one planner run).
  struct Attempt {
    PlanResult result;
    double cost = 0.0;
    bool ran = false;
  };
  const auto costOf = [&](const PlanResult& r) {
    return options.path_cost ? options.path_cost(r.waypoints) : r.path_length;
  };
  const auto run = [&](std::size_t k, bool direct_first, bool costed) {
    PlanOptions one = options;
    one.seed = seeds[k];
    PlanningSetup setup;
    Attempt a{planOnce(checker, from, to, one, direct_first, setup), 0.0, true};
    // Each attempt is compared finished: the partial shortcuts change a path's time more than its length.
    if (a.result.solved() && !a.result.direct && options.simplify && options.partial_shortcuts > 0)
      partiallyShortcut(setup, one, a.result);
    if (a.result.solved() && costed) a.cost = costOf(a.result);
    return a;
  };
  PlanResult direct;
  std::vector<Attempt> attempts;
  if (seeds.size() == 1) {
    Attempt first = run(0, options.direct_first, false);
    // Only a planner's path gets more runs: the straight motion is the shortest, and more runs on the via-point
    // paths too took about twice seed-5's planning for none of its motion (benchmarks/README.md, "More runs
    // where the planner made the transfer"). The first run is the first attempt: the path kept is never costlier.
    if (!first.result.solved() || first.result.method != PlanResult::Method::Planner ||
        options.fallback_attempts <= 1) {
      first.result.attempts = 1;
      return std::move(first.result);
    }
    first.cost = costOf(first.result);
    seeds = attemptSeeds(options.seed, options.fallback_attempts);
    attempts.resize(seeds.size());
    attempts[0] = std::move(first);
    parallelFor(attempts.size() - 1, options.attempt_threads, [&](std::size_t k) {
      if (!cancelRequested()) attempts[k + 1] = run(k + 1, false, true);
    });
  } else {
    // Several: the straight motion first (no path is shorter or faster), then every attempt side by side, each
    // without it.
    if (options.direct_first) {
      PlanningSetup setup;
      direct = planOnce(checker, from, to, options, true, setup, true);
      if (direct.solved()) {
        direct.attempts = 1;
        return direct;
      }
    }
    attempts.resize(seeds.size());
    parallelFor(attempts.size(), options.attempt_threads, [&](std::size_t k) {
      if (!cancelRequested()) attempts[k] = run(k, false, true);
    });
  }
  // Gathered in order, whichever thread finished first: the first of equal costs is kept, and a failed attempt
  // leaves the others to solve.
  double planning = direct.planning_time, simplifying = 0.0, best_cost = 0.0;
  std::uint64_t checks = direct.validity_checks, motions = direct.motion_checks, queries = direct.displacement_queries;
  int ran = 0;
  bool chosen = false;
  for (Attempt& a : attempts) {
    if (!a.ran) continue;  // interrupted before it started
    ++ran;
    planning += a.result.planning_time;
    simplifying += a.result.simplify_time;
    checks += a.result.validity_checks;
    motions += a.result.motion_checks;
    queries += a.result.displacement_queries;
    if (!chosen || (a.result.solved() && (!result.solved() || a.cost < best_cost))) {
      result = std::move(a.result);
      best_cost = a.cost;
      chosen = true;
    }
  }
  if (!chosen) {
    result.message = "interrupted";
    return result;
  }
  result.planning_time = planning;
  result.simplify_time = simplifying;
  result.validity_checks = checks;
  result.motion_checks = motions;
  result.displacement_queries = queries;
  result.attempts = ran;
  return result;
}

PlanOptions planOptionsOf(const PlanningSettings& settings) {
  PlanOptions o;
  o.planner = settings.planner;
  o.params = settings.params;
  o.time_limit = settings.time_limit;
  o.seed = settings.seed;
  return o;
}

}  // namespace puma_blocks
