#pragma once
// Grasps of an upright cylinder, three kinds:
// - top-down: the tool's z axis points down through the block's axis, the tool point at the block's centre; the
//   yaw about the vertical is free;
// - side: the tool's z axis is horizontal and points at the block's axis, the jaws either side of it; the
//   direction of approach about the block is free. The jaws close on the top of the block (kSideGraspRise above
//   its centre, the 2 cm jaws holding its top 1.5 cm): the wrist (link 5) is 9 cm across, and with the tool level
//   any lower it would touch the table under a block standing on it (measured at 1.5 cm: every side grasp of a
//   table block of the seed's scene collided, most of them link 5 with the table). Side grasps reach blocks that a
//   top-down approach cannot: under the shelf, or on top of a tall stack;
// - angled: between the two, the tool's z axis 45 degrees from the vertical, pointing down at the block's centre
//   from one side, the jaws level either side of it. The wrist centre (17.5 cm behind the tool point) then stands
//   12 cm back from the block and 12 cm higher: it reaches blocks beside a wall (the wrist kept off it) and at the
//   far edge of the reach, where a top-down wrist would hit the wall or stretch past its reach, and a level one
//   would hit the table.
// Side and angled grasps are one family, the tool turned about the line its jaws close along (its y axis, kept
// level): they come in along the tool's z axis, lift or set down vertically at the block, and back out along it.
// Several yaws (or directions) and every IK branch are tried.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "puma_blocks/common/joint_distance.h"
#include "puma_blocks/model/inverse_kinematics.h"
#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/task/tool_line.h"

namespace puma_blocks {

/// \brief From above, from the side, or at 45 degrees between them (see the file comment).
enum class GraspKind { TopDown, Side, Angled };

/// \brief "top-down", "side" or "angled".
const char* toString(GraspKind kind);

/// \brief The kind named by toString, or nullopt.
std::optional<GraspKind> graspKindNamed(const std::string& name);

/// \brief rad: the angle of a grasp's tool z axis from straight down (0, pi/2, pi/4).
double graspTilt(GraspKind kind);

/// \brief m: how far above the block's centre a side grasp's tool point is (see the file comment).
inline constexpr double kSideGraspRise = 0.025;

/// \brief m: how far above the block's centre the tool point of a grasp of this kind is (kSideGraspRise for side
/// grasps, 0 for the others: the lowest point of an angled wrist, link 5, is 8 cm above the block's centre).
double graspRise(GraspKind kind);

/// \brief What the grasp is for: a pick takes the block off what it stands on, a place sets it down.
enum class GraspUse { Pick, Place };

/// \brief One way to hold a block at a place: the IK solution where the straight tool motion to the block
/// begins. The lines themselves are built on demand (graspLines), since most candidates are never needed.
/// - Top-down: the approach pose is `approach_height` above the block centre; the tool goes down to it and back
///   up the same line.
/// - Side and angled, pick: the approach pose is `approach_height` back along the tool's z axis from the contact;
///   the tool goes in, lifts the block by the set-down height, and backs out along its axis from that height.
/// - Side and angled, place: the approach pose is back along the axis and the set-down height up; the tool goes in,
///   sets the block down vertically, and backs out along its axis from the contact.
struct Grasp {
  GraspKind kind = GraspKind::TopDown;
  GraspUse use = GraspUse::Pick;
  /// rad about world z: top-down, the tool's yaw; side and angled, the azimuth of the direction the tool moves in.
  double yaw = 0.0;
  IkBranch branch;
  JointVector q_above{};  ///< where the approach begins (a transfer's end), on `branch`
  Pose above;             ///< tool pose there, base frame
  Pose contact;           ///< tool pose holding the block, base frame
  double set_down = 0.0;  ///< m: side and angled grasps' vertical lift or set-down at the contact
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  ///< the world's vertical in the base frame
};

/// \brief The straight tool motions of a grasp: `in` from the approach pose to the contact (the arm rests at
/// its end), `out` from the contact to where the next transfer begins. One line each for a top-down grasp, up
/// to two for side and angled grasps (one along the tool's axis and the short vertical one at the block).
struct GraspLines {
  std::vector<ToolLine> in, out;
  /// Where the next transfer starts: the end of `out`.
  const JointVector& departure() const { return out.back().qTo(); }
};

/// \brief The grasp's lines on its branch, or nullopt when the branch cannot follow one of them within the limits.
std::optional<GraspLines> graspLines(const RobotModel& model, const Grasp& grasp);

/// \brief World pose of a tool pointing straight down at `point` with the given yaw.
Pose topDownToolPose(const Eigen::Vector3d& point, double yaw);

/// \brief World pose of a tool at `point` whose z axis is turned `kind`'s tilt from straight down towards azimuth
/// `yaw`, its y axis (along which the jaws close) level and across that azimuth. A side tool points horizontally,
/// its x axis straight down.
Pose tiltedToolPose(const Eigen::Vector3d& point, double yaw, GraspKind kind);

/// \brief The pose of a block held with a grasp of this kind, in the tool frame (WorldState::held_in_tool).
Pose heldInTool(GraspKind kind);

/// \brief Every top-down grasp of a block centred at `block_centre` (world frame) reachable within the joint
/// limits for `yaw_count` yaws evenly spread over a full turn (kinematics only: collisions are the caller's, who
/// knows what is held and what may touch). Sorted by the joint distance
/// of q_above from `reference`, nearest first.
std::vector<Grasp> topDownGrasps(const RobotModel& model, const Pose& base_pose, const Eigen::Vector3d& block_centre,
                                 double approach_height, int yaw_count, const JointVector& reference,
                                 GraspUse use = GraspUse::Pick);

/// \brief Every side or angled grasp (`kind`) of a block centred at `block_centre` for `yaw_count` directions of
/// approach evenly spread over a full turn, reachable within the joint limits at the approach pose; sorted like
/// topDownGrasps.
std::vector<Grasp> tiltedGrasps(const RobotModel& model, const Pose& base_pose, const Eigen::Vector3d& block_centre,
                                GraspKind kind, double approach_distance, double set_down, int yaw_count,
                                const JointVector& reference, GraspUse use);

}  // namespace puma_blocks
