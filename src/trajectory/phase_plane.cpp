#include "phase_plane.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "joint_vector_math.h"
#include "rate_limits.h"

namespace puma_blocks::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One interval of the phase-plane grid. x = sigma_dot^2 is linear in sigma over it, sigma_ddot = u constant.
struct Interval {
  bool line = false;
  double length = 0.0;  // of sigma
  double cap = kInf;    // largest x the velocity limits allow anywhere on it
  // line: |sigma_ddot| <= accel, exactly.
  double accel = 0.0;
  // curved: q' and q'' at its two ends.
  JointVector p0{}, s0{}, p1{}, s1{};
};

struct URange {
  double lo = -kInf, hi = kInf;
};

// Adds -limit <= c u + d <= limit to the range of u.
void constrain(URange& r, double c, double d, double limit) {
  if (std::abs(c) < kNegligibleDerivative) {
    if (std::abs(d) > limit) r.lo = kInf;  // no u helps: infeasible
    return;
  }
  const double b1 = (limit - d) / c, b2 = (-limit - d) / c;
  r.hi = std::min(r.hi, c > 0.0 ? b1 : b2);
  r.lo = std::max(r.lo, c > 0.0 ? b2 : b1);
}

// The sigma_ddot that the limits at both ends of a curved interval allow when it is entered at x0.
URange accelerationRange(const Interval& iv, double x0, const JointVector& a) {
  URange r;
  const double two_d = 2.0 * iv.length;
  for (std::size_t i = 0; i < kDof; ++i) {
    constrain(r, iv.p0[i], iv.s0[i] * x0, a[i]);
    // At the far end x1 = x0 + 2 d u.
    constrain(r, iv.p1[i] + two_d * iv.s1[i], iv.s1[i] * x0, a[i]);
  }
  r.lo = std::max(r.lo, -x0 / two_d);  // x1 >= 0
  return r;
}

// A constraint alpha x0 + beta u <= gamma on the start x0 of a curved interval and its sigma_ddot u.
struct HalfPlane {
  double alpha, beta, gamma;
};

// The constraints of a curved interval: the acceleration limits at both ends (x1 = x0 + 2 d u), x1 >= 0 and
// x1 <= x1_max. Returns how many were written.
std::size_t halfPlanes(const Interval& iv, double x1_max, const JointVector& a, HalfPlane* out) {
  const double two_d = 2.0 * iv.length;
  std::size_t n = 0;
  for (std::size_t i = 0; i < kDof; ++i) {
    // -a <= p u + s x <= a at each end.
    const double p1 = iv.p1[i] + two_d * iv.s1[i];
    out[n++] = {iv.s0[i], iv.p0[i], a[i]};
    out[n++] = {-iv.s0[i], -iv.p0[i], a[i]};
    out[n++] = {iv.s1[i], p1, a[i]};
    out[n++] = {-iv.s1[i], -p1, a[i]};
  }
  out[n++] = {1.0, two_d, x1_max};
  out[n++] = {-1.0, -two_d, 0.0};
  return n;
}

