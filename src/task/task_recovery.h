#pragma once
// Internal to the task solver: what it tries when geometry refuses a move of the task as asked (a block no grasp
// reaches, no free spot, no path in time). Alternatives are whole tasks again: the blocked block's neighbours set
// aside first, roomier set-aside spots, the table strategy.

#include <chrono>
#include <functional>

#include "puma_blocks/scenario/scenario.h"
#include "puma_blocks/task/task_options.h"
#include "puma_blocks/task/task_solver.h"

namespace puma_blocks {

/// One whole try of the task with the options given.
using TaskRunner = std::function<TaskResult(const TaskOptions&)>;

/// The task as asked, then, when a move failed on geometry and TaskOptions::task_time_limit (counted from `t0`)
/// allows, the alternatives in turn until one solves. Returns the try kept (the first solved, else the first), with
/// every try in its `attempts`; `solved_with` becomes the options of that try.
TaskResult solveWithRecovery(const TaskRunner& runOnce, const Scenario& scenario, const TaskOptions& options,
                             TaskOptions& solved_with, std::chrono::steady_clock::time_point t0);

}  // namespace puma_blocks
