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

/// \brief The shortest time in which one joint, starting at rest, can be `distance` from where it started (at any
/// speed then): sqrt(2 d / a) when d <= v^2 / (2 a), else d / v + v / (2 a).
double fromRestTime(double distance, double max_velocity, double max_acceleration);

/// \brief A lower bound, sharper than restToRestBound, for a rest-to-rest motion whose ends are fixed stretches of
/// path: it must leave rest at leave.front() through every configuration of `leave`, in order, and come to rest at
/// arrive.front() having come through every configuration of `arrive`, in reverse order (both listed from the
/// rest outward; one configuration: no fixed stretch). The task's straight tool lines are such stretches.
///
/// Each stretch takes at least the time the slowest joint needs, from rest, to reach the farthest of its
/// configurations (fromRestTime). A joint that both stretches hold still (within `still_tolerance` rad) is at rest
/// where they end, so it makes its whole move between them, rest to rest (bangBangTime); no other joint can be
/// credited with more than restToRestBound. The bound is the larger of the two sums: for top-down tool lines on
/// the Puma 560, joint 1 is such a joint (the wrist centre stays above the tool point, and joint 1 follows it).
double zonedRestToRestBound(const std::vector<JointVector>& leave, const std::vector<JointVector>& arrive,
                            const KinematicLimits& limits, double still_tolerance = 1e-9);

/// \brief The sum of restToRestBound over consecutive configurations: a lower bound on any trajectory that is
/// at rest at each of them, in order.
double restToRestBound(const std::vector<JointVector>& rests, const KinematicLimits& limits);

}  // namespace puma_blocks
