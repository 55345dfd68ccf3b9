#include "puma_blocks/task/motion_measures.h"

#include <cmath>

#include "puma_blocks/common/joint_distance.h"
#include "puma_blocks/model/forward_kinematics.h"
#include "puma_blocks/task/trajectory_recheck.h"

namespace puma_blocks {

MotionMeasures measureMotion(const MeasureSpec& spec, const Trajectory& trajectory, double own0, double own1,
                             double t0, double t1) {
  constexpr double kLengthStep = 0.01;  // s between the states whose distances are summed
  MotionMeasures out;
  const RobotModel& robot = *spec.robot;
  const auto steps = static_cast<long>(std::ceil((own1 - own0) / kLengthStep));
  JointVector q = trajectory.at(own0).q;
  Eigen::Vector3d tool = (spec.base * toolPose(robot, q)).translation();
  for (long k = 1; k <= steps; ++k) {
    const JointVector next = trajectory.at(own0 + (own1 - own0) * static_cast<double>(k) / steps).q;
    const Eigen::Vector3d next_tool = (spec.base * toolPose(robot, next)).translation();
    out.joint_length += jointDistance(q, next);
    out.tool_length += (next_tool - tool).norm();
    q = next;
    tool = next_tool;
  }
  const auto [a, b] = sampleCover(trajectory, t0, t1);
  out.min_clearance = sampledClearance(*spec.scene, trajectory, a, b, spec.clearance_samples,
                                       std::numeric_limits<double>::infinity());
  return out;
}

MotionMeasures measureOnRun(const MeasureSpec& spec, const Trajectory& run, std::size_t run_first, std::size_t first,
                            std::size_t end) {
  const auto local = [&](std::size_t segment) { return run.segment_times[segment - run_first]; };
  const std::size_t run_end = run_first + run.segment_times.size();
  const double t0 = local(first).t0, t1 = local(end - 1).t1;
  // A neighbour within the run shares a blend arc with this motion; one outside it meets it at the run's rest.
  const double own0 = first > run_first ? 0.5 * (local(first - 1).t1 + t0) : t0;
  const double own1 = end < run_end ? 0.5 * (t1 + local(end).t0) : t1;
  return measureMotion(spec, run, own0, own1, t0, t1);
}

}  // namespace puma_blocks
