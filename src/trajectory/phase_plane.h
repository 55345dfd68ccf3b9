#pragma once
// Private: the time-optimal timing of a chain of joint-space curves (lines and blend arcs) that meet with
// continuous tangents, by a backward and a forward pass over the phase plane (sigma, sigma_dot^2), in the
// manner of Kunz & Stilman (RSS 2012) and of the reachability analysis of Pham & Pham (TOPP-RA, 2018).

#include <memory>
#include <vector>

#include "puma_blocks/common/types.h"
#include "puma_blocks/trajectory/motion_profile.h"
#include "puma_blocks/trajectory/path_curve.h"

namespace puma_blocks::detail {

/// \brief The largest turn (rad of arc angle) of one phase-plane interval on a curved piece, by default
/// (TimingOptions::max_interval_turn). The constraints are imposed at the interval's ends; in between they can be
/// exceeded by about turn^2 / 8 of their value, which the safety factor below absorbs.
inline constexpr double kMaxIntervalTurn = 0.04;
/// \brief Limits on curved pieces are multiplied by this (see kMaxIntervalTurn). Lines are timed exactly.
inline constexpr double kCurvedLimitSafety = 0.998;

/// \brief Times `curves` as one motion that starts and ends at rest and stops at node k (the start of curve k,
/// 0 < k < curves.size()) where `stops[k]`; `stops` has curves.size() + 1 entries.
///
/// A line (zero second derivative) is one interval, timed exactly with MotionProfile::transition between the
/// rates at its ends. Any other curve is split into equal intervals of at most `max_turn` of turn, each
/// with a constant sigma_ddot, and the joint limits |q_i' sigma_dot| <= v_i, |q_i' sigma_ddot + q_i''
/// sigma_dot^2| <= a_i are imposed at both ends of every interval (with kCurvedLimitSafety). The backward pass
/// finds the fastest rate at each node from which the end (and every stop) can still be reached; the forward
/// pass then accelerates as hard as the limits and those rates allow: the time-optimal profile on this grid.
/// Returns one profile per curve, in order. Deterministic; allocation proportional to the grid.
std::vector<MotionProfile> timeCurveChain(const std::vector<std::shared_ptr<const PathCurve>>& curves,
                                          const std::vector<bool>& stops, const JointVector& v,
                                          const JointVector& a, double max_turn = kMaxIntervalTurn);

}  // namespace puma_blocks::detail
