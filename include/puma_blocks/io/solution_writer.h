#pragma once
// The solve command's outputs: solution.json (moves, motions, final state, trajectory, timing) and
// trajectory.csv (t, q1..q6), written whole or not at all.

#include <string>

#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/scenario/scenario.h"
#include "puma_blocks/task/task_solver.h"

namespace puma_blocks {

/// \brief solution.json's text. Wall-clock fields (`planning_time_s`, `timing`) are the only ones that differ
/// between two runs with the same seed.
std::string solutionJson(const RobotModel& robot, const Scenario& scenario, const TaskOptions& options,
                         const TaskResult& result);

/// \brief trajectory.csv's text: a header `t,q1,...,q6` and one row per trajectory sample (rad).
std::string trajectoryCsv(const TaskResult& result);

/// \brief Writes DIR/solution.json and DIR/trajectory.csv atomically (creating DIR). \throws InputError when
/// DIR cannot be created or written; nothing partial is left. The texts are solutionJson's and trajectoryCsv's,
/// built in pieces on `options.threads` threads. solution.json's text is also put in `solution_json` when given
/// (for the viewer).
void writeSolution(const std::string& dir, const RobotModel& robot, const Scenario& scenario,
                   const TaskOptions& options, const TaskResult& result, std::string* solution_json = nullptr);

}  // namespace puma_blocks
