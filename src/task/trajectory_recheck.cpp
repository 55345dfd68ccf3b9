#include "puma_blocks/task/trajectory_recheck.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace puma_blocks {

namespace {

// Checks the chord a -> b state by state at `check_step` (b included, a not), but for the states at fractions up
// to `covered`, which a bound has proven free; false at the first collision.
bool chordValid(const CollisionChecker& checker, const JointVector& a, const JointVector& b, double check_step,
                double covered, RecheckResult& result, double& fraction) {
  double sweep = 0.0;
  for (std::size_t j = 0; j < kDof; ++j) sweep += std::abs(b[j] - a[j]) * checker.jointReach()[j];
  const int n = std::max(1, static_cast<int>(std::ceil(sweep / check_step)));
  for (int k = 1; k <= n; ++k) {
    if (static_cast<double>(k) / n <= covered) continue;
    JointVector x{};
    for (std::size_t j = 0; j < kDof; ++j) x[j] = a[j] + (b[j] - a[j]) * k / n;
    ++result.exact_checks;
    if (!checker.isValid(x)) {
      result.q = x;
      fraction = static_cast<double>(k) / n;
      return false;
    }
  }
  return true;
}

}  // namespace

namespace {

// The trajectory's samples in [t0, t1], as [first, end); a span's ends are samples, a tolerance covers other times.
std::pair<std::vector<TrajectoryPoint>::const_iterator, std::vector<TrajectoryPoint>::const_iterator> samplesWithin(
    const Trajectory& trajectory, double t0, double t1) {
  const std::vector<TrajectoryPoint>& p = trajectory.points;
  const auto byTime = [](const TrajectoryPoint& x, double t) { return x.t < t; };
  const auto first = std::lower_bound(p.begin(), p.end(), t0 - 1e-9, byTime);
  return {first, std::lower_bound(first, p.end(), t1 + 1e-9, byTime)};
}

}  // namespace

std::pair<double, double> sampleCover(const Trajectory& trajectory, double t0, double t1) {
  const auto& p = trajectory.points;
  const auto byTime = [](const TrajectoryPoint& a, double t) { return a.t < t; };
  auto first = std::lower_bound(p.begin(), p.end(), t0 - 1e-9, byTime);
  if (first != p.begin() && (first == p.end() || first->t > t0 + 1e-9)) --first;
  auto last = std::lower_bound(p.begin(), p.end(), t1 - 1e-9, byTime);
  if (last == p.end()) --last;
  return {first->t, last->t};
}

double sampledClearance(const CollisionChecker& checker, const Trajectory& trajectory, double t0, double t1,
                        int samples, double at_most) {
  const auto [first, end] = samplesWithin(trajectory, t0, t1);
  const std::ptrdiff_t n = end - first;
  if (n <= 0 || samples <= 0) return at_most;
  const std::ptrdiff_t stride = std::max<std::ptrdiff_t>(1, n / samples);
  for (std::ptrdiff_t i = 0; i < n; i += stride) at_most = std::min(at_most, checker.clearance(first[i].q, at_most));
  return at_most;
}

RecheckResult recheckTrajectory(const CollisionChecker& checker, const Trajectory& trajectory, double t0, double t1,
                                const RecheckOptions& options) {
  RecheckResult result;
  const auto [first, end] = samplesWithin(trajectory, t0, t1);
  const int last = static_cast<int>(end - first) - 1;
  int a = 0, w = 8;
  while (a < last) {
    w = std::min(w, last - a);
    const JointVector& anchor = first[a].q;
    double h = 0.0;
    for (int i = a; i < a + w; ++i) h = std::max(h, first[i + 1].t - first[i].t);
    // Twice the limits: the timing meets them to a tolerance, and the term is tiny either way (~1e-4 rad).
    JointVector box{}, widen{};
    for (std::size_t j = 0; j < kDof; ++j) widen[j] = 2.0 * std::abs(options.acceleration[j]) * h * h / 8.0;
    for (int i = a + 1; i <= a + w; ++i)
      for (std::size_t j = 0; j < kDof; ++j) box[j] = std::max(box[j], std::abs(first[i].q[j] - anchor[j]));
    for (std::size_t j = 0; j < kDof; ++j) box[j] += widen[j];
    ++result.bounds;
    const double f = checker.safeMotionFraction(anchor, box, 1.0);
    if (f >= 1.0) {
      a += w;
      w *= 2;
      continue;
    }
    // The box scaled by f still holds: the samples (with their bulge) inside it are covered, and the
    // trajectory up to them. Resume from the last of them with a window of the size that was covered.
    int reached = a;
    for (int i = a + 1; i <= a + w; ++i) {
      bool inside = true;
      for (std::size_t j = 0; j < kDof && inside; ++j)
        inside = std::abs(first[i].q[j] - anchor[j]) + widen[j] <= f * box[j];
      if (!inside) break;
      reached = i;
    }
    if (reached > a) {
      w = reached - a;
      a = reached;
      continue;
    }
    if (w > 1) {
      w = 1;
      continue;
    }
    // The bound's box scaled by f holds the chord's states up to the fraction f of it (the box is the chord's
    // own, widened): those are free, and not checked again. The others are the full grid's, so the first
    // collision found is the same.
    const double covered = f;
    double fraction = 0.0;
    if (!chordValid(checker, anchor, first[a + 1].q, options.check_step, covered, result, fraction)) {
      result.valid = false;
      result.t = first[a].t + (first[a + 1].t - first[a].t) * fraction;
      return result;
    }
    ++a;
  }
  return result;
}

}  // namespace puma_blocks
