#pragma once
// Top-down grasps of an upright cylinder: the tool's z axis points down through the block's axis, the tool
// point at the block's centre; the yaw about the vertical is free, so several yaws and every IK branch are tried.

#include <vector>

#include <Eigen/Core>

#include "puma_blocks/common/joint_distance.h"
#include "puma_blocks/model/inverse_kinematics.h"
#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/task/tool_line.h"

namespace puma_blocks {

/// \brief One way to hold a block at a place, seen from above: the IK solution with the tool `approach_height`
/// above the block centre. The vertical line down to the block is built on demand (approachLine), since most
/// candidates are never needed.
struct TopDownGrasp {
  double yaw = 0.0;          ///< rad, about world z
  IkBranch branch;
  JointVector q_above{};     ///< tool point `approach_height` above the block centre
  Pose above;                ///< tool pose there, base frame
  Pose contact;              ///< tool pose at the block centre, base frame
};

/// \brief The straight line from the grasp's approach pose down to the block on the grasp's branch, or nullopt
/// when the branch cannot follow it within the limits.
std::optional<ToolLine> approachLine(const RobotModel& model, const TopDownGrasp& grasp);

/// \brief World pose of a tool pointing straight down at `point` with the given yaw.
Pose topDownToolPose(const Eigen::Vector3d& point, double yaw);

/// \brief Every top-down grasp of a block centred at `block_centre` (world frame) reachable within the joint
/// limits for `yaw_count` yaws evenly spread over a full turn (kinematics only: collisions are the caller's, who
/// knows what is held and what may touch). Sorted by the joint distance
/// of q_above from `reference`, nearest first.
std::vector<TopDownGrasp> topDownGrasps(const RobotModel& model, const Pose& base_pose,
                                        const Eigen::Vector3d& block_centre, double approach_height, int yaw_count,
                                        const JointVector& reference);

}  // namespace puma_blocks
