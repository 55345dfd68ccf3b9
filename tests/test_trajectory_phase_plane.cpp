// Blended timing along the phase plane: limits kept on a dense resampling (finite differences, not the
// reported derivatives), a straight segment exactly as fast as the analytic bang-bang, per-corner deviations,
// exact rest at the stops, monotone time, velocities and accelerations consistent with the positions, and
// never slower than stopping at every waypoint.

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "puma_blocks/trajectory/limit_check.h"
#include "puma_blocks/trajectory/rest_to_rest_bound.h"
#include "puma_blocks/trajectory/time_parameterization.h"
#include "trajectory_test_support.h"

namespace puma_blocks {
namespace {

using test::distanceToSegment;
using test::norm;
using test::pumaLimits;

// A transfer-like polyline: wide corners, a tight one, and short and long segments.
const std::vector<JointVector> kPath{{0.0, 0.0, 0.0, 0.0, 0.0, 0.0},     {0.8, 0.4, -0.3, 0.2, 0.1, -0.5},
                                     {1.1, 1.2, -0.6, -0.4, 0.6, 0.2},   {1.15, 1.25, -0.62, -0.38, 0.58, 0.25},
                                     {0.3, 1.1, -1.2, 0.8, 0.0, 0.1},    {-0.9, 0.5, -0.4, 0.3, 0.5, -0.9},
                                     {-1.0, 0.2, 0.1, 0.0, 0.0, 0.0}};

Trajectory blended(const std::vector<PathSegment>& segments, double deviation, double dt) {
  TimingOptions options;
  options.blend = true;
  options.max_deviation = deviation;
  options.dt = dt;
  return timeParameterize(segments, pumaLimits(), options);
}

TEST(PhasePlaneTiming, KeepsEveryJointWithinItsLimitsOnADenseResampling) {
  for (double deviation : {0.02, 0.1, 0.4}) {
    const Trajectory fine = blended(polylineSegments(kPath), deviation, 0.001);
    const LimitCheck check = checkLimits(fine, pumaLimits(), 0.005);
    EXPECT_TRUE(check.within_limits) << "deviation " << deviation << ": velocity " << check.worst_velocity_ratio
                                     << ", acceleration " << check.worst_acceleration_ratio;
    EXPECT_TRUE(check.velocity_continuous) << check.worst_velocity_jump_ratio;
    // The profile is time-optimal: some limit is reached.
    EXPECT_GT(std::max(check.worst_velocity_ratio, check.worst_acceleration_ratio), 0.95);
  }
}

TEST(PhasePlaneTiming, ReportedVelocityAndAccelerationAreThoseOfThePositions) {
  const Trajectory fine = blended(polylineSegments(kPath), 0.1, 0.001);
  const JointVector v = pumaLimits().velocityLimits(), a = pumaLimits().accelerationLimits();
  double worst_v = 0.0, worst_a = 0.0;
  for (std::size_t k = 1; k + 1 < fine.points.size(); ++k) {
    const TrajectoryPoint &p0 = fine.points[k - 1], &p = fine.points[k], &p1 = fine.points[k + 1];
    if (p1.t - p0.t > 0.0021) continue;  // next to a span boundary sample
    for (std::size_t i = 0; i < kDof; ++i) {
      const double qd = (p1.q[i] - p0.q[i]) / (p1.t - p0.t);
      worst_v = std::max(worst_v, std::abs(qd - p.qd[i]) / v[i]);
      EXPECT_LE(std::abs(p.qdd[i]), a[i] * (1.0 + 1e-9)) << "sample " << k << " joint " << i;
      EXPECT_LE(std::abs(p.qd[i]), v[i] * (1.0 + 1e-9)) << "sample " << k << " joint " << i;
      // The acceleration may jump between phases: compare with the one-sided differences it lies between.
      const double before = (p.qd[i] - p0.qd[i]) / (p.t - p0.t), after = (p1.qd[i] - p.qd[i]) / (p1.t - p.t);
      const double lo = std::min(before, after), hi = std::max(before, after);
      worst_a = std::max(worst_a, std::max(lo - p.qdd[i], p.qdd[i] - hi) / a[i]);
    }
  }
  EXPECT_LT(worst_v, 0.01);
  EXPECT_LT(worst_a, 0.02);
}

TEST(PhasePlaneTiming, AStraightSegmentTakesExactlyTheAnalyticBangBangTime) {
  const KinematicLimits limits = pumaLimits();
  const std::vector<std::pair<JointVector, JointVector>> moves{
      {{0, 0, 0, 0, 0, 0}, {0.3, 0.0, 0.0, 0.0, 0.0, 0.0}},         // short: triangular
      {{0, 0, 0, 0, 0, 0}, {2.5, 0.4, -0.3, 0.0, 1.0, 0.2}},        // long: reaches the speed limit
      {{0.1, 1.2, -2.0, 0.3, -0.5, 1.0}, {0.9, 0.7, -2.9, 0.0, -0.9, 0.2}}};
  for (const auto& [from, to] : moves) {
    const double bound = restToRestBound(from, to, limits);
    for (bool blend : {false, true}) {
      TimingOptions options;
      options.blend = blend;
      const Trajectory t = timeParameterize({linearSegment(from, to)}, limits, options);
      EXPECT_NEAR(t.duration(), bound, 1e-3) << (blend ? "blended" : "stop");
    }
  }
  // The bound itself: each joint's own bang-bang, the slowest joint's.
  EXPECT_NEAR(bangBangTime(0.5, 1.0, 2.0), 2.0 * std::sqrt(0.25), 1e-12);
  EXPECT_NEAR(bangBangTime(2.0, 1.0, 2.0), 2.0 + 0.5, 1e-12);
}

TEST(PhasePlaneTiming, EachCornerStaysWithinItsOwnDeviation) {
  std::vector<PathSegment> segments = polylineSegments(kPath);
  const std::vector<double> own{0.3, 0.001, 0.05, 0.2, 0.02};  // corners 1..5 (the ends of segments 0..4)
  for (std::size_t k = 0; k < own.size(); ++k) segments[k].blend_deviation = own[k];
  const Trajectory t = blended(segments, 0.1, 0.002);
  ASSERT_FALSE(t.blends.empty());
  for (const Trajectory::Blend& b : t.blends) {
    const auto k = static_cast<std::size_t>(b.segment);
    EXPECT_LE(b.deviation, own[k] + 1e-12);
    double worst = 0.0;
    for (const TrajectoryPoint& p : t.points) {
      if (p.t < b.t0 || p.t > b.t1) continue;
      worst = std::max(worst, std::min(distanceToSegment(p.q, kPath[k], kPath[k + 1]),
                                       distanceToSegment(p.q, kPath[k + 1], kPath[k + 2])));
    }
    EXPECT_LE(worst, own[k] * (1.0 + 1e-9) + 1e-12) << "corner " << k + 1;
  }
}

TEST(PhasePlaneTiming, ADeviationOfZeroStopsThereAndTheStopsAreExactRests) {
  std::vector<PathSegment> segments = polylineSegments(kPath);
  segments[2].blend_deviation = 0.0;  // stop at kPath[3]
  const Trajectory t = blended(segments, 0.1, 0.01);
  const LimitCheck check = checkLimits(t, pumaLimits(), 0.005);
  EXPECT_TRUE(check.spans_not_at_rest.empty());
  // The stop: segment 2 ends, at rest, exactly on its waypoint.
  const TrajectoryPoint at_stop = t.at(t.segment_times[2].t1);
  EXPECT_EQ(norm(at_stop.qd), 0.0);
  for (std::size_t i = 0; i < kDof; ++i) EXPECT_NEAR(at_stop.q[i], kPath[3][i], 1e-12);
  EXPECT_EQ(t.segment_times[2].t1, t.segment_times[3].t0) << "no arc at a stop";
  EXPECT_EQ(norm(t.points.front().qd), 0.0);
  EXPECT_EQ(norm(t.points.back().qd), 0.0);
  for (std::size_t i = 0; i < kDof; ++i) {
    EXPECT_EQ(t.points.front().q[i], kPath.front()[i]);
    EXPECT_EQ(t.points.back().q[i], kPath.back()[i]);
  }
}

TEST(PhasePlaneTiming, TimeIncreasesStrictlyAndBlendingIsNeverSlowerThanStopping) {
  const Trajectory smooth = blended(polylineSegments(kPath), 0.1, 0.02);
  for (std::size_t k = 1; k < smooth.points.size(); ++k) ASSERT_GT(smooth.points[k].t, smooth.points[k - 1].t);
  const Trajectory stops = timeParameterize(polylineSegments(kPath), pumaLimits(), TimingOptions{});
  EXPECT_LT(smooth.duration(), 0.9 * stops.duration());
  EXPECT_LT(blended(polylineSegments(kPath), 0.3, 0.02).duration(), smooth.duration()) << "larger blends, faster";
  // And never faster than the bound through its two rests.
  EXPECT_GE(smooth.duration(), restToRestBound(kPath.front(), kPath.back(), pumaLimits()));
}

TEST(PhasePlaneTiming, SegmentTimesCoverEverySegmentAndOverlapOnlyOverArcs) {
  const Trajectory t = blended(polylineSegments(kPath), 0.1, 0.02);
  ASSERT_EQ(t.segment_times.size(), kPath.size() - 1);
  EXPECT_EQ(t.segment_times.front().t0, 0.0);
  EXPECT_NEAR(t.segment_times.back().t1, t.duration(), 1e-12);
  for (std::size_t k = 1; k < t.segment_times.size(); ++k) {
    const auto blend = std::find_if(t.blends.begin(), t.blends.end(),
                                    [&](const Trajectory::Blend& b) { return b.segment == static_cast<int>(k) - 1; });
    ASSERT_NE(blend, t.blends.end()) << "corner " << k;
    EXPECT_NEAR(t.segment_times[k].t0, blend->t0, 1e-12);
    EXPECT_NEAR(t.segment_times[k - 1].t1, blend->t1, 1e-12);
  }
}

}  // namespace
}  // namespace puma_blocks
