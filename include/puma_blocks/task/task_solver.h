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
#include "puma_blocks/planning/motion_planner.h"
#include "puma_blocks/planning/motion_query.h"
#include "puma_blocks/scenario/scenario.h"
#include "puma_blocks/trajectory/kinematic_limits.h"
#include "puma_blocks/trajectory/time_parameterization.h"
#include "puma_blocks/trajectory/trajectory.h"

namespace puma_blocks {

/// \brief The timing solve uses: blended (the arm stops only at the start, at each grasp and release, and at the
/// end) with corners rounded within kTaskMaxDeviation. Without blending (stop timing) tool lines are timed along
/// their inverse-kinematics curve with 64 intervals (not 256) for their derivative bounds: they are a few
/// centimetres long and smooth, and the trajectory comes out 0.03 % longer for a quarter of the IK evaluations.
inline constexpr double kTaskMaxDeviation = 0.1;
/// \brief The TimingOptions of a task solve (see above).
inline TimingOptions taskTiming() {
  TimingOptions t;
  t.blend = true;
  t.max_deviation = kTaskMaxDeviation;
  t.function_sampling.samples = 64;
  return t;
}

/// \brief Settings of a task solve. Plain struct with defaults.
struct TaskOptions {
  std::string strategy = "optimal";  ///< "optimal", "seed" or "table"
  PlanOptions plan;                  ///< planner, parameters, time limit per transfer, base seed, resolution
  double approach_height = 0.08;     ///< m: pre-grasp / pre-place tool height above the block centre
  int yaw_count = 12;                ///< grasp yaws tried over a full turn
  int max_candidates = 4;            ///< pick and place grasps tried per move when a transfer cannot be planned
  /// Also plan each move's transfers for the first free grasp of the other arm (shoulder and elbow) at the pick,
  /// at the place and at both, and keep the pair whose transfers, timed alone, take least time. The nearest grasps
  /// are one arm turned about the block; round the wall the other arm is often faster. Off by default: the choice
  /// is per move, and on the seed's five-block scene it costs later moves more than it saves (benchmarks/README.md).
  bool compare_arms = false;
  bool return_home = true;           ///< end with a transfer back to the start configuration
  KinematicLimits limits;            ///< joint velocity / acceleration limits for timing
  TimingOptions timing = taskTiming();  ///< sampling period, blending
  double check_step = 0.0025;        ///< m: resolution of the final re-check where it checks state by state
  /// m: the clearance the arm and a held block keep from everything in the scene (obstacles, table, other
  /// blocks) outside the grasp zone, i.e. on every motion but the straight tool lines and from every block but
  /// the one being picked or just released. Transfers are planned and re-checked with it. A move that cannot keep
  /// it (a block beside the wall whose approach pose comes closer) is tried again with half of it, then with none,
  /// and reports the margin it kept (MoveRecord::margin); with `strict_margin` it fails instead.
  double margin = 0.005;
  bool strict_margin = false;  ///< a move that cannot keep `margin` fails instead of keeping less
  /// Plan every transfer with the planner named, without first trying the straight motion and via points (to
  /// compare planners on whole tasks, as the seed report did).
  bool planner_only = false;
  /// Tool height (m) above each grasp and release within which the tool moves straight along the vertical:
  /// corners below it are rounded by no more than kStraightDeviation, so the tool stays on the line.
  double straight_height = 0.05;
  /// Called with one line of progress per move (may be empty).
  std::function<void(const std::string&)> progress;
};

/// \brief One motion of a move.
struct MotionRecord {
  std::string kind;      ///< transfer-to-pick, descend, lift, transfer-to-place, lower, retreat, home
  std::string planner;   ///< the OMPL planner, or "tool-line" for straight tool motions
  std::string status;    ///< exact / failed / ... (PlanResult status), "valid" for tool lines
  std::string method;    ///< transfers: "direct" (the straight motion), "via-point" or "planner" (PlanResult::Method)
  double planning_time_s = 0.0;  ///< s: the search (straight line, via points or planner) and the shortening
  double path_length = 0.0;  ///< rad, joint space, of the planned path (the polyline, before blending)
  double t_start = 0.0, t_end = 0.0;  ///< s, in the timed trajectory (blend arcs shared with a neighbour included)
  double joint_length = 0.0;     ///< rad, joint space, of what is executed (blends included; shared arcs split)
  double tool_length = 0.0;      ///< m, of the tool point, of what is executed
  double min_clearance = 0.0;    ///< m, sampled along what is executed (allowed contacts left out)
  std::string message;
};

/// \brief One pick and place.
struct MoveRecord {
  int index = 0;
  std::string block;
  Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();  ///< block centre, world
  std::string onto;  ///< "table", "tower", or the name of the block it is put on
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

/// \brief Outcome of a solve. A failure is a value: which move, why, and everything planned before it.
struct TaskResult {
  bool solved = false;
  std::string failure;       ///< why it failed (empty when solved)
  int failed_move = -1;      ///< index of the move that failed, -1 if none or before any move
  int lower_bound = 0;       ///< fewest moves possible (from the blocks world)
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
  TaskTiming timing;
};

/// \brief Solves the scenario's goal. \throws InputError for a scenario without a goal, an unknown strategy, a
/// start configuration outside the limits or in collision; every planning failure is returned in the result.
TaskResult solveTask(std::shared_ptr<const RobotModel> robot, const Scenario& scenario,
                     const SelfCollisionMatrix& self_collision, const TaskOptions& options);

}  // namespace puma_blocks
