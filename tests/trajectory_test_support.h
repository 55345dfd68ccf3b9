#pragma once
// Shared by the trajectory tests: the shipped limits and the joint-space geometry the checks measure with.

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "puma_blocks/common/types.h"
#include "puma_blocks/trajectory/kinematic_limits.h"
#include "puma_blocks/trajectory/time_parameterization.h"
#include "puma_blocks/trajectory/trajectory.h"

namespace puma_blocks::test {

inline KinematicLimits pumaLimits() { return loadKinematicLimits(defaultLimitsPath()); }

/// The blended timing, corners rounded within `max_deviation` (rad).
inline TimingOptions blendedTiming(double max_deviation) {
  TimingOptions options;
  options.blend = true;
  options.max_deviation = max_deviation;
  return options;
}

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

/// Two timings the same to the bit: every point, segment time and blend.
inline void expectSameTiming(const Trajectory& got, const Trajectory& fresh) {
  ASSERT_EQ(got.points.size(), fresh.points.size());
  for (std::size_t k = 0; k < got.points.size(); ++k) {
    ASSERT_EQ(got.points[k].t, fresh.points[k].t) << k;
    ASSERT_EQ(got.points[k].q, fresh.points[k].q) << k;
    ASSERT_EQ(got.points[k].qd, fresh.points[k].qd) << k;
    ASSERT_EQ(got.points[k].qdd, fresh.points[k].qdd) << k;
  }
  ASSERT_EQ(got.segment_times.size(), fresh.segment_times.size());
  for (std::size_t k = 0; k < got.segment_times.size(); ++k) {
    EXPECT_EQ(got.segment_times[k].t0, fresh.segment_times[k].t0) << k;
    EXPECT_EQ(got.segment_times[k].t1, fresh.segment_times[k].t1) << k;
  }
  ASSERT_EQ(got.blends.size(), fresh.blends.size());
  for (std::size_t k = 0; k < got.blends.size(); ++k) {
    EXPECT_EQ(got.blends[k].segment, fresh.blends[k].segment);
    EXPECT_EQ(got.blends[k].t0, fresh.blends[k].t0);
    EXPECT_EQ(got.blends[k].t1, fresh.blends[k].t1);
  }
}

}  // namespace puma_blocks::test
