#pragma once
// Private: from a curve's derivative bounds and the joint limits, the limits on its parameter's rate
// and acceleration that keep every joint within its limits.

#include <vector>

#include "puma_blocks/common/types.h"
#include "puma_blocks/trajectory/path_curve.h"

namespace puma_blocks::detail {

/// Bounds below which a derivative counts as zero (the joint does not move along the curve).
inline constexpr double kNegligibleDerivative = 1e-12;

/// \brief Limits on sigma_dot and |sigma_ddot| for a straight line.
struct RateLimits {
  double rate = 0.0;   ///< sigma_dot <= rate
  double accel = 0.0;  ///< |sigma_ddot| <= accel
  bool moves() const { return rate > 0.0; }
};

/// \brief True if some joint moves along a curve with these bounds.
bool moves(const DerivativeBounds& bounds);

/// \brief Exact limits for a line (bounds.second ignored, zero for a line): rate = min v_i / first_i,
/// accel = min a_i / first_i. rate = 0 if no joint moves.
RateLimits lineRateLimits(const DerivativeBounds& bounds, const JointVector& v, const JointVector& a);

/// \brief Rest-to-rest rates at the n + 1 nodes of n equal intervals of length `interval`, each interval with
/// its own bounds, with constant sigma_ddot inside each interval (see MotionProfile::fromNodeRates).
///
/// With x = sigma_dot^2 linear in sigma over an interval, the limits hold on the whole interval if
/// first_i^2 max(x) <= v_i^2 and first_i |sigma_ddot| + second_i max(x) <= a_i. The rates are the largest
/// that satisfy this: caps per node, a forward pass (reachable from rest at the start) and a backward pass
/// (able to stop at the end), each step solved in closed form for its larger end. An interval in which no
/// joint moves is given `fallback` bounds (so that its rate stays finite). Deterministic.
std::vector<double> restToRestNodeRates(const std::vector<DerivativeBounds>& intervals, double interval,
                                        const DerivativeBounds& fallback, const JointVector& v,
                                        const JointVector& a);

}  // namespace puma_blocks::detail