// The largest x0 in [0, cap] for which some u satisfies every half-plane, given that x0 = 0 does (with u = 0).
// Feasibility fails first where an upper bound on u, (gamma - alpha x) / beta with beta > 0, meets a lower bound
// (beta < 0), or where a constraint without u bounds x directly: the smallest such crossing above 0.
//
// The pairs are the timing's innermost loop (about 13 x 13 an interval; a third of a blended timing when each pair
// had a branch). The lower bounds are laid out in columns two wide, SSE2's width and x86-64's baseline (wider
// vectors without AVX go through the stack, slower than scalar code), each lane keeping a minimum of its own: no
// branch, a division for two pairs. A minimum is the same whatever the order of its values (the zero returned is
// always +0), so the answers are those of the pair-by-pair loop.
double largestFeasibleStart(const HalfPlane* h, std::size_t n, double cap) {
  constexpr std::size_t kLanes = 2;
  typedef double Lanes __attribute__((vector_size(kLanes * sizeof(double))));  // GCC's and Clang's vectors
  constexpr std::size_t kMax = 4 * kDof + 2;
  constexpr std::size_t kPadded = (kMax + kLanes - 1) / kLanes * kLanes;
  // A padding column has slope 0: never a crossing.
  alignas(16) double la[kPadded] = {}, lb[kPadded] = {}, lg[kPadded] = {};
  std::size_t lowers = 0;
  double best = cap;
  for (std::size_t j = 0; j < n; ++j) {
    if (h[j].beta < -kNegligibleDerivative) {
      la[lowers] = h[j].alpha;
      lb[lowers] = h[j].beta;
      lg[lowers] = h[j].gamma;
      ++lowers;
    } else if (std::abs(h[j].beta) <= kNegligibleDerivative && h[j].alpha > 0.0) {
      best = std::min(best, h[j].gamma / h[j].alpha);
    }
  }
  const std::size_t columns = (lowers + kLanes - 1) / kLanes * kLanes;
  const Lanes inf = {kInf, kInf}, zero = {0.0, 0.0};
  Lanes lane_best = {best, best};
  for (std::size_t i = 0; i < n; ++i) {
    if (!(h[i].beta > kNegligibleDerivative)) continue;
    const Lanes ua = zero + h[i].alpha, ub = zero + h[i].beta, ug = zero + h[i].gamma;
    for (std::size_t k = 0; k < columns; k += kLanes) {
      Lanes a, b, g;
      std::memcpy(&a, la + k, sizeof a);
      std::memcpy(&b, lb + k, sizeof b);
      std::memcpy(&g, lg + k, sizeof g);
      // upper_i(x) = (gamma_i - alpha_i x) / beta_i >= lower_k(x) = (gamma_k - alpha_k x) / beta_k, beta_k < 0:
      // multiplied by beta_i (-beta_k) > 0: (gamma_i - alpha_i x)(-beta_k) >= (gamma_k - alpha_k x) beta_i.
      const Lanes slope = a * ub - ua * b;  // x coefficient, must keep <= rhs
      const Lanes rhs = ug * -b + g * ub;
      const Lanes crossing = slope > 0.0 ? rhs / slope : inf;
      lane_best = crossing < lane_best ? crossing : lane_best;
    }
  }
  for (std::size_t l = 0; l < kLanes; ++l) best = std::min(best, lane_best[l]);
  return best > 0.0 ? best : 0.0;
}

// The largest x at the start of `iv` from which its end can be reached at x1 <= x1_max.
double fastestStart(const Interval& iv, double cap, double x1_max, const JointVector& a) {
  if (iv.line) return std::min(cap, x1_max + 2.0 * iv.accel * iv.length);
  HalfPlane planes[4 * kDof + 2];
  const std::size_t n = halfPlanes(iv, x1_max, a, planes);
  return largestFeasibleStart(planes, n, cap);
}

// The largest x at the end of `iv` entered at x0 (feasible), at most x1_max.
double fastestEnd(const Interval& iv, double x0, double x1_max, const JointVector& a) {
  if (iv.line) return std::min(x1_max, x0 + 2.0 * iv.accel * iv.length);
  const URange r = accelerationRange(iv, x0, a);
  double u = std::min(r.hi, (x1_max - x0) / (2.0 * iv.length));
  u = std::max(u, r.lo);
  return std::clamp(x0 + 2.0 * iv.length * u, 0.0, x1_max);
}

double velocityCap(const JointVector& dq, double pad, const JointVector& v) {
  double cap = kInf;
  for (std::size_t i = 0; i < kDof; ++i) {
    const double f = std::abs(dq[i]) + pad;
    if (f > kNegligibleDerivative) cap = std::min(cap, v[i] * v[i] / (f * f));
  }
  return cap;
}

