#include "puma_blocks/bench/benchmark_convergence.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/goals/GoalRegion.h>

#include "puma_blocks/planning/planning_setup.h"

namespace ob = ompl::base;

namespace puma_blocks {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double goalDistance(const ob::Goal& goal, const ob::State* state) {
  if (goal.hasType(ob::GOAL_REGION)) return goal.as<ob::GoalRegion>()->distanceGoal(state);
  double d = kInfinity;
  goal.isSatisfied(state, &d);
  return d;
}

// The vertices reachable from a start vertex and those reachable from a goal vertex that satisfies the goal, edges
// taken both ways. (RRT marks the end of an approximate solution as a goal vertex; that one is not the goal.)
struct Sides {
  std::vector<const ob::State*> start, goal;
  bool connected = false;
};

Sides splitSides(const ob::PlannerData& data, const ob::Goal& goal) {
  const unsigned int n = data.numVertices();
  std::vector<std::vector<unsigned int>> adjacent(n);
  std::vector<unsigned int> out;
  for (unsigned int v = 0; v < n; ++v) {
    out.clear();
    data.getEdges(v, out);
    for (unsigned int w : out) {
      adjacent[v].push_back(w);
      adjacent[w].push_back(v);
    }
  }
  enum Label : char { kNone, kStart, kGoal };
  std::vector<char> label(n, kNone);
  Sides sides;
  auto flood = [&](unsigned int root, char mark, std::vector<const ob::State*>& into) {
    std::vector<unsigned int> stack{root};
    while (!stack.empty()) {
      const unsigned int v = stack.back();
      stack.pop_back();
      if (label[v] == mark) continue;
      if (label[v] != kNone) {  // a goal-side flood met the start side
        sides.connected = true;
        continue;
      }
      label[v] = mark;
      into.push_back(data.getVertex(v).getState());
      for (unsigned int w : adjacent[v]) stack.push_back(w);
    }
  };
  for (unsigned int i = 0; i < data.numStartVertices(); ++i) flood(data.getStartIndex(i), kStart, sides.start);
  for (unsigned int i = 0; i < data.numGoalVertices(); ++i) {
    const unsigned int v = data.getGoalIndex(i);
    if (goal.isSatisfied(data.getVertex(v).getState())) flood(v, kGoal, sides.goal);
  }
  return sides;
}

double reportedDistance(const ob::PlannerData& data) {
  const auto it = data.properties.find("approx goal distance REAL");
  if (it == data.properties.end()) return std::numeric_limits<double>::quiet_NaN();
  try {
    return std::stod(it->second);
  } catch (const std::exception&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace

double remainingDistance(const ob::PlannerData& data, const ob::Goal& goal) {
  const Sides sides = splitSides(data, goal);
  if (sides.connected) return 0.0;
  const ob::SpaceInformation& si = *data.getSpaceInformation();
  double best = kInfinity;
  for (const ob::State* s : sides.start) {
    best = std::min(best, goalDistance(goal, s));
    for (const ob::State* g : sides.goal) best = std::min(best, si.distance(s, g));
  }
  return best;
}

double RemainingDistanceTracker::update(const ob::PlannerData& data) {
  const Sides sides = splitSides(data, goal_);
  if (sides.connected || best_ == 0.0) return best_ = 0.0;
  const ob::SpaceInformation& si = *data.getSpaceInformation();
  double best = best_ < 0.0 ? kInfinity : best_;
  const std::size_t old_start = start_list_.size(), old_goal = goal_list_.size();
  for (const ob::State* g : sides.goal)
    if (goal_side_.insert(g).second) goal_list_.push_back(g);
  for (const ob::State* s : sides.start) {
    if (!start_side_.insert(s).second) continue;
    start_list_.push_back(s);
    best = std::min(best, goalDistance(goal_, s));
    for (const ob::State* g : goal_list_) best = std::min(best, si.distance(s, g));
  }
  // New goal-side vertices against the start side as it was (the new start vertices met them above).
  for (std::size_t gi = old_goal; gi < goal_list_.size(); ++gi)
    for (std::size_t si_index = 0; si_index < old_start; ++si_index)
      best = std::min(best, si.distance(start_list_[si_index], goal_list_[gi]));
  return best_ = best;
}

ConvergenceTrace traceConvergence(std::shared_ptr<const CollisionChecker> checker, const JointVector& from,
                                  const JointVector& to, const PlanOptions& options,
                                  const std::vector<unsigned int>& iterations) {
  ConvergenceTrace trace;
  trace.iterations = iterations;
  trace.error.assign(iterations.size(), 0.0);
  trace.reported.assign(iterations.size(), std::numeric_limits<double>::quiet_NaN());
  if (iterations.empty()) return trace;

  const PlanningSetup setup = makePlanningSetup(std::move(checker), from, to, options);
  const ob::Planner& planner = *setup.planner;
  const ob::Goal& goal = *setup.simple->getGoal();
  RemainingDistanceTracker tracker(goal);
  std::size_t next = 0;
  auto probe = [&] {
    ob::PlannerData data(setup.simple->getSpaceInformation());
    planner.getPlannerData(data);
    trace.error[next] = tracker.update(data);
    trace.reported[next] = reportedDistance(data);
  };

  unsigned int evaluations = 0;
  const unsigned int last = iterations.back();
  const ob::PlannerTerminationCondition ptc([&]() -> bool {
    const unsigned int done = evaluations++;
    for (; next < iterations.size() && iterations[next] <= done; ++next) probe();
    return done >= last;
  });
  const ob::PlannerStatus status = setup.planner->solve(ptc);

  const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (exact) trace.solved_after = evaluations;
  // Probes the run did not reach: 0 after an exact solution, else the distance where the planner stopped.
  if (next < iterations.size()) {
    double rest = 0.0;
    if (!exact) {
      ob::PlannerData data(setup.simple->getSpaceInformation());
      planner.getPlannerData(data);
      rest = tracker.update(data);
    }
    for (; next < iterations.size(); ++next) {
      trace.error[next] = rest;
      if (exact) trace.reported[next] = 0.0;
    }
  }
  return trace;
}

}  // namespace puma_blocks
