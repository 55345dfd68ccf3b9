// Rest-to-rest time parameterisation: durations against closed-form time-optimal profiles, limits
// re-checked by finite differences on a 10x finer resampling, continuity, rest at span ends, zero-length
// segments and bad input.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "puma_blocks/common/input_error.h"
#include "puma_blocks/task/trajectory_recheck.h"
#include "puma_blocks/trajectory/limit_check.h"
#include "puma_blocks/trajectory/time_parameterization.h"
#include "trajectory_test_support.h"

namespace puma_blocks {
namespace {

constexpr double kPi = 3.14159265358979323846;

using test::pumaLimits;

// Time-optimal rest-to-rest time of one joint moving `distance` alone under (v, a).
double singleJointTime(double distance, double v, double a) {
  if (distance * a <= v * v) return 2.0 * std::sqrt(distance / a);  // never reaches v: triangle
  return distance / v + v / a;
}

JointVector add(const JointVector& q, const JointVector& d) {
  JointVector out{};
  for (std::size_t i = 0; i < kDof; ++i) out[i] = q[i] + d[i];
  return out;
}

// Finite-difference check on a 10x finer resampling, with the tolerances of the brief.
void expectWithinLimitsWhenResampled(const Trajectory& trajectory, const KinematicLimits& limits, double dt) {
  const LimitCheck check = checkLimits(resample(trajectory, dt / 10.0), limits, 1e-6);
  for (std::size_t i = 0; i < kDof; ++i) {
    EXPECT_LE(check.velocity_ratio[i], 1.0 + 1e-6) << "joint " << i + 1;
    EXPECT_LE(check.acceleration_ratio[i], 1.0 + 1e-3) << "joint " << i + 1;
  }
  EXPECT_TRUE(check.velocity_continuous) << check.worst_velocity_jump_ratio;
  EXPECT_TRUE(check.spans_not_at_rest.empty());
}

// Reported velocities never jump by more than the acceleration limit allows between samples, and
// every span starts and ends on a sample with zero velocity.
void expectContinuousAndRestingAtSpanEnds(const Trajectory& trajectory, const KinematicLimits& limits) {
  const JointVector a = limits.accelerationLimits();
  for (std::size_t k = 1; k < trajectory.points.size(); ++k) {
    const TrajectoryPoint& p = trajectory.points[k - 1];
    const TrajectoryPoint& n = trajectory.points[k];
    for (std::size_t i = 0; i < kDof; ++i)
      ASSERT_LE(std::abs(n.qd[i] - p.qd[i]), a[i] * (n.t - p.t) * (1.0 + 1e-9) + 1e-12)
          << "joint " << i + 1 << " at t=" << n.t;
  }
  for (const Trajectory::Span& span : trajectory.spans) {
    for (double t : {span.t0, span.t1}) {
      const auto it = std::find_if(trajectory.points.begin(), trajectory.points.end(),
                                   [t](const TrajectoryPoint& p) { return p.t == t; });
      ASSERT_NE(it, trajectory.points.end()) << "no sample at span boundary t=" << t;
      for (std::size_t i = 0; i < kDof; ++i) EXPECT_EQ(it->qd[i], 0.0) << "t=" << t << " joint " << i + 1;
    }
  }
}

void expectFinite(const Trajectory& trajectory) {
  for (const TrajectoryPoint& p : trajectory.points)
    for (std::size_t i = 0; i < kDof; ++i)
      ASSERT_TRUE(std::isfinite(p.q[i]) && std::isfinite(p.qd[i]) && std::isfinite(p.qdd[i])) << "t=" << p.t;
}

TEST(TimeParameterize, LongLinearMoveTakesTheSlowestJointsTrapezoidTime) {
  // Joint 2 (the slowest, 95 deg/s, 40 deg/s^2) moves farthest and binds both limits.
  const KinematicLimits limits = pumaLimits();
  const JointVector q0{0.0, -0.7, 0.0, 0.0, 0.0, 0.0};
  const JointVector q1{0.5, 3.8, -0.3, 0.2, 0.4, 0.1};
  const Trajectory trajectory = timeParameterize({linearSegment(q0, q1)}, limits);
  const double expected = singleJointTime(4.5, limits.max_velocity[1], limits.max_acceleration[1]);
  ASSERT_GT(4.5 * limits.max_acceleration[1], std::pow(limits.max_velocity[1], 2)) << "not a trapezoid case";
  EXPECT_NEAR(trajectory.duration(), expected, 1e-9);
  EXPECT_EQ(trajectory.points.front().q, q0);
  EXPECT_EQ(trajectory.points.back().q, q1);
  expectWithinLimitsWhenResampled(trajectory, limits, 0.02);
  expectContinuousAndRestingAtSpanEnds(trajectory, limits);
}

TEST(TimeParameterize, ShortLinearMoveIsTriangular) {
  const KinematicLimits limits = pumaLimits();
  const JointVector q0{0.1, 0.2, -0.3, 0.0, 0.5, 0.0};
  const JointVector q1 = add(q0, {0.0, 0.3, 0.0, 0.0, 0.0, 0.0});
  const Trajectory trajectory = timeParameterize({linearSegment(q0, q1)}, limits);
  EXPECT_NEAR(trajectory.duration(), 2.0 * std::sqrt(0.3 / limits.max_acceleration[1]), 1e-9);
  // A triangle peaks below the velocity limit, at sqrt(a d).
  double peak = 0.0;
  for (const TrajectoryPoint& p : resample(trajectory, 1e-4).points) peak = std::max(peak, std::abs(p.qd[1]));
  EXPECT_NEAR(peak, std::sqrt(0.3 * limits.max_acceleration[1]), 1e-3);
  EXPECT_LT(peak, limits.max_velocity[1]);
  expectWithinLimitsWhenResampled(trajectory, limits, 0.02);
}

TEST(TimeParameterize, SynchronisedLineIsNoFasterThanAnyJointAloneAndSaturatesALimit) {
  // Different joints bind velocity (joint 1) and acceleration (joint 5): the synchronised straight-line
  // optimum is the trapezoid of s with the tightest ratios.
  const KinematicLimits limits = pumaLimits();
  const JointVector d{2.0, 0.1, 0.2, 0.0, 1.9, -0.4};
  const JointVector q0{-1.0, 0.5, -1.0, 0.0, -0.9, 0.0};
  const Trajectory trajectory = timeParameterize({linearSegment(q0, add(q0, d))}, limits);
  double rate = 1e300, accel = 1e300, alone = 0.0;
  for (std::size_t i = 0; i < kDof; ++i) {
    if (d[i] == 0.0) continue;
    rate = std::min(rate, limits.max_velocity[i] / std::abs(d[i]));
    accel = std::min(accel, limits.max_acceleration[i] / std::abs(d[i]));
    alone = std::max(alone, singleJointTime(std::abs(d[i]), limits.max_velocity[i], limits.max_acceleration[i]));
  }
  EXPECT_NEAR(trajectory.duration(), singleJointTime(1.0, rate, accel), 1e-9);
  EXPECT_GE(trajectory.duration(), alone - 1e-12);
  const LimitCheck check = checkLimits(resample(trajectory, 1e-3), limits, 1e-6);
  EXPECT_NEAR(std::max(check.worst_velocity_ratio, check.worst_acceleration_ratio), 1.0, 2e-3);
  EXPECT_TRUE(check.ok());
}

TEST(TimeParameterize, ScalingTheLimitsSlowsTheMotionDown) {
  KinematicLimits limits = pumaLimits();
  const JointVector q0{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const JointVector q1{1.0, 1.0, -1.0, 1.0, 1.0, 1.0};
  const double full = timeParameterize({linearSegment(q0, q1)}, limits).duration();
  limits.velocity_scale = 0.5;
  limits.acceleration_scale = 0.25;
  const Trajectory slow = timeParameterize({linearSegment(q0, q1)}, limits);
  EXPECT_GT(slow.duration(), 1.5 * full);
  expectWithinLimitsWhenResampled(slow, limits, 0.02);
}

TEST(TimeParameterize, PolylineStopsAtEveryWaypointWithoutBlending) {
  const KinematicLimits limits = pumaLimits();
  const std::vector<JointVector> waypoints{{0.0, 0.0, 0.0, 0.0, 0.0, 0.0},   {0.6, 0.3, -0.2, 0.1, 0.2, -0.4},
                                           {1.0, 0.9, -0.5, -0.3, 0.5, 0.3}, {0.7, 1.4, -1.1, 0.0, -0.2, 0.6},
                                           {0.2, 1.0, -0.8, 0.9, 0.1, 0.0},  {-0.5, 0.6, -0.3, 0.4, 0.4, -0.8},
                                           {-0.6, 0.1, 0.2, 0.0, 0.0, 0.0},  {-1.2, 0.4, 0.0, 1.2, -0.5, 0.7}};
  const std::vector<PathSegment> segments = polylineSegments(waypoints, "transfer", 3);
  ASSERT_EQ(segments.size(), waypoints.size() - 1);
  const Trajectory trajectory = timeParameterize(segments, limits);
  ASSERT_EQ(trajectory.spans.size(), segments.size());
  double expected = 0.0;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const Trajectory single = timeParameterize({segments[k]}, limits);
    EXPECT_NEAR(trajectory.spans[k].t1 - trajectory.spans[k].t0, single.duration(), 1e-9);
    EXPECT_EQ(trajectory.spans[k].label, "transfer");
    EXPECT_EQ(trajectory.spans[k].move, 3);
    EXPECT_EQ(trajectory.spans[k].first_segment, static_cast<int>(k));
    expected += single.duration();
    EXPECT_EQ(trajectory.at(trajectory.spans[k].t1).q, waypoints[k + 1]);
  }
  EXPECT_NEAR(trajectory.duration(), expected, 1e-9);
  expectWithinLimitsWhenResampled(trajectory, limits, 0.02);
  expectContinuousAndRestingAtSpanEnds(trajectory, limits);
}

TEST(TimeParameterize, SamplesAtTheFixedPeriodPlusSpanBoundaries) {
  const KinematicLimits limits = pumaLimits();
  const std::vector<JointVector> waypoints{{0, 0, 0, 0, 0, 0}, {0.3, 0, 0, 0, 0, 0}, {0.3, 0.4, 0, 0, 0, 0}};
  TimingOptions options;
  options.dt = 0.05;
  const Trajectory trajectory = timeParameterize(polylineSegments(waypoints), limits, options);
  std::vector<double> boundaries;
  for (const auto& span : trajectory.spans) boundaries.insert(boundaries.end(), {span.t0, span.t1});
  for (const TrajectoryPoint& p : trajectory.points) {
    const double grid = std::round(p.t / options.dt) * options.dt;
    const bool on_grid = std::abs(p.t - grid) < 1e-12;
    const bool boundary = std::find(boundaries.begin(), boundaries.end(), p.t) != boundaries.end();
    EXPECT_TRUE(on_grid || boundary) << p.t;
  }
  for (std::size_t k = 1; k < trajectory.points.size(); ++k) {
    EXPECT_GT(trajectory.points[k].t - trajectory.points[k - 1].t, 1e-3 * options.dt * 0.999);
    EXPECT_LE(trajectory.points[k].t - trajectory.points[k - 1].t, options.dt + 1e-12);
  }
}

// A window of the samples (blend repair's checks sample only the motions they check) holds the very samples the
// whole sampling has there, and covers [t0, t1] as the whole does; a trajectory timed unsampled and sampled whole
// afterwards is the sampled one. Span boundaries are put on and just beside grid instants (within the merge's gap of
// dt / 1000 and just outside it), where the merge drops or keeps a grid instant.
TEST(TimeParameterize, AWindowOfTheSamplesIsTheWholeSamplingsThere) {
  const KinematicLimits limits = pumaLimits();
  const std::vector<PathSegment> segments = polylineSegments(
      {{0, 0, 0, 0, 0, 0}, {0.3, 0.2, -0.1, 0, 0, 0}, {0.3, 0.6, -0.4, 0.2, 0, 0}, {-0.2, 0.4, 0, 0.2, 0.5, 0}});
  TimingOptions options;
  options.dt = 0.02;
  options.blend = true;
  options.max_deviation = 0.1;
  SpanTimings reuse;
  Trajectory unsampled = timeParameterize(segments, limits, options, reuse, /*sample=*/false);
  ASSERT_TRUE(unsampled.points.empty());
  const Trajectory whole = timeParameterize(segments, limits, options);
  Trajectory later = unsampled;
  sampleWhole(later, options.dt);
  ASSERT_EQ(later.points.size(), whole.points.size());
  for (std::size_t i = 0; i < whole.points.size(); ++i) {
    ASSERT_EQ(later.points[i].t, whole.points[i].t) << i;
    ASSERT_EQ(later.points[i].q, whole.points[i].q) << i;
  }

  const double duration = whole.path->duration();
  std::vector<Trajectory::Span> spans = whole.spans;
  for (const double at : {0.2, 0.4, 0.6, 0.8}) {  // boundaries on, beside and just past the gap of grid instants
    const double grid = std::round(at * duration / options.dt) * options.dt;
    for (const double off : {0.0, 0.4e-3 * options.dt, -0.9e-3 * options.dt, 1.5e-3 * options.dt}) {
      Trajectory::Span s;
      s.t0 = s.t1 = grid + off;
      spans.push_back(s);
    }
  }
  const Trajectory dense = sampleTrajectory(whole.path, spans, options.dt);
  std::vector<double> ends{0.0, duration, 0.5 * options.dt, duration - 0.5 * options.dt};
  for (const Trajectory::Span& s : spans) ends.insert(ends.end(), {s.t0, s.t1, s.t0 + 1e-10, s.t1 - 1e-10});
  for (int k = 1; k < 40; ++k) ends.push_back(duration * k / 40.0 + 0.37 * options.dt);
  for (const Trajectory* full : {&whole, &dense}) {
    for (std::size_t i = 0; i < ends.size(); ++i)
      for (std::size_t j = i; j < ends.size(); j += 7) {
        const double t0 = std::min(ends[i], ends[j]), t1 = std::max(ends[i], ends[j]);
        if (t1 > duration || t0 < 0.0) continue;
        SCOPED_TRACE(testing::Message() << "[" << t0 << ", " << t1 << "]");
        Trajectory from = *full;
        from.points.clear();
        const Trajectory window = sampleWindow(from, options.dt, t0, t1);
        ASSERT_FALSE(window.points.empty());
        const auto at = std::find_if(full->points.begin(), full->points.end(),
                                     [&](const TrajectoryPoint& p) { return p.t == window.points.front().t; });
        ASSERT_NE(at, full->points.end());
        ASSERT_LE(window.points.size(), static_cast<std::size_t>(full->points.end() - at));
        for (std::size_t k = 0; k < window.points.size(); ++k) {
          ASSERT_EQ(window.points[k].t, at[static_cast<std::ptrdiff_t>(k)].t) << k;
          ASSERT_EQ(window.points[k].q, at[static_cast<std::ptrdiff_t>(k)].q) << k;
        }
        EXPECT_EQ(sampleCover(window, t0, t1), sampleCover(*full, t0, t1));
      }
  }
}

// An IK-free curved segment: q(s) = q0 + A sin(pi s) + B s (starts at q0, ends at q0 + B).
JointVector curved(double s) {
  const JointVector q0{0.2, 0.4, -0.6, 0.0, 0.3, 0.0};
  const JointVector amp{0.4, -0.3, 0.5, 0.8, -0.2, 0.6};
  const JointVector end{0.5, 0.2, -0.4, 0.3, 0.2, -1.0};
  JointVector q{};
  for (std::size_t i = 0; i < kDof; ++i) q[i] = q0[i] + amp[i] * std::sin(kPi * s) + end[i] * s;
  return q;
}

TEST(TimeParameterize, FunctionSegmentRespectsTheLimitsAndIsNotNeedlesslySlow) {
  const KinematicLimits limits = pumaLimits();
  const Trajectory trajectory = timeParameterize({functionSegment(curved, "arc", 1)}, limits);
  expectFinite(trajectory);
  expectWithinLimitsWhenResampled(trajectory, limits, 0.02);
  expectContinuousAndRestingAtSpanEnds(trajectory, limits);
  EXPECT_EQ(trajectory.points.front().q, curved(0.0));
  EXPECT_EQ(trajectory.points.back().q, curved(1.0));
  // Some limit is nearly reached (the sampled bounds carry a ~5 % margin, applied per interval).
  const LimitCheck check = checkLimits(resample(trajectory, 2e-3), limits, 1e-6);
  EXPECT_GT(std::max(check.worst_velocity_ratio, check.worst_acceleration_ratio), 0.9);
  // Lower bound for any timing: the velocity limits alone, integrated along the path.
  double lower = 0.0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    const double s0 = static_cast<double>(k) / n, s1 = static_cast<double>(k + 1) / n;
    const JointVector a = curved(s0), b = curved(s1);
    double worst = 0.0;
    for (std::size_t i = 0; i < kDof; ++i) worst = std::max(worst, std::abs(b[i] - a[i]) / limits.max_velocity[i]);
    lower += worst;
  }
  EXPECT_GT(trajectory.duration(), lower);
}

TEST(TimeParameterize, FunctionSegmentThatIsALineMatchesTheLinearSegment) {
  const KinematicLimits limits = pumaLimits();
  const JointVector q0{0.0, 0.5, -0.5, 0.0, 0.0, 0.0};
  const JointVector q1{1.0, 1.2, -1.5, 0.4, 0.3, -0.2};
  const PathSegment line = linearSegment(q0, q1);
  const double linear = timeParameterize({line}, limits).duration();
  const double sampled = timeParameterize({functionSegment(line.q)}, limits).duration();
  // The function path pays only the sampling safety margin (5 %) on its bounds.
  EXPECT_GT(sampled, linear);
  EXPECT_LT(sampled, linear * 1.06);
}

TEST(TimeParameterize, ZeroLengthSegmentsTakeNoTimeAndGiveNoNaN) {
  const KinematicLimits limits = pumaLimits();
  const JointVector a{0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  const JointVector b{0.5, 0.2, 0.0, 0.4, 0.5, 0.9};
  const std::vector<PathSegment> segments{linearSegment(a, a, "still"), linearSegment(a, b),
                                          functionSegment([b](double) { return b; }, "hold"),
                                          linearSegment(b, b)};
  for (bool blend : {false, true}) {
    TimingOptions options;
    options.blend = blend;
    const Trajectory trajectory = timeParameterize(segments, limits, options);
    expectFinite(trajectory);
    ASSERT_EQ(trajectory.spans.size(), 4u);
    EXPECT_EQ(trajectory.spans[0].t1, trajectory.spans[0].t0);
    EXPECT_EQ(trajectory.spans[2].t1, trajectory.spans[2].t0);
    EXPECT_EQ(trajectory.spans[3].t1, trajectory.spans[3].t0);
    EXPECT_NEAR(trajectory.duration(), timeParameterize({linearSegment(a, b)}, limits).duration(), 1e-12);
    EXPECT_EQ(trajectory.points.back().q, b);
    expectContinuousAndRestingAtSpanEnds(trajectory, limits);
  }
  const std::vector<JointVector> repeated{a, a, b, b, b};
  const Trajectory polyline = timeParameterize(polylineSegments(repeated), limits);
  expectFinite(polyline);
  EXPECT_NEAR(polyline.duration(), timeParameterize({linearSegment(a, b)}, limits).duration(), 1e-12);
  const Trajectory still = timeParameterize({linearSegment(a, a)}, limits);
  ASSERT_EQ(still.points.size(), 1u);
  EXPECT_EQ(still.points[0].q, a);
  EXPECT_EQ(timeParameterize({}, limits).points.size(), 0u);
}

TEST(TimeParameterize, TaskOfMixedSegmentsRestsAtEveryGraspAndRelease) {
  const KinematicLimits limits = pumaLimits();
  const JointVector above{0.3, 0.8, -0.9, 0.0, 0.6, 0.0};
  // A "descend" that curves in joint space (as IK of a straight tool line does), then its "lift" back.
  auto descend = [above](double s) {
    JointVector q = above;
    q[1] += 0.15 * s + 0.02 * std::sin(kPi * s);
    q[2] -= 0.1 * s * s;
    q[4] += 0.05 * s;
    return q;
  };
  const JointVector grasp = descend(1.0);
  auto lift = [descend](double s) { return descend(1.0 - s); };
  std::vector<PathSegment> segments = polylineSegments({{0, 0, 0, 0, 0, 0}, {0.2, 0.4, -0.4, 0, 0.3, 0}, above},
                                                       "transfer", 0);
  segments.push_back(functionSegment(descend, "descend", 0));
  segments.push_back(functionSegment(lift, "lift", 0));
  const std::vector<PathSegment> back = polylineSegments({above, {-0.4, 0.6, -0.5, 0.2, 0.2, 0.5}}, "transfer", 1);
  segments.insert(segments.end(), back.begin(), back.end());
  for (bool blend : {false, true}) {
    TimingOptions options;
    options.blend = blend;
    const Trajectory trajectory = timeParameterize(segments, limits, options);
    expectFinite(trajectory);
    expectWithinLimitsWhenResampled(trajectory, limits, options.dt);
    expectContinuousAndRestingAtSpanEnds(trajectory, limits);
    // The grasp is a span end (end of "descend"), reached exactly.
    const auto span = std::find_if(trajectory.spans.begin(), trajectory.spans.end(),
                                   [](const Trajectory::Span& s) { return s.label == "descend"; });
    ASSERT_NE(span, trajectory.spans.end());
    EXPECT_EQ(trajectory.at(span->t1).q, grasp);
  }
}

// Blend repair times the same segments again with a corner rounded less: the runs it did not touch are taken
// from SpanTimings, and the answer is the one timing everything afresh gives, to the bit.
TEST(TimeParameterize, ReusedRunsGiveTheFreshTimingToTheBit) {
  const KinematicLimits limits = pumaLimits();
  const JointVector above{0.3, 0.8, -0.9, 0.0, 0.6, 0.0};
  std::vector<PathSegment> segments = polylineSegments({{0, 0, 0, 0, 0, 0}, {0.2, 0.4, -0.4, 0, 0.3, 0}, above});
  segments.push_back(functionSegment([above](double s) {
    JointVector q = above;
    q[1] += 0.1 * s;
    return q;
  }));
  const JointVector below = segments.back().q(1.0);
  const std::vector<PathSegment> back =
      polylineSegments({below, {-0.4, 0.6, -0.5, 0.2, 0.2, 0.5}, {-0.6, 0.2, -0.2, 0.4, 0.1, 0.9}, {0, 0, 0, 0, 0, 0}});
  segments.insert(segments.end(), back.begin(), back.end());
  TimingOptions options;
  options.blend = true;
  options.max_deviation = 0.2;
  SpanTimings reuse;
  const Trajectory first = timeParameterize(segments, limits, options, reuse);
  test::expectSameTiming(first, timeParameterize(segments, limits, options));
  EXPECT_EQ(reuse.timed(), 2);  // the two polyline runs; the function segment is timed every time
  EXPECT_EQ(reuse.reused(), 0);
  // The last run's second corner rounded less: that run timed again, the first taken as it was.
  segments[segments.size() - 2].blend_deviation = 0.05;
  const Trajectory repaired = timeParameterize(segments, limits, options, reuse);
  EXPECT_EQ(reuse.timed(), 1);
  EXPECT_EQ(reuse.reused(), 1);
  test::expectSameTiming(repaired, timeParameterize(segments, limits, options));
  EXPECT_GT(repaired.duration(), first.duration());  // a smaller arc is passed slower
  // Moved end points are a different run, whatever its deviations.
  segments[0].linear->to[0] += 0.1;
  segments[1].linear->from[0] += 0.1;
  test::expectSameTiming(timeParameterize(segments, limits, options, reuse), timeParameterize(segments, limits, options));
  EXPECT_EQ(reuse.timed(), 1);
  EXPECT_EQ(reuse.reused(), 1);
}

// The arcs' grid: the default is 0.04 rad of turn an interval; a grid four times coarser (the polish's screen)
// times the same blended polyline within 1 %, and lines alone not at all differently.
TEST(TimeParameterize, ACoarserArcGridTimesNearlyAlike) {
  const KinematicLimits limits = pumaLimits();
  const std::vector<PathSegment> segments =
      polylineSegments({{0, 0, 0, 0, 0, 0}, {0.6, 0.4, -0.4, 0, 0.3, 0}, {0.3, 0.8, -0.9, 0.5, 0.6, 0.2},
                        {-0.4, 0.6, -0.5, 0.2, 0.2, 0.5}});
  TimingOptions fine;
  fine.blend = true;
  fine.max_deviation = 0.2;
  TimingOptions explicit_default = fine, coarse = fine;
  explicit_default.max_interval_turn = 0.04;
  coarse.max_interval_turn = 0.16;
  const Trajectory a = timeParameterize(segments, limits, fine);
  ASSERT_FALSE(a.blends.empty());
  EXPECT_EQ(a.duration(), timeParameterize(segments, limits, explicit_default).duration());
  const double b = timeParameterize(segments, limits, coarse).duration();
  EXPECT_NE(b, a.duration()) << "the grid is not used";
  EXPECT_NEAR(b, a.duration(), 0.01 * a.duration());
  fine.blend = coarse.blend = false;
  EXPECT_EQ(timeParameterize(segments, limits, fine).duration(), timeParameterize(segments, limits, coarse).duration());
}

TEST(TimeParameterize, IsDeterministic) {
  const KinematicLimits limits = pumaLimits();
  const std::vector<PathSegment> segments{functionSegment(curved), linearSegment(curved(1.0), curved(0.0))};
  const Trajectory a = timeParameterize(segments, limits), b = timeParameterize(segments, limits);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t k = 0; k < a.points.size(); ++k) {
    EXPECT_EQ(a.points[k].t, b.points[k].t);
    EXPECT_EQ(a.points[k].q, b.points[k].q);
    EXPECT_EQ(a.points[k].qd, b.points[k].qd);
  }
}

TEST(TimeParameterize, RejectsSegmentsThatDoNotMeet) {
  const KinematicLimits limits = pumaLimits();
  const JointVector a{0, 0, 0, 0, 0, 0}, b{0.5, 0, 0, 0, 0, 0}, c{0.5, 0.1, 0, 0, 0, 0};
  try {
    timeParameterize({linearSegment(a, b), linearSegment(c, a, "back")}, limits);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("segments[1] ('back')"), std::string::npos) << e.what();
  }
}

