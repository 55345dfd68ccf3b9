#pragma once
// The motions `bench` and the figure programs measure: the transfers of a scenario's solved task, and the
// queries the scenario file names.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/scenario/scenario.h"
#include "puma_blocks/task/task_solver.h"

namespace puma_blocks {

/// \brief A scenario's benchmark queries, and how the solve that produced them went.
struct BenchmarkQuerySet {
  std::vector<MotionQuery> queries;  ///< the task's transfers in order, then the scenario's named queries
  bool task_solved = false;            ///< false also when the scenario has no goal
  std::string task_failure;            ///< why the solve failed (its transfers up to the failure are kept)
  double solve_seconds = 0.0;          ///< wall time of the solve
};

/// \brief Solves the scenario's task once (strategy "optimal", RRTConnect, the scenario's time limit, `seed`)
/// and lists every transfer it planned (TaskResult::transfers, each with the world state it was planned in),
/// followed by Scenario::queries on WorldState::initial (a name already taken by a transfer gets "-query"
/// appended). A scenario without a goal gives its named queries only.
/// \throws InputError as solveTask does (start configuration outside the limits or in collision).
BenchmarkQuerySet benchmarkQueries(std::shared_ptr<const RobotModel> robot, const Scenario& scenario,
                                   const SelfCollisionMatrix& self_collision, std::uint64_t seed);

/// \brief "a, b, c" of the query names, for messages.
std::string queryNames(const std::vector<MotionQuery>& queries);

}  // namespace puma_blocks
