#include "rate_limits.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace puma_blocks::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Largest x = sigma_dot^2 allowed anywhere on an interval with bounds b.
double squaredRateCap(const DerivativeBounds& b, const JointVector& v, const JointVector& a) {
  double cap = kInf;
  for (std::size_t i = 0; i < kDof; ++i) {
    if (b.first[i] > kNegligibleDerivative) cap = std::min(cap, v[i] * v[i] / (b.first[i] * b.first[i]));
    if (b.second[i] > 0.0) cap = std::min(cap, a[i] / b.second[i]);
  }
  return cap;
}

// Largest x1 reachable from x0 over an interval of length d with x1 the larger end:
// first_i (x1 - x0) / (2 d) + second_i x1 <= a_i for every moving joint.
double squaredRateStep(const DerivativeBounds& b, const JointVector& a, double d, double x0) {
  double x1 = kInf;
  for (std::size_t i = 0; i < kDof; ++i)
    if (b.first[i] > kNegligibleDerivative)
      x1 = std::min(x1, (x0 + 2.0 * d * a[i] / b.first[i]) / (1.0 + 2.0 * d * b.second[i] / b.first[i]));
  return x1;
}

}  // namespace

bool moves(const DerivativeBounds& bounds) {
  return std::any_of(bounds.first.begin(), bounds.first.end(), [](double f) { return f > kNegligibleDerivative; });
}

RateLimits lineRateLimits(const DerivativeBounds& b, const JointVector& v, const JointVector& a) {
  if (!moves(b)) return {};
  RateLimits r{kInf, kInf};
  for (std::size_t i = 0; i < kDof; ++i) {
    if (b.first[i] <= kNegligibleDerivative) continue;
    r.rate = std::min(r.rate, v[i] / b.first[i]);
    r.accel = std::min(r.accel, a[i] / b.first[i]);
  }
  return r;
}

std::vector<double> restToRestNodeRates(const std::vector<DerivativeBounds>& intervals, double interval,
                                        const DerivativeBounds& fallback, const JointVector& v,
                                        const JointVector& a) {
  const std::size_t n = intervals.size();
  auto boundsOf = [&](std::size_t j) -> const DerivativeBounds& {
    return moves(intervals[j]) ? intervals[j] : fallback;
  };
  std::vector<double> x(n + 1, 0.0);
  for (std::size_t k = 1; k < n; ++k)
    x[k] = std::min(squaredRateCap(boundsOf(k - 1), v, a), squaredRateCap(boundsOf(k), v, a));
  for (std::size_t k = 1; k <= n; ++k) x[k] = std::min(x[k], squaredRateStep(boundsOf(k - 1), a, interval, x[k - 1]));
  for (std::size_t k = n; k-- > 0;) x[k] = std::min(x[k], squaredRateStep(boundsOf(k), a, interval, x[k + 1]));
  std::vector<double> rates(n + 1);
  for (std::size_t k = 0; k <= n; ++k) rates[k] = std::sqrt(x[k]);
  return rates;
}

}  // namespace puma_blocks::detail