TEST(TimeParameterize, RejectsBadOptionsAndFunctions) {
  const KinematicLimits limits = pumaLimits();
  const JointVector a{0, 0, 0, 0, 0, 0}, b{0.5, 0, 0, 0, 0, 0};
  TimingOptions options;
  options.dt = 0.0;
  EXPECT_THROW(timeParameterize({linearSegment(a, b)}, limits, options), InputError);
  options = TimingOptions{};
  options.max_deviation = -1.0;
  EXPECT_THROW(timeParameterize({linearSegment(a, b)}, limits, options), InputError);
  for (double turn : {0.0, -0.04, 0.17, std::nan("")}) {
    options = TimingOptions{};
    options.max_interval_turn = turn;
    EXPECT_THROW(timeParameterize({linearSegment(a, b)}, limits, options), InputError) << turn;
  }
  EXPECT_THROW(timeParameterize({functionSegment(nullptr)}, limits), InputError);
  auto broken = [](double s) {
    JointVector q{};
    q[2] = s > 0.5 ? std::nan("") : s;
    return q;
  };
  EXPECT_THROW(timeParameterize({functionSegment(broken, "ik")}, limits), InputError);
  KinematicLimits bad = limits;
  bad.max_velocity[0] = 0.0;
  EXPECT_THROW(timeParameterize({linearSegment(a, b)}, bad), InputError);
}

}  // namespace
}  // namespace puma_blocks
