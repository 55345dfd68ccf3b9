#pragma once
// What solution.json reports of a motion besides its times: how long its path is, in joint space and at the tool,
// and how near it comes to the scene, measured along the timed trajectory.

#include <cstddef>
#include <limits>
#include <memory>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/common/types.h"
#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/trajectory/trajectory.h"

namespace puma_blocks {

/// \brief A motion's lengths and clearance.
struct MotionMeasures {
  double joint_length = 0.0;  ///< rad, summed over states 0.01 s apart
  double tool_length = 0.0;   ///< m, the tool point's path over the same states
  double min_clearance = std::numeric_limits<double>::infinity();  ///< m, over the samples measured
};

/// \brief What a motion is measured with.
struct MeasureSpec {
  std::shared_ptr<const RobotModel> robot;
  Pose base = Pose::Identity();                   ///< the robot's base in the world
  std::shared_ptr<const CollisionChecker> scene;  ///< the clearance is measured from this scene
  int clearance_samples = 24;                     ///< of the trajectory's samples in the motion, evenly spread
};

/// \brief Measures a motion on `trajectory`: its lengths over [own0, own1] (the time it owns: consecutive motions
/// split the blend arc they share in the middle), its clearance over the samples covering [t0, t1].
MotionMeasures measureMotion(const MeasureSpec& spec, const Trajectory& trajectory, double own0, double own1,
                             double t0, double t1);

/// \brief Measures the motion made of segments [first, end) on `run`, the blended run starting at segment
/// `run_first` timed alone from t = 0 (SpanTimings::runTrajectory): the time it owns is split from its neighbours'
/// in the run as on the whole trajectory, and where a neighbour is in another run the split is the rest between.
MotionMeasures measureOnRun(const MeasureSpec& spec, const Trajectory& run, std::size_t run_first, std::size_t first,
                            std::size_t end);

}  // namespace puma_blocks
