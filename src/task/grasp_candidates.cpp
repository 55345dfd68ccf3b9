#include "puma_blocks/task/grasp_candidates.h"

#include <algorithm>
#include <cmath>

namespace puma_blocks {

Pose topDownToolPose(const Eigen::Vector3d& point, double yaw) {
  Pose p = Pose::Identity();
  // z down: a half turn about x, then the yaw about the world vertical.
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
               Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  p.translation() = point;
  return p;
}

std::optional<ToolLine> approachLine(const RobotModel& model, const TopDownGrasp& grasp) {
  return ToolLine::make(model, grasp.above, grasp.contact, grasp.branch, grasp.q_above);
}


std::vector<TopDownGrasp> topDownGrasps(const RobotModel& model, const Pose& base_pose,
                                        const Eigen::Vector3d& block_centre, double approach_height, int yaw_count,
                                        const JointVector& reference) {
  std::vector<TopDownGrasp> grasps;
  const Pose world_to_base = base_pose.inverse();
  for (int k = 0; k < yaw_count; ++k) {
    const double yaw = 2.0 * M_PI * k / yaw_count;
    const Pose contact = world_to_base * topDownToolPose(block_centre, yaw);
    const Pose above = world_to_base * topDownToolPose(block_centre + Eigen::Vector3d(0, 0, approach_height), yaw);
    IkSolutions solutions;
    solveIkTool(model, above, solutions, reference);
    for (const IkSolution& sol : solutions) grasps.push_back(TopDownGrasp{yaw, sol.branch, sol.q, above, contact});
  }
  std::stable_sort(grasps.begin(), grasps.end(), [&](const TopDownGrasp& a, const TopDownGrasp& b) {
    return jointDistance(a.q_above, reference) < jointDistance(b.q_above, reference);
  });
  return grasps;
}

}  // namespace puma_blocks
