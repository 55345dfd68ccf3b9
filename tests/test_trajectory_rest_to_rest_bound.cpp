// The lower bounds that solve reports: the rest-to-rest bound, and the zoned bound that also counts the fixed
// stretches of path by each grasp and release. Checked against hand computations from the bang-bang formulas,
// and against the time-optimal timing of concrete paths (no trajectory through the stretches may beat it).

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "puma_blocks/trajectory/rest_to_rest_bound.h"
#include "puma_blocks/trajectory/time_parameterization.h"
#include "trajectory_test_support.h"

namespace puma_blocks {
namespace {

using test::pumaLimits;

TEST(FromRestTime, AcceleratesThenCruisesAndIsHalfTheBangBangDistance) {
  // v = 1, a = 2: full speed after 0.5 s and 0.25 rad.
  EXPECT_NEAR(fromRestTime(0.25, 1.0, 2.0), 0.5, 1e-12);
  EXPECT_NEAR(fromRestTime(0.09, 1.0, 2.0), std::sqrt(2.0 * 0.09 / 2.0), 1e-12);
  EXPECT_NEAR(fromRestTime(1.25, 1.0, 2.0), 0.5 + 1.0, 1e-12);
  EXPECT_EQ(fromRestTime(0.0, 1.0, 2.0), 0.0);
  EXPECT_NEAR(fromRestTime(-0.09, 1.0, 2.0), fromRestTime(0.09, 1.0, 2.0), 1e-15);
  // Reaching d from rest takes at least half of stopping there: the bang-bang time of 2d is twice it.
  for (double d : {0.01, 0.2, 0.7, 3.0}) EXPECT_NEAR(2.0 * fromRestTime(d, 1.0, 2.0), bangBangTime(2.0 * d, 1.0, 2.0), 1e-12);
}

TEST(ZonedRestToRestBound, WithoutStretchesIsTheRestToRestBound) {
  const KinematicLimits limits = pumaLimits();
  const JointVector a{0.1, 0.2, -0.3, 0.0, 0.5, 1.0}, b{1.3, -0.2, 0.4, 0.6, -0.5, -1.0};
  EXPECT_NEAR(zonedRestToRestBound({a}, {b}, limits), restToRestBound(a, b, limits), 1e-15);
}

TEST(ZonedRestToRestBound, CreditsAJointTheStretchesHoldStillWithItsWholeMoveBetweenThem) {
  const KinematicLimits limits = pumaLimits();
  const JointVector v = limits.velocityLimits(), acc = limits.accelerationLimits();
  // Like a lift and a lowering: joints 2, 3 and 5 move 0.1 rad within each stretch, joint 1 stays put; between the
  // stretches joint 1 turns 1 rad.
  const JointVector a{0.0, 0.5, -2.9, 0.0, -0.8, 0.0}, b{1.0, 0.5, -2.9, 0.0, -0.8, 0.0};
  auto stretch = [](JointVector q) {
    std::vector<JointVector> s{q};
    for (int k = 1; k <= 4; ++k) {
      q[1] += 0.025;
      q[2] -= 0.025;
      q[4] += 0.025;
      s.push_back(q);
    }
    return s;
  };
  const double t_stretch = std::max({fromRestTime(0.1, v[1], acc[1]), fromRestTime(0.1, v[2], acc[2]),
                                     fromRestTime(0.1, v[4], acc[4])});
  const double expected = 2.0 * t_stretch + bangBangTime(1.0, v[0], acc[0]);
  EXPECT_NEAR(zonedRestToRestBound(stretch(a), stretch(b), limits), expected, 1e-12);
  EXPECT_GT(expected, restToRestBound(a, b, limits) + 0.5);

  // A stretch that turns joint 1 a little frees it: only the stretches' own times and the rest-to-rest bound
  // remain (joint 6, still in both, has nothing to do).
  std::vector<JointVector> turning = stretch(a);
  turning.back()[0] += 1e-3;
  EXPECT_NEAR(zonedRestToRestBound(turning, stretch(b), limits), restToRestBound(a, b, limits), 1e-12);
}

TEST(ZonedRestToRestBound, CountsTheFarthestConfigurationOfAStretchNotOnlyItsEnd) {
  const KinematicLimits limits = pumaLimits();
  const JointVector v = limits.velocityLimits(), acc = limits.accelerationLimits();
  const JointVector a{0.0, 0.5, 0.0, 0.0, 0.0, 0.0}, b{0.0, 0.5, 0.0, 0.0, 0.0, 0.0};
  JointVector out = a, back = a;
  out[1] += 0.3;  // joint 2 goes 0.3 rad out and comes back within the stretch
  const double t = zonedRestToRestBound({a, out, back}, {b}, limits);
  EXPECT_NEAR(t, fromRestTime(0.3, v[1], acc[1]), 1e-12);
}

TEST(ZonedRestToRestBound, NoTimedPathThroughTheStretchesBeatsIt) {
  const KinematicLimits limits = pumaLimits();
  // As the task builds them: rest, a fixed stretch (corners rounded by 2e-4 rad only, so it is followed), a chord
  // on, a free transfer blended as the options say, a chord, a fixed stretch, rest.
  const std::vector<JointVector> leave{{0.2, 0.5, -2.9, 0.0, -0.8, 0.3}, {0.2, 0.55, -2.95, 0.0, -0.75, 0.3},
                                       {0.2, 0.6, -3.0, 0.0, -0.7, 0.3}};
  const std::vector<JointVector> arrive{{1.4, 0.4, -2.8, 0.0, -0.9, 0.3}, {1.4, 0.45, -2.85, 0.0, -0.85, 0.3},
                                        {1.4, 0.5, -2.9, 0.0, -0.8, 0.3}};
  std::vector<JointVector> path = leave;
  path.push_back({0.2, 0.63, -3.03, 0.0, -0.67, 0.3});
  path.push_back({0.8, 0.7, -2.7, 0.0, -0.6, 0.3});
  path.push_back({1.4, 0.53, -2.93, 0.0, -0.77, 0.3});
  for (auto it = arrive.rbegin(); it != arrive.rend(); ++it) path.push_back(*it);
  for (bool blend : {false, true}) {
    for (double deviation : {0.02, 0.1, 0.4}) {
      std::vector<PathSegment> segments = polylineSegments(path);
      for (std::size_t k : {0u, 1u, 5u, 6u}) segments[k].blend_deviation = 2e-4;  // the stretches' corners
      TimingOptions options;
      options.blend = blend;
      options.max_deviation = deviation;
      const Trajectory t = timeParameterize(segments, limits, options);
      EXPECT_GE(t.duration(), zonedRestToRestBound(leave, arrive, limits)) << "deviation " << deviation;
      EXPECT_GT(zonedRestToRestBound(leave, arrive, limits), restToRestBound(leave.front(), arrive.front(), limits));
    }
  }
}

TEST(ZonedRestToRestBound, RefusesAStretchWithoutItsRest) {
  const KinematicLimits limits = pumaLimits();
  EXPECT_THROW(zonedRestToRestBound({}, {JointVector{}}, limits), std::invalid_argument);
  EXPECT_THROW(zonedRestToRestBound({JointVector{}}, {}, limits), std::invalid_argument);
}

}  // namespace
}  // namespace puma_blocks
