#pragma once
// The arm search: once the task is solved, the arm (shoulder and elbow) of a pick or place is changed and the whole
// task solved again; a change that shortens the executed motion is kept, until none does or the budget of solves is
// spent. Each move's grasps are otherwise the nearest free ones, and round the wall the nearest
// arm is often not the fastest, nor is the fastest for one move the best for the moves after it.

#include <memory>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/scenario/scenario.h"
#include "puma_blocks/task/task_options.h"
#include "puma_blocks/task/task_solver.h"

namespace puma_blocks {

/// \brief Improves `solved` (a solved result of `solved_with`) by changing its arms (TaskOptions::arms), spending at
/// most `solved_with.arm_search` solves, each a whole solve without recovery. The changes are another arm at one
/// pick or place, then one arm at a move's pick and place, or at a place and the next pick; they are tried eight at a
/// time on up to TaskOptions::threads threads, the shortest motion of the eight kept where it is shorter (the
/// first of equals), until a whole pass over the changes keeps none. The steps, and so the result, are the same
/// with any number of threads. Returns the best result with TaskResult::arm_search filled in.
TaskResult searchArms(const std::shared_ptr<const RobotModel>& robot, const Scenario& scenario,
                      const SelfCollisionMatrix& self_collision, const TaskOptions& solved_with, TaskResult solved);

/// \brief `searched`, the arm search's result (solved without the polish), solved again with its arms and `polish`
/// timings of polish a transfer (TaskOptions::polish). The search compares its tries unpolished: on the 29 scenes
/// of benchmarks/motion_quality.py that is 8 to 16 times faster than polishing every try, for 0.4 % more motion.
/// Keeps `searched` where that solve fails; the result carries its attempts and arm search report.
TaskResult polishSearchedArms(const std::shared_ptr<const RobotModel>& robot, const Scenario& scenario,
                              const SelfCollisionMatrix& self_collision, const TaskOptions& solved_with, int polish,
                              TaskResult searched);

}  // namespace puma_blocks
