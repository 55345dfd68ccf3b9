// recheckTrajectory, the final re-check of a solve: it must find what a state-by-state check of the continuous
// timed trajectory finds (never pass a colliding one), report a colliding state and its time, and prove free
// stretches with few exact checks.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "puma_blocks/task/trajectory_recheck.h"
#include "puma_blocks/trajectory/kinematic_limits.h"
#include "puma_blocks/trajectory/path_segment.h"
#include "puma_blocks/trajectory/time_parameterization.h"
#include "recheck_test_support.h"
#include "test_collision_support.h"

namespace puma_blocks {
namespace {

using test::degrees;
using test::firstCollisionByBruteForce;
using test::puma;

Trajectory timedLine(const JointVector& a, const JointVector& b) {
  return timeParameterize({linearSegment(a, b)}, loadKinematicLimits(defaultLimitsPath()), TimingOptions{});
}

RecheckOptions options() {
  RecheckOptions o;
  o.acceleration = loadKinematicLimits(defaultLimitsPath()).accelerationLimits();
  return o;
}

// The ends of a random motion: a random configuration and one a normal step (1.2 rad a joint) from it, within
// the limits.
std::pair<JointVector, JointVector> randomMotion(std::mt19937_64& rng) {
  const JointVector a = test::randomConfiguration(*puma(), rng);
  JointVector b = a;
  std::normal_distribution<double> n(0.0, 1.2);
  for (std::size_t j = 0; j < kDof; ++j)
    b[j] = std::clamp(a[j] + n(rng), puma()->joints()[j].lower, puma()->joints()[j].upper);
  return {a, b};
}

TEST(TrajectoryRecheck, FindsTheWallOnAStraightJointMotionThroughIt) {
  const CollisionChecker c = test::seedSceneChecker(0.0, false);
  // Above the taller stack to above the destination (the scenario's across-wall query), straight in joint space.
  const JointVector a{1.4885796944900416, 1.0258568953567977, -2.992576076461869, 0.0, -1.1748734724847218,
                      -1.6530129590997518};
  const JointVector b{2.1804650203628055, 0.7233810002841337, -2.957338379593006, 0.0, -0.9076352742809211,
                      -0.9611276332269874};
  ASSERT_TRUE(c.isValid(a));
  ASSERT_TRUE(c.isValid(b));
  const Trajectory t = timedLine(a, b);
  ASSERT_GT(firstCollisionByBruteForce(c, t), 0.0) << "the straight motion was expected to hit the wall";
  const RecheckResult r = recheckTrajectory(c, t, 0.0, t.duration(), options());
  EXPECT_FALSE(r.valid);
  EXPECT_FALSE(c.isValid(r.q));
  EXPECT_GT(r.t, 0.0);
  EXPECT_LT(r.t, t.duration());
  // The reported state lies on the trajectory at the reported time (to the chord's tiny bulge).
  const JointVector on = t.at(r.t).q;
  for (std::size_t j = 0; j < kDof; ++j) EXPECT_NEAR(on[j], r.q[j], 1e-3) << "joint " << j + 1;
}

TEST(TrajectoryRecheck, ProvesAFreeMotionWithFewExactChecks) {
  const CollisionChecker c = test::seedSceneChecker(0.0, false);
  // Arm straight up, turning about joint 1: far from the table, wall and shelf all the way. (Turning the wrist
  // too would bring the wrist's own self pair, a few millimetres apart, into every bound.)
  const Trajectory t = timedLine(degrees(-60, 90, -90, 0, 0, 0), degrees(30, 90, -90, 0, 0, 0));
  const RecheckResult r = recheckTrajectory(c, t, 0.0, t.duration(), options());
  EXPECT_TRUE(r.valid);
  EXPECT_GT(r.bounds, 0u);
  EXPECT_LT(r.bounds, t.points.size() / 4);
  EXPECT_EQ(r.exact_checks, 0u);
}

TEST(TrajectoryRecheck, AgreesWithAStateByStateCheckOfTheContinuousTrajectory) {
  for (const bool holding : {false, true}) {
    SCOPED_TRACE(holding ? "holding a block" : "empty gripper");
    const CollisionChecker c = test::seedSceneChecker(0.0025, holding);
    std::mt19937_64 rng(47);
    int tested = 0, colliding = 0, agreeing = 0;
    while (tested < 40) {
      const auto [a, b] = randomMotion(rng);
      if (!c.isValid(a) || !c.isValid(b)) continue;
      ++tested;
      const Trajectory t = timedLine(a, b);
      const bool brute_valid = firstCollisionByBruteForce(c, t) < 0.0;
      const RecheckResult r = recheckTrajectory(c, t, 0.0, t.duration(), options());
      colliding += !brute_valid;
      // Never passes what the finer check rejects; what it rejects is a state that really collides.
      if (!brute_valid) {
        EXPECT_FALSE(r.valid) << "motion " << tested;
      }
      if (!r.valid) {
        EXPECT_FALSE(c.isValid(r.q));
      }
      agreeing += r.valid == brute_valid;
    }
    EXPECT_GE(colliding, 5);
    EXPECT_LE(colliding, 35);
    EXPECT_GE(agreeing, 38);
  }
}


// Where a bound fails over one chord, the states it proved free (the first fraction of the chord) are not checked;
// the state reported is still the first colliding one of the chord's whole grid.
TEST(TrajectoryRecheck, ReportsTheFirstCollidingStateOfTheChordsWholeGrid) {
  const CollisionChecker c = test::seedSceneChecker(0.0025, false);
  const RecheckOptions o = options();
  std::mt19937_64 rng(11);
  int found = 0;
  for (int tries = 0; found < 15 && tries < 400; ++tries) {
    const auto [a, b] = randomMotion(rng);
    if (!c.isValid(a) || !c.isValid(b)) continue;
    const Trajectory t = timedLine(a, b);
    const RecheckResult r = recheckTrajectory(c, t, 0.0, t.duration(), o);
    if (r.valid) continue;
    ++found;
    // The chord holding the reported time, and its grid (as the re-check makes it).
    std::size_t i = 1;
    while (i + 1 < t.points.size() && t.points[i].t < r.t) ++i;
    const JointVector &p = t.points[i - 1].q, &q = t.points[i].q;
    double sweep = 0.0;
    for (std::size_t j = 0; j < kDof; ++j) sweep += std::abs(q[j] - p[j]) * c.jointReach()[j];
    const int steps = std::max(1, static_cast<int>(std::ceil(sweep / o.check_step)));
    const int k = static_cast<int>(std::lround((r.t - t.points[i - 1].t) / (t.points[i].t - t.points[i - 1].t) * steps));
    ASSERT_GE(k, 1);
    ASSERT_LE(k, steps);
    JointVector grid_k{};
    for (std::size_t j = 0; j < kDof; ++j) grid_k[j] = p[j] + (q[j] - p[j]) * k / steps;
    for (std::size_t j = 0; j < kDof; ++j) EXPECT_NEAR(grid_k[j], r.q[j], 1e-12) << "joint " << j + 1;
    for (int before = 1; before < k; ++before) {
      JointVector x{};
      for (std::size_t j = 0; j < kDof; ++j) x[j] = p[j] + (q[j] - p[j]) * before / steps;
      EXPECT_TRUE(c.isValid(x)) << "grid state " << before << " of " << steps << " collides before the reported " << k;
    }
  }
  EXPECT_GE(found, 10);
}

}  // namespace
}  // namespace puma_blocks
