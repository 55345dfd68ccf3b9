#pragma once
// One move of the task as motions: pick (transfer, descend, close, lift) and place (transfer, lower, open,
// retreat). Grasps are chosen among top-down candidates, then side ones, each straight segment checked with the right
// attachments and allowed contacts, and the transfers planned with the user's planner.

#include <memory>
#include <string>
#include <vector>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/scenario/scenario.h"
#include "puma_blocks/task/grasp_candidates.h"
#include "puma_blocks/task/motion_record.h"
#include "puma_blocks/task/task_options.h"
#include "puma_blocks/trajectory/path_segment.h"

namespace puma_blocks {

/// \brief What stays fixed over a solve. Built once by the solver.
struct TaskContext {
  std::shared_ptr<const RobotModel> robot;
  const Scenario* scenario = nullptr;
  SceneGeometry scene;  ///< the scenario's geometry, which every collision scene of the solve shares
  const SelfCollisionMatrix* self_collision = nullptr;
  const TaskOptions* options = nullptr;
  Pose base = Pose::Identity();
  std::vector<int> finger_links;   ///< links allowed to touch a block being grasped or released
  std::uint64_t motions_planned = 0;  ///< seeds each planned motion: deriveSeed(plan.seed, this count)
  int last_released = -1;
  /// The margin the transfers being planned keep: TaskOptions::margin, or less for a move whose grasp or
  /// placement leaves no room for it (see TaskOptions::margin).
  double margin = 0.0;  ///< the block the last move set down (the next transfer starts above it), or -1
};

/// \brief A block to move: from where (and what it stands on) to where (and onto what).
struct MoveSpec {
  int index = 0;  ///< move number, for labels
  int block = -1;
  Eigen::Vector3d to = Eigen::Vector3d::Zero();
  ObjectId place_support;  ///< the table or the block it is set down on
};

/// \brief A motion ready for timing: its record, its path segments, and the scene it was checked on.
struct PlannedMotion {
  MotionRecord record;
  std::vector<PathSegment> segments;
  /// The motion's scene, unpadded: the final re-check and failure reports use it. Transfers are planned on a
  /// copy padded by half the planner's max_step (see planTransfer), so the path clears this scene between the
  /// states the planner checked.
  std::shared_ptr<const CollisionChecker> checker;
  /// Transfers: the same scene without the margin and without the blocks in the grasp zone, on which clearances
  /// are measured (null for tool lines, measured on `checker`).
  std::shared_ptr<const CollisionChecker> clearance_checker;
  /// Transfers with TaskOptions::polish: the padded scene the path was planned on, on which the polish checks it
  /// (null otherwise).
  std::shared_ptr<const CollisionChecker> planning_checker;
  std::vector<JointVector> waypoints;  ///< the path's vertices (a tool line: its two ends)
  /// Tool lines: the straight zone (TaskOptions::straight_height) by the grasp or release, as configurations from
  /// the grasp outward, for the zoned lower bound (zonedRestToRestBound). Empty for transfers.
  std::vector<JointVector> zone;
};

/// \brief The motions of one move, or why none was found.
struct MovePlan {
  bool ok = false;
  std::string failure;
  /// On failure: the block has no grasp where it stands, so no other landing for it can help.
  bool no_grasp = false;
  GraspKind grasp = GraspKind::TopDown;  ///< how the block was held (at the pick and the place alike)
  MoveArms arms;  ///< the arms (IkBranch::index() & 3) of the pick and place grasps kept
  std::vector<PlannedMotion> motions;  ///< on failure: those planned before the failing one, plus the failed one
  JointVector q_end{};
  double grasps_s = 0.0, planning_s = 0.0;
  /// Parts of grasps_s: building the move's collision scenes, the top-down inverse kinematics (every yaw and
  /// branch), and the straight tool lines with the checks of their ends and of every state along them.
  double scenes_s = 0.0, ik_s = 0.0, tool_lines_s = 0.0;

  /// Adds `earlier`'s times to these: the time of tries that failed counts in the move's.
  void addTimesOf(const MovePlan& earlier) {
    grasps_s += earlier.grasps_s;
    planning_s += earlier.planning_s;
    scenes_s += earlier.scenes_s;
    ik_s += earlier.ik_s;
    tool_lines_s += earlier.tool_lines_s;
  }
};

/// \brief What the block stands on in `world`: the block right below it, or the table.
ObjectId supportOf(const Scenario& scenario, const WorldState& world, int block);

/// \brief Plans a pick and place of `move.block` from where `world` has it, starting at configuration `q`.
MovePlan planPickPlace(TaskContext& context, const WorldState& world, const JointVector& q, const MoveSpec& move);

/// \brief A planned transfer (no grasp change) from q to goal on `world`, keeping TaskContext::margin from
/// everything but the blocks in `grasp_zone` (the ones it starts or ends above). Also used for the return home.
/// With several planner attempts (PlanOptions::attempts) the fastest path is kept: each is timed blended from
/// rest to rest between `before` and `after`, the chords of the tool lines it runs from and into (or nothing).
PlannedMotion planTransfer(TaskContext& context, const WorldState& world, const JointVector& q,
                           const JointVector& goal, MotionKind kind, int move, bool& ok,
                           const std::vector<int>& grasp_zone, const std::vector<PathSegment>& before = {},
                           const std::vector<PathSegment>& after = {});

/// \brief With TaskOptions::polish, moves a planned transfer's vertices to where its blended timing, between the
/// tool-line chords `before` and `after`, is shortest (polishForTime, on the padded scene it was planned on), and
/// remakes its segments. A path without interior vertices is left as it is.
void polishTransfer(const TaskContext& context, PlannedMotion& motion, const std::vector<PathSegment>& before,
                    const std::vector<PathSegment>& after);

}  // namespace puma_blocks
