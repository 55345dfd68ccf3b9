#pragma once
// How far a tree planner still is from its goal: from the planner's own data, after any number of iterations,
// without changing the planner (the seed report's Figure 2, and `bench`'s distance for runs that fail).

#include <cstdint>
#include <memory>
#include <unordered_set>
#include <vector>

#include <ompl/base/Goal.h>
#include <ompl/base/PlannerData.h>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/common/types.h"
#include "puma_blocks/planning/motion_planner.h"

namespace puma_blocks {

/// \brief The joint-space distance (rad) still separating what a planner has grown from the start from its goal:
/// the smallest distance between a vertex connected (through edges, either direction) to a start vertex and
/// either the goal (Goal::isSatisfied's distance) or a vertex connected to a goal vertex that satisfies the goal.
///
/// For RRT this is the distance from its tree to the goal; for RRTConnect the distance between its start tree
/// and its goal tree. 0 when a start vertex is connected to a goal vertex. Brute force over vertex pairs.
/// \param data  planner data whose space information gives the metric; \param goal  the problem's goal.
double remainingDistance(const ompl::base::PlannerData& data, const ompl::base::Goal& goal);

/// \brief remainingDistance() kept up to date as a tree planner's data grows, at the cost of the new vertices
/// only. Valid for planners that never remove vertices (RRT, RRTConnect, EST, ...): each call compares the
/// vertices added since the last call with everything on the other side. Not thread safe (one per run).
class RemainingDistanceTracker {
 public:
  explicit RemainingDistanceTracker(const ompl::base::Goal& goal) : goal_(goal) {}
  /// The distance for `data`, which must extend the data of the previous call.
  double update(const ompl::base::PlannerData& data);

 private:
  const ompl::base::Goal& goal_;
  std::unordered_set<const ompl::base::State*> start_side_, goal_side_;
  std::vector<const ompl::base::State*> start_list_, goal_list_;
  double best_ = -1.0;  // < 0: not computed yet
};

/// \brief One seeded run's remaining distance after given iteration counts.
struct ConvergenceTrace {
  std::vector<unsigned int> iterations;  ///< the probe points asked for, ascending
  std::vector<double> error;             ///< rad, remainingDistance() after iterations[i] iterations
  /// The planner's own estimate at the same points where it reports one (RRTConnect's "approx goal distance"
  /// planner-data property), else NaN; 0 after an exact solution.
  std::vector<double> reported;
  unsigned int solved_after = 0;  ///< iterations to an exact solution; 0 when not solved within the last probe
};

/// \brief Runs `options.planner` on the problem built by makePlanningSetup(checker, from, to, options) for at
/// most `iterations.back()` iterations and records the remaining distance after each iteration count listed.
///
/// An iteration is one evaluation of the planner's termination condition, which OMPL's tree planners (RRT,
/// RRTConnect) make once per pass of their main loop; the distance after k iterations is read from
/// getPlannerData() at the (k+1)-th evaluation, before that pass starts, so the planner runs unchanged. After an
/// exact solution the distance is 0. No time limit. Thread safe (a run of its own; see makePlanningSetup).
/// \param iterations  ascending, non-empty. \throws InputError for an unknown planner or parameter.
ConvergenceTrace traceConvergence(std::shared_ptr<const CollisionChecker> checker, const JointVector& from,
                                  const JointVector& to, const PlanOptions& options,
                                  const std::vector<unsigned int>& iterations);

}  // namespace puma_blocks
