#pragma once
// Shared by the trajectory tests: the shipped limits and the joint-space geometry the checks measure with.

#include <algorithm>
#include <cmath>
#include <vector>

#include "puma_blocks/common/types.h"
#include "puma_blocks/trajectory/kinematic_limits.h"

namespace puma_blocks::test {

inline KinematicLimits pumaLimits() { return loadKinematicLimits(defaultLimitsPath()); }

inline double norm(const JointVector& a) {
  double s = 0.0;
  for (double x : a) s += x * x;
  return std::sqrt(s);
}

inline JointVector sub(const JointVector& a, const JointVector& b) {
  JointVector d{};
  for (std::size_t i = 0; i < kDof; ++i) d[i] = a[i] - b[i];
  return d;
}

/// Euclidean distance from q to the segment [a, b].
inline double distanceToSegment(const JointVector& q, const JointVector& a, const JointVector& b) {
  const JointVector d = sub(b, a), w = sub(q, a);
  double dd = 0.0, wd = 0.0;
  for (std::size_t i = 0; i < kDof; ++i) dd += d[i] * d[i], wd += w[i] * d[i];
  const double t = dd > 0.0 ? std::clamp(wd / dd, 0.0, 1.0) : 0.0;
  JointVector r{};
  for (std::size_t i = 0; i < kDof; ++i) r[i] = w[i] - t * d[i];
  return norm(r);
}

/// Euclidean distance from q to the polyline (nearest point over all its segments).
inline double distanceToPolyline(const JointVector& q, const std::vector<JointVector>& polyline) {
  double best = 1e300;
  for (std::size_t j = 0; j + 1 < polyline.size(); ++j)
    best = std::min(best, distanceToSegment(q, polyline[j], polyline[j + 1]));
  return best;
}

}  // namespace puma_blocks::test