// The intervals of one curve, appended to `out`; returns how many.
std::size_t splitCurve(const PathCurve& curve, const JointVector& v, const JointVector& a, double max_turn,
                       std::vector<Interval>& out) {
  const double length = curve.length();
  if (!(length > 0.0)) return 0;
  const DerivativeBounds& b = curve.bounds();
  if (!moves(b)) return 0;
  if (*std::max_element(b.second.begin(), b.second.end()) == 0.0) {
    const RateLimits r = lineRateLimits(b, v, a);
    Interval iv;
    iv.line = true;
    iv.length = length;
    iv.accel = r.accel;
    iv.cap = r.rate * r.rate;
    out.push_back(iv);
    return 1;
  }
  // Curvature (|q''| with |q'| = 1) bounds the turn per unit sigma.
  const double curvature = toEigen(b.second).norm();
  const auto n = static_cast<std::size_t>(std::max(2.0, std::ceil(length * curvature / max_turn)));
  const double d = length / static_cast<double>(n);
  const double turn = d * curvature;
  const double pad = turn * turn / 8.0;  // a unit harmonic exceeds its end values by at most this in between
  JointVector vs{};
  for (std::size_t i = 0; i < kDof; ++i) vs[i] = v[i] * kCurvedLimitSafety;
  CurvePoint start = curve.at(0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const CurvePoint end = curve.at(length * static_cast<double>(k + 1) / static_cast<double>(n));
    Interval iv;
    iv.length = d;
    iv.p0 = start.dq;
    iv.s0 = start.ddq;
    iv.p1 = end.dq;
    iv.s1 = end.ddq;
    iv.cap = std::min(velocityCap(start.dq, pad, vs), velocityCap(end.dq, pad, vs));
    out.push_back(iv);
    start = end;
  }
  return n;
}

}  // namespace

std::vector<MotionProfile> timeCurveChain(const std::vector<std::shared_ptr<const PathCurve>>& curves,
                                          const std::vector<bool>& stops, const JointVector& v,
                                          const JointVector& a, double max_turn) {
  JointVector a_curved{};
  for (std::size_t i = 0; i < kDof; ++i) a_curved[i] = a[i] * kCurvedLimitSafety;

  std::vector<Interval> intervals;
  std::vector<std::size_t> first(curves.size() + 1, 0);  // first interval of each curve
  std::vector<bool> stop_node{true};                        // per node: at rest
  for (std::size_t c = 0; c < curves.size(); ++c) {
    first[c] = intervals.size();
    if (stops[c]) stop_node.back() = true;
    const std::size_t n = splitCurve(*curves[c], v, a, max_turn, intervals);
    for (std::size_t k = 0; k < n; ++k) stop_node.push_back(false);
  }
  first[curves.size()] = intervals.size();
  stop_node.back() = true;

  const std::size_t n = intervals.size();
  std::vector<double> cap(n + 1, kInf);
  for (std::size_t k = 0; k <= n; ++k) {
    if (stop_node[k]) {
      cap[k] = 0.0;
      continue;
    }
    cap[k] = std::min(intervals[k - 1].cap, intervals[k].cap);
  }
  std::vector<double> x_max(n + 1, 0.0);
  for (std::size_t k = n; k-- > 0;)
    x_max[k] = std::min(cap[k], fastestStart(intervals[k], cap[k], x_max[k + 1], intervals[k].line ? a : a_curved));
  std::vector<double> x(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k)
    x[k + 1] = fastestEnd(intervals[k], x[k], x_max[k + 1], intervals[k].line ? a : a_curved);

  std::vector<MotionProfile> profiles;
  profiles.reserve(curves.size());
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const std::size_t i0 = first[c], i1 = first[c + 1];
    if (i0 == i1) {
      profiles.push_back(MotionProfile::cruise(0.0, 0.0));
    } else if (intervals[i0].line) {
      const Interval& iv = intervals[i0];
      profiles.push_back(MotionProfile::transition(iv.length, std::sqrt(x[i0]), std::sqrt(x[i1]), std::sqrt(iv.cap),
                                                   iv.accel));
    } else {
      std::vector<double> rates;
      for (std::size_t k = i0; k <= i1; ++k) rates.push_back(std::sqrt(x[k]));
      profiles.push_back(MotionProfile::fromNodeRates(curves[c]->length(), rates));
    }
  }
  return profiles;
}

}  // namespace puma_blocks::detail
