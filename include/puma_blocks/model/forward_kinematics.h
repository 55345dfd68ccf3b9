#pragma once
// Forward kinematics: free functions over an immutable RobotModel. Allocation-free; results go into
// caller-owned storage, so one LinkPoses per thread makes them thread safe.

#include <array>
#include <cstddef>

#include "puma_blocks/common/types.h"
#include "puma_blocks/model/robot_model.h"

namespace puma_blocks {

/// \brief Poses of every link of a model, in the base frame (DH frame 0), indexed like RobotModel::links().
struct LinkPoses {
  std::array<Pose, RobotModel::kMaxLinks> pose;
};

/// \brief Poses of all links from the URDF joint tree (joint origins and axes). Allocation-free.
void computeLinkPoses(const RobotModel& model, const JointVector& q, LinkPoses& out);

/// \brief Poses of links 0 .. link_count - 1 only (at most all of them); the others are left as they were.
/// Parents come before children in RobotModel::links(), so these poses need no others. For callers that
/// carry everything in the frames of the first links (the collision checker: the links a joint moves).
void computeLinkPoses(const RobotModel& model, const JointVector& q, LinkPoses& out, std::size_t link_count);

/// \brief The same into `poses[0 .. link_count)`, which must be constructed Pose objects.
void computeLinkPoses(const RobotModel& model, const JointVector& q, Pose* poses, std::size_t link_count);

/// \brief The standard-DH product A1(q1)...A6(q6) for a DH table (flange in the base frame).
Pose dhProduct(const std::array<DhRow, kDof>& dh, const JointVector& q);

/// \brief Flange pose in the base frame: the DH product of the model's table (with its precomputed
/// cos/sin of alpha, so only the six joint angles need trig). Allocation-free.
Pose flangePose(const RobotModel& model, const JointVector& q);

/// \brief Tool (grasp point) pose in the base frame.
inline Pose toolPose(const RobotModel& model, const JointVector& q) { return flangePose(model, q) * model.toolOffset(); }

}  // namespace puma_blocks
