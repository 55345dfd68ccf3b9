// Corner blending of polyline transfers: arc geometry, bounded deviation from the polyline (measured
// independently as point-to-polyline distance), limits, time saved, and the cases that must stop.

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "puma_blocks/common/input_error.h"
#include "puma_blocks/trajectory/arc_curve.h"
#include "puma_blocks/trajectory/limit_check.h"
#include "puma_blocks/trajectory/time_parameterization.h"
#include "trajectory_test_support.h"

namespace puma_blocks {
namespace {

using test::distanceToPolyline;
using test::norm;
using test::pumaLimits;
using test::sub;

JointVector unit(const JointVector& a) {
  JointVector u = a;
  const double n = norm(a);
  for (double& x : u) x /= n;
  return u;
}

const std::vector<JointVector> kTransfer{
    {0.0, 0.0, 0.0, 0.0, 0.0, 0.0},    {0.6, 0.3, -0.2, 0.1, 0.2, -0.4}, {1.0, 0.9, -0.5, -0.3, 0.5, 0.3},
    {0.7, 1.4, -1.1, 0.0, -0.2, 0.6},  {0.2, 1.0, -0.8, 0.9, 0.1, 0.0},  {-0.5, 0.6, -0.3, 0.4, 0.4, -0.8},
    {-0.6, 0.1, 0.2, 0.0, 0.0, 0.0},   {-1.2, 0.4, 0.0, 1.2, -0.5, 0.7}};

Trajectory blended(const std::vector<JointVector>& waypoints, double max_deviation, double dt = 0.02) {
  TimingOptions options;
  options.blend = true;
  options.max_deviation = max_deviation;
  options.dt = dt;
  return timeParameterize(polylineSegments(waypoints, "transfer", 2), pumaLimits(), options);
}

TEST(CornerArc, IsTangentToBothLinesAndDeviatesAsPredicted) {
  const JointVector corner{0.3, -0.2, 0.5, 0.1, 0.0, 0.4};
  const JointVector u_in = unit({1.0, 0.5, 0.0, -0.2, 0.3, 0.0});
  const JointVector u_out = unit({-0.2, 1.0, 0.4, 0.0, 0.1, -0.6});
  const double l = 0.08;
  const ArcCurve arc = ArcCurve::cornerBlend(corner, u_in, u_out, l);
  const CurvePoint start = arc.at(0.0), end = arc.at(arc.length());
  for (std::size_t i = 0; i < kDof; ++i) {
    EXPECT_NEAR(start.q[i], corner[i] - l * u_in[i], 1e-12);
    EXPECT_NEAR(end.q[i], corner[i] + l * u_out[i], 1e-12);
    EXPECT_NEAR(start.dq[i], u_in[i], 1e-12);
    EXPECT_NEAR(end.dq[i], u_out[i], 1e-12);
  }
  double cosine = 0.0;
  for (std::size_t i = 0; i < kDof; ++i) cosine += u_in[i] * u_out[i];
  const double angle = std::acos(cosine);
  EXPECT_NEAR(arc.angle(), angle, 1e-12);
  // Closest approach to the corner, at the middle of the arc.
  EXPECT_NEAR(norm(sub(arc.at(0.5 * arc.length()).q, corner)), l * (1.0 - std::cos(angle / 2)) / std::sin(angle / 2),
              1e-12);
}

TEST(CornerArc, DerivativeBoundsAreTheExactMaximaOverTheArc) {
  const ArcCurve arc = ArcCurve::cornerBlend({0, 0, 0, 0, 0, 0}, unit({1, 0.2, 0, 0.3, -0.5, 0}),
                                             unit({0.1, 1, -0.7, 0, 0.2, 0.4}), 0.1);
  JointVector first{}, second{};
  const int n = 100000;
  for (int k = 0; k <= n; ++k) {
    const CurvePoint p = arc.at(arc.length() * k / n);
    double speed = 0.0;
    for (std::size_t i = 0; i < kDof; ++i) {
      first[i] = std::max(first[i], std::abs(p.dq[i]));
      second[i] = std::max(second[i], std::abs(p.ddq[i]));
      speed += p.dq[i] * p.dq[i];
    }
    ASSERT_NEAR(speed, 1.0, 1e-12);  // arc-length parameter
  }
  for (std::size_t i = 0; i < kDof; ++i) {
    EXPECT_GE(arc.bounds().first[i], first[i] - 1e-12);
    EXPECT_NEAR(arc.bounds().first[i], first[i], 1e-8);
    EXPECT_GE(arc.bounds().second[i], second[i] - 1e-12);
    EXPECT_NEAR(arc.bounds().second[i], second[i], 1e-7);
  }
}

TEST(CornerArc, RejectsStraightAndReversedCorners) {
  const JointVector u = unit({1, 0, 0, 0, 0, 0});
  JointVector back = u;
  back[0] = -1.0;
  EXPECT_THROW(ArcCurve::cornerBlend({}, u, u, 0.1), InputError);
  EXPECT_THROW(ArcCurve::cornerBlend({}, u, back, 0.1), InputError);
}

TEST(Blending, ShortensThePolylineTransfer) {
  const KinematicLimits limits = pumaLimits();
  const double stop_and_go = timeParameterize(polylineSegments(kTransfer), limits).duration();
  const Trajectory smooth = blended(kTransfer, 0.05);
  EXPECT_LT(smooth.duration(), 0.9 * stop_and_go) << smooth.duration() << " vs " << stop_and_go;
  // A larger allowed deviation saves more.
  EXPECT_LT(blended(kTransfer, 0.2).duration(), smooth.duration());
}

TEST(Blending, StaysWithinMaxDeviationOfThePolyline) {
  for (double deviation : {0.01, 0.05, 0.2}) {
    const Trajectory trajectory = blended(kTransfer, deviation);
    double worst = 0.0;
    for (const JointVector& q : samplePath(trajectory, 1e-3)) worst = std::max(worst, distanceToPolyline(q, kTransfer));
    for (const TrajectoryPoint& p : trajectory.points) worst = std::max(worst, distanceToPolyline(p.q, kTransfer));
    EXPECT_LE(worst, deviation + 1e-9) << "max_deviation " << deviation;
    EXPECT_GT(worst, 0.5 * deviation) << "the path hardly leaves the polyline: no blending happened?";
  }
}

TEST(Blending, RespectsTheLimitsOnAFineResampling) {
  const KinematicLimits limits = pumaLimits();
  const Trajectory trajectory = blended(kTransfer, 0.05);
  const LimitCheck check = checkLimits(resample(trajectory, 0.002), limits, 1e-6);
  for (std::size_t i = 0; i < kDof; ++i) {
    EXPECT_LE(check.velocity_ratio[i], 1.0 + 1e-6) << "joint " << i + 1;
    EXPECT_LE(check.acceleration_ratio[i], 1.0 + 1e-3) << "joint " << i + 1;
  }
  EXPECT_TRUE(check.velocity_continuous) << check.worst_velocity_jump_ratio;
  EXPECT_TRUE(check.spans_not_at_rest.empty());
  // Reported velocities are continuous too (no jump beyond a_max dt between samples).
  const JointVector a = limits.accelerationLimits();
  for (std::size_t k = 1; k < trajectory.points.size(); ++k)
    for (std::size_t i = 0; i < kDof; ++i)
      ASSERT_LE(std::abs(trajectory.points[k].qd[i] - trajectory.points[k - 1].qd[i]),
                a[i] * (trajectory.points[k].t - trajectory.points[k - 1].t) * (1.0 + 1e-9) + 1e-12);
}

TEST(Blending, MakesOneSpanOfAPolylineAndKeepsItsEnds) {
  const Trajectory trajectory = blended(kTransfer, 0.05);
  ASSERT_EQ(trajectory.spans.size(), 1u);
  EXPECT_EQ(trajectory.spans[0].first_segment, 0);
  EXPECT_EQ(trajectory.spans[0].last_segment, static_cast<int>(kTransfer.size()) - 2);
  EXPECT_EQ(trajectory.spans[0].label, "transfer");
  EXPECT_EQ(trajectory.spans[0].move, 2);
  EXPECT_EQ(trajectory.points.front().q, kTransfer.front());
  EXPECT_EQ(trajectory.points.back().q, kTransfer.back());
  EXPECT_EQ(trajectory.points.back().qd, JointVector{});
}

TEST(Blending, CollinearWaypointsCostNothing) {
  const JointVector a{0, 0, 0, 0, 0, 0}, b{1.2, -0.6, 0.9, 0.3, 0.0, 1.5};
  std::vector<JointVector> line;
  for (double f : {0.0, 0.2, 0.5, 0.55, 1.0}) {
    JointVector q{};
    for (std::size_t i = 0; i < kDof; ++i) q[i] = a[i] + f * (b[i] - a[i]);
    line.push_back(q);
  }
  const double direct = timeParameterize({linearSegment(a, b)}, pumaLimits()).duration();
  EXPECT_NEAR(blended(line, 0.05).duration(), direct, 1e-9);
}

TEST(Blending, StopsAtAReversal) {
  // Going out and straight back cannot be rounded: the blended timing equals two rest-to-rest moves.
  const JointVector a{0, 0, 0, 0, 0, 0}, b{0.8, 0.4, -0.3, 0, 0, 0};
  const KinematicLimits limits = pumaLimits();
  const double two_moves = 2.0 * timeParameterize({linearSegment(a, b)}, limits).duration();
  const Trajectory trajectory = blended({a, b, a}, 0.05);
  EXPECT_NEAR(trajectory.duration(), two_moves, 1e-9);
  EXPECT_EQ(trajectory.at(0.5 * trajectory.duration()).q, b);
  EXPECT_EQ(trajectory.at(0.5 * trajectory.duration()).qd, JointVector{});
}

TEST(Blending, TinySegmentsAndTinyDeviationStayValid) {
  std::vector<JointVector> zigzag;
  for (int k = 0; k < 12; ++k) zigzag.push_back({0.01 * k, (k % 2) * 1e-3, 0.0, 0.002 * k, 0.0, 0.0});
  for (double deviation : {1e-6, 0.05}) {
    const Trajectory trajectory = blended(zigzag, deviation, 0.005);
    const LimitCheck check = checkLimits(resample(trajectory, 5e-4), pumaLimits(), 1e-6);
    EXPECT_LE(check.worst_velocity_ratio, 1.0 + 1e-6);
    EXPECT_LE(check.worst_acceleration_ratio, 1.0 + 1e-3);
    EXPECT_TRUE(check.velocity_continuous);
    for (const JointVector& q : samplePath(trajectory, 1e-4))
      ASSERT_LE(distanceToPolyline(q, zigzag), deviation + 1e-9);
  }
}

TEST(Blending, IsOffByDefault) {
  EXPECT_FALSE(TimingOptions{}.blend);
  const Trajectory trajectory = timeParameterize(polylineSegments(kTransfer), pumaLimits());
  EXPECT_EQ(trajectory.spans.size(), kTransfer.size() - 1);
}

TEST(SamplePath, StepsAreNoLongerThanAskedAndCoverThePath) {
  const Trajectory trajectory = blended(kTransfer, 0.05);
  const std::vector<JointVector> path = samplePath(trajectory, 0.01);
  ASSERT_GT(path.size(), 2u);
  EXPECT_EQ(path.front(), kTransfer.front());
  EXPECT_EQ(path.back(), kTransfer.back());
  for (std::size_t k = 1; k < path.size(); ++k) ASSERT_LE(norm(sub(path[k], path[k - 1])), 0.01 + 1e-12);
  EXPECT_THROW(samplePath(trajectory, 0.0), InputError);
}

}  // namespace
}  // namespace puma_blocks
