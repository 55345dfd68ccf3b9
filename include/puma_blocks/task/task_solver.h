#pragma once
// The product's main job: from a scenario, build the goal tower with the arm. The blocks-world strategy decides
// the moves; each move becomes a pick (transfer, descend, close, lift) and a place (transfer, lower, open,
// retreat); transfers are planned with the OMPL planner named; the whole path is timed and re-checked.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/planning/motion_query.h"
#include "puma_blocks/scenario/scenario.h"
#include "puma_blocks/task/motion_record.h"
#include "puma_blocks/task/task_options.h"
#include "puma_blocks/trajectory/trajectory.h"

namespace puma_blocks {

/// \brief One pick and place.
struct MoveRecord {
  int index = 0;
  std::string block;
  Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();  ///< block centre, world
  std::string onto;  ///< "table", "tower", or the name of the block it is put on
  std::string grasp = "top-down";  ///< how the block was held: "top-down", "side" or "angled" (toString(GraspKind))
  MoveArms arms;  ///< the arms (IkBranch::index() & 3) its pick and place grasps were taken with
  std::vector<MotionRecord> motions;
  double t_start = 0.0, t_end = 0.0;
  double planning_time_s = 0.0;  ///< sum over its transfers
  double path_length = 0.0;      ///< sum over its motions
  /// s: from the rest before its grasp (the previous release, or the start) to its release.
  double duration_s = 0.0;
  double margin = 0.0;  ///< m: the margin its transfers kept (TaskOptions::margin unless it left no room)
  /// s: the rest-to-rest lower bound over the same rests (restToRestBound: to the grasp, to the release).
  double bound_s = 0.0;
  /// s: the sharper bound that also counts the straight zones at the grasp and release (zonedRestToRestBound).
  double zone_bound_s = 0.0;
};

/// \brief The gripper closing on (attach) or opening from (detach) a block.
struct TaskEvent {
  double t = 0.0;
  std::string kind;  ///< "attach" or "detach"
  std::string block;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< block centre at that instant, world
};

/// \brief Where the time of a solve went (wall clock, s).
struct TaskTiming {
  double total_s = 0.0, strategy_s = 0.0, grasps_s = 0.0, planning_s = 0.0, timing_s = 0.0, check_s = 0.0;
  // Parts of grasps_s (see MovePlan):
  double scenes_s = 0.0;      ///< building each move's collision scenes
  double ik_s = 0.0;          ///< top-down inverse kinematics, every yaw and branch
  double tool_lines_s = 0.0;  ///< straight tool lines (IK along them) with their checks
};

/// \brief One try of the task by the solver's recovery (TaskOptions::task_time_limit): what it changed, and how it went.
struct TaskAttempt {
  /// "as asked", "clearing 'X' first", "roomy spots", "table strategy", "table strategy, roomy spots"
  std::string what;
  std::string strategy;      ///< the strategy it ran (TaskOptions::strategy)
  double roomy_spots = 0.0;  ///< m (TaskOptions::roomy_spots)
  bool solved = false;       ///< whether it built the tower
  int moves = 0;         ///< planned (solved) or the failing move's number
  std::string failure;   ///< empty when solved
  double seconds = 0.0;  ///< wall time of the try
};

/// \brief What the arm search did (TaskOptions::arm_search, searchArms).
struct ArmSearchReport {
  int solves = 0;                   ///< whole solves it ran
  int changes = 0;                  ///< arm changes it kept
  double initial_duration_s = 0.0;  ///< s: the motion before it
};

/// \brief Outcome of a solve. A failure is a value: which move, why, and everything planned before it.
struct TaskResult {
  bool solved = false;
  std::string failure;       ///< why it failed (empty when solved)
  int failed_move = -1;      ///< index of the move that failed, -1 if none or before any move
  int blocked_block = -1;    ///< the failed move's block when no grasp of it was free where it stood, else -1
  int lower_bound = 0;       ///< fewest moves possible (from the blocks world)
  std::string strategy;      ///< the strategy whose moves these are (the recovery may have changed it)
  double roomy_spots = 0.0;  ///< m: TaskOptions::roomy_spots these moves were planned with
  std::string strategy_rule;  ///< seed-rule only: which approach the report's rule took, and why (Plan::rule)
  std::vector<MoveRecord> moves;
  std::vector<TaskEvent> events;
  std::vector<Eigen::Vector3d> final_positions;  ///< block centres at the end, indexed like Scenario::blocks
  Trajectory trajectory;
  double min_clearance = 0.0;  ///< m, over the transfers (sampled)
  double duration_s = 0.0;       ///< s, the whole motion
  double bound_s = 0.0;          ///< s, rest-to-rest lower bound through the start, each grasp and release, the end
  double home_duration_s = 0.0;  ///< s, from the last release to the end (the return home)
  double home_bound_s = 0.0;     ///< s, the lower bound of that stretch
  /// s: the bound that also counts the straight zones every grasp and release is reached and left by
  /// (zonedRestToRestBound, summed like bound_s); bound_s <= zone_bound_s <= duration_s.
  double zone_bound_s = 0.0;
  double home_zone_bound_s = 0.0;  ///< s, its part from the last release to the end
  double home_margin = 0.0;      ///< m, the margin the return home kept
  int blends_reduced = 0;  ///< corners whose blend the re-check made smaller (or a stop) because it collided
  std::uint64_t checked_states = 0;  ///< states the final re-check checked one by one
  std::uint64_t recheck_bounds = 0;  ///< distance bounds by which it proved stretches free (trajectory_recheck.h)
  std::vector<MotionQuery> transfers;  ///< every planned transfer as a stand-alone query, in order
  /// Every try, the first as asked: one entry when it solved or no recovery was tried. Solved by a later one, the
  /// result is that one's and its extra moves (beyond lower_bound) are what the geometry forced.
  std::vector<TaskAttempt> attempts;
  ArmSearchReport arm_search;  ///< solves 0: no arm search ran
  /// \brief What the polish did (TaskOptions::polish, polishTransfer).
  struct PolishReport {
    int changed = 0;       ///< transfers whose path it changed
    double saved_s = 0.0;  ///< s it took off their spans as it timed them (the trajectory's duration is what counts)
    double time_s = 0.0;   ///< s it took, summed over the transfers
    int timings = 0;       ///< candidate paths it timed, summed over the transfers
  };
  PolishReport polish;  ///< all zero without the polish
  TaskTiming timing;  ///< of the try kept; total_s is the whole solve, every try included
};

/// \brief Solves the scenario's goal. \throws InputError for a scenario without a goal, an unknown strategy, a
/// start configuration outside the limits or in collision; every planning failure is returned in the result.
TaskResult solveTask(std::shared_ptr<const RobotModel> robot, const Scenario& scenario,
                     const SelfCollisionMatrix& self_collision, const TaskOptions& options);

}  // namespace puma_blocks
