#pragma once
// The final re-check of a timed trajectory against a scene: continuous, not sampled, wherever a distance bound
// can vouch for it; state by state at a fine resolution where it cannot.

#include <cstdint>
#include <utility>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/common/types.h"
#include "puma_blocks/trajectory/trajectory.h"

namespace puma_blocks {

/// \brief How a time interval of a trajectory is re-checked.
struct RecheckOptions {
  double check_step = 0.0025;  ///< m: resolution of the state-by-state fallback (no point moves more between checks)
  /// rad/s^2, per joint: the trajectory's acceleration bounds. Between two samples h apart a joint leaves the
  /// chord by at most a h^2 / 8; the boxes below are widened by twice that.
  JointVector acceleration{};
};

/// \brief What a re-check found.
struct RecheckResult {
  bool valid = true;
  double t = 0.0;        ///< valid false: the time of a colliding state
  JointVector q{};       ///< valid false: that state
  std::uint64_t exact_checks = 0;  ///< states checked one by one (isValid)
  std::uint64_t bounds = 0;        ///< distance bounds computed (safeMotionFraction)
};

/// \brief Checks the trajectory on [t0, t1] against `checker`'s scene.
///
/// Works on the trajectory's own samples in [t0, t1] (t0 and t1 are expected to be samples, as span ends are).
/// From a sample q_a, CollisionChecker::safeMotionFraction for the joint box spanned by the next w samples
/// (widened by the acceleration term) proves every configuration in that box valid, and with it the continuous
/// trajectory between those samples: the window doubles while that works and halves when not. Where not even
/// one interval can be proven so, its chord is checked state by state at `check_step`, as a sampled re-check
/// would (the acceleration term is then below the resolution). The sample at t0 is taken as checked (the
/// previous interval's end, or a validated start). Allocation-free.
RecheckResult recheckTrajectory(const CollisionChecker& checker, const Trajectory& trajectory, double t0, double t1,
                                const RecheckOptions& options);

/// \brief The sample instants at or just outside [t0, t1] (a motion's interval need not start or end on a sample),
/// for recheckTrajectory() over that interval. The trajectory must have samples.
std::pair<double, double> sampleCover(const Trajectory& trajectory, double t0, double t1);

/// \brief The smallest clearance (CollisionChecker::clearance) over `samples` of the trajectory's samples in
/// [t0, t1], evenly spread, or `at_most` if that is smaller (a running minimum: pairs farther are not measured).
double sampledClearance(const CollisionChecker& checker, const Trajectory& trajectory, double t0, double t1,
                        int samples, double at_most);

}  // namespace puma_blocks
