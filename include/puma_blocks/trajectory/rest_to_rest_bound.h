#pragma once
// The shortest time in which the arm can go from rest at one configuration to rest at another under its joint
// limits, whatever the path: each joint alone needs its bang-bang time, so the slowest joint's is a lower bound.

#include <vector>

#include "puma_blocks/common/types.h"
#include "puma_blocks/trajectory/kinematic_limits.h"

namespace puma_blocks {

/// \brief T_j(d): the time-optimal rest-to-rest move of a joint over distance d >= 0 with speed limit v and
/// acceleration limit a: 2 sqrt(d / a) when d < v^2 / a (it never reaches v), else d / v + v / a.
double bangBangTime(double distance, double max_velocity, double max_acceleration);

/// \brief T(a, b) = max over joints of T_j(|b_j - a_j|) under limits.velocityLimits() and accelerationLimits().
/// A straight joint-space line from a to b, timed time-optimally, takes exactly this long.
double restToRestBound(const JointVector& from, const JointVector& to, const KinematicLimits& limits);

/// \brief The sum of restToRestBound over consecutive configurations: a lower bound on any trajectory that is
/// at rest at each of them, in order.
double restToRestBound(const std::vector<JointVector>& rests, const KinematicLimits& limits);

}  // namespace puma_blocks
