#pragma once
// The settings of a task solve, apart from the solver so that the parts of the task layer (pick and place, the
// solver) read them without including each other.

#include <functional>
#include <string>
#include <vector>

#include "puma_blocks/planning/motion_planner.h"
#include "puma_blocks/trajectory/kinematic_limits.h"
#include "puma_blocks/trajectory/time_parameterization.h"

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

/// \brief m: how far the recovery keeps set-aside spots from the blocks still to pick (TaskOptions::roomy_spots):
/// far enough that a top-down or side grasp of either does not meet the other (the gripper reaches 5.5 cm to
/// each side of the tool point, the wrist 4.5 cm).
inline constexpr double kRoomySpot = 0.15;

/// \brief The arms a move's pick and place grasps are taken with: IkBranch::index() & 3 (bit 0 the right shoulder,
/// bit 1 the elbow down), or -1 for the nearest free grasp's, whatever its arm.
struct MoveArms {
  int pick = -1;   ///< the pick's arm
  int place = -1;  ///< the place's arm
  /// Both the same.
  bool operator==(const MoveArms& o) const { return pick == o.pick && place == o.place; }
  /// Either differs.
  bool operator!=(const MoveArms& o) const { return !(*this == o); }
};

/// \brief Settings of a task solve. Plain struct with defaults.
struct TaskOptions {
  std::string strategy = "optimal";  ///< one of strategyNames(): "optimal", "seed", "table", "seed-rule"
  PlanOptions plan;                  ///< planner, parameters, time limit per transfer, base seed, resolution
  /// m: pre-grasp / pre-place tool height above the block centre. The tool line's 5 cm above straight_height is
  /// where it may round into the transfer: 10 cm (5 cm of it) gave 1.1 to 1.4 % less motion than 8 cm over the
  /// benchmark and clutter scenes (benchmarks/README.md, "A longer approach").
  double approach_height = 0.10;
  int yaw_count = 12;                ///< grasp yaws (top-down) and directions of approach (side) over a full turn
  /// Grasp from the side (GraspKind::Side), then at 45 degrees (GraspKind::Angled), where no top-down grasp or
  /// placement is free: the tool comes in along its axis from `approach_height` away, and lifts the block or sets
  /// it down by `set_down_height`.
  bool side_grasps = true;
  double set_down_height = 0.02;     ///< m
  int max_candidates = 4;            ///< pick and place grasps tried per move when a transfer cannot be planned
  /// Also plan each move's transfers for the first free grasp of the other arm (shoulder and elbow) at the pick,
  /// at the place and at both, and keep the pair whose transfers, timed alone, take least time. The nearest grasps
  /// are one arm turned about the block; round the wall the other arm is often faster. Off by default: the choice
  /// is per move, and on the seed's five-block scene it costs later moves more than it saves (benchmarks/README.md).
  bool compare_arms = false;
  /// Per move, by its index (moves that clear a neighbour first included): the arm its pick and its place are taken
  /// with, where a free grasp of that arm exists; else, and for moves beyond the list, the nearest grasps. The arm
  /// search sets it; a move with an arm given here is not compared (compare_arms).
  std::vector<MoveArms> arms;
  /// Whole solves the arm search may spend after the task is solved (0: none): it changes the arms of a pick or a
  /// place (or two of them) and keeps a change where the executed motion is shorter (searchArms in task/arm_search.h).
  int arm_search = 0;
  /// Timings each transfer's polish may spend (polishForTime in task/time_polish.h; 0: no polish): its vertices
  /// are moved to where the blended motion is fastest. 400 takes seed-5 from 65.9 to 63.4 s for about 0.1 s more,
  /// 1,000 to 62.9 s. With arm_search the tries are solved without it, and the arms kept are solved again with it
  /// (polishSearchedArms).
  int polish = 0;
  /// Planner runs a transfer gets in all where its single run's path came from the planner (the straight motion
  /// and the via points found none; PlanOptions::fallback_attempts), the fastest kept as plan.attempts keeps it;
  /// 1: none. The 29 scenes of benchmarks/motion_quality.py, seeds 1 to 3: 4,423.5 s of motion to 4,377.3 s, seed-5
  /// untouched (it plans no transfer with the planner).
  int fallback_attempts = 4;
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
  /// m: a new set-aside spot on the table kept at least this far (centre to centre) from every block not yet in
  /// the tower, where the table has such a spot; 0: only clear of them by TableSpotOptions::margin (the default,
  /// nearest the block). Kept roomy, the blocks left to pick keep their grasps free of what was set down beside
  /// them; by default the shortest motions win, and the solver's recovery turns this on (task_time_limit).
  double roomy_spots = 0.0;
  /// Blocks (indices into Scenario::blocks) set aside on table spots, in this order, before the strategy plans the
  /// rest from the scene that leaves: the recovery's way to clear the neighbours that block every grasp of a block.
  /// Each must be the top of its stack when its turn comes.
  std::vector<int> clear_first;
  /// s: when a move fails for want of a grasp, a placement or a path, the solver tries the task again with
  /// alternatives (where no grasp of a block was free, the neighbours' blocks above its level set aside first; set-aside
  /// spots kept kRoomySpot from the blocks still to pick; the table strategy, which sets every block aside on the
  /// table; both), each started only within this much time from the start of the solve and kept if it solves.
  /// 0: no recovery.
  double task_time_limit = 10.0;
  /// Threads for the final re-check and the clearance measurements, which take each motion on its own (0: one a
  /// core, at most kMaxThreads); with two or more, the motions are also timed on a thread of their own while the
  /// next are planned (BackgroundTiming), and a transfer's via-point candidates are checked side by side
  /// (PlanOptions::threads). The answers, and so the trajectory, are the same with any number.
  unsigned threads = 0;
  /// Re-check each motion that lies in one blended run on that run as soon as the timing has it (RunRecheck), on
  /// the background timing's thread while the next motions are planned (or, without one, before the final timing),
  /// so that the final re-check finds most motions done. The trajectory is the same either way; the counts of
  /// checks differ. False: every motion is re-checked on the whole trajectory only (for comparison).
  bool recheck_ahead = true;
  /// Called with one line of progress per move (may be empty).
  std::function<void(const std::string&)> progress;
};

}  // namespace puma_blocks
