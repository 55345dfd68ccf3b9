#pragma once
// The arm search: once the task is solved, the arm (shoulder and elbow) of one pick or place at a time is changed and
// the whole task solved again; the change that shortens the executed motion most is kept, until none does or the
// budget of solves is spent. Each move's grasps are otherwise the nearest free ones, and round the wall the nearest
// arm is often not the fastest, nor is the fastest for one move the best for the moves after it.

#include <memory>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/scenario/scenario.h"
#include "puma_blocks/task/task_options.h"
#include "puma_blocks/task/task_solver.h"

namespace puma_blocks {

/// \brief Improves `solved` (a solved result of `solved_with`) by changing its arms (TaskOptions::arms), spending at
/// most `solved_with.arm_search` solves, each a whole solve without recovery. Every round tries each single change
/// (another arm at one pick or place) on up to TaskOptions::threads threads and keeps the one with the shortest
/// motion if it is shorter, the first of equals; the result is the same with any number of threads. Returns the
/// best result with TaskResult::arm_search filled in.
TaskResult searchArms(const std::shared_ptr<const RobotModel>& robot, const Scenario& scenario,
                      const SelfCollisionMatrix& self_collision, const TaskOptions& solved_with, TaskResult solved);

}  // namespace puma_blocks
