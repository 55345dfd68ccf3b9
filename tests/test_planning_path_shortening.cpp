// Shorter transfers: the straight motion when it is free, via points round the wall, partial shortcuts. Over
// fixed seeds on the across-the-wall query: every path, planned on the scene padded by half the planner's step as
// solve plans it, is valid on the scene itself re-checked at a fifth of that step, and the shortening makes paths
// shorter than the planner's shortcut paths.

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "planning_queries.h"
#include "puma_blocks/planning/motion_planner.h"
#include "puma_blocks/planning/partial_shortcut.h"
#include "puma_blocks/planning/planning_setup.h"
#include "puma_blocks/planning/seed_sequence.h"
#include "puma_blocks/planning/via_point_search.h"
#include "test_collision_support.h"

namespace puma_blocks {
namespace {

std::shared_ptr<const CollisionChecker> seedScene(double padding = 0.0) {
  return std::make_shared<const CollisionChecker>(test::seedSceneChecker(padding, false));
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void expectValidAtFineResolution(const CollisionChecker& checker, const PlanResult& r, const PlanOptions& o) {
  for (std::size_t i = 1; i < r.waypoints.size(); ++i)
    ASSERT_TRUE(straightMotionValid(checker, r.waypoints[i - 1], r.waypoints[i], 0.2 * o.max_step)) << "edge " << i;
}

TEST(PathShortening, AFreeStraightMotionIsThePathAndNoPlannerRuns) {
  const auto checker = seedScene();
  PlanOptions o;
  o.direct_first = true;
  const JointVector a = testing_support::aboveBlocks();
  JointVector b = a;
  b[0] += 0.1;
  b[5] -= 0.2;
  const PlanResult r = planMotion(checker, a, b, o);
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.method, PlanResult::Method::Direct);
  ASSERT_EQ(r.waypoints.size(), 2u);
  EXPECT_NEAR(r.path_length, pathLength({a, b}), 1e-12);
}

TEST(PathShortening, ViaPointsAndPartialShortcutsShortenTheWayRoundTheWall) {
  const auto checker = seedScene(0.5 * PlanOptions{}.max_step);
  const auto scene = seedScene();
  std::vector<double> plain, shortened;
  int via = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    PlanOptions o;
    o.seed = seed;
    o.interpolate = false;
    o.direct_first = true;
    const PlanResult before = planMotion(checker, testing_support::aboveBlocks(), testing_support::aboveDestination(), o);
    ASSERT_TRUE(before.solved()) << "seed " << seed;
    EXPECT_EQ(before.method, PlanResult::Method::Planner) << "the straight motion goes through the wall";
    o.via_points = 120;
    o.partial_shortcuts = 20;
    const PlanResult after = planMotion(checker, testing_support::aboveBlocks(), testing_support::aboveDestination(), o);
    ASSERT_TRUE(after.solved()) << "seed " << seed;
    expectValidAtFineResolution(*scene, after, o);
    via += after.method == PlanResult::Method::ViaPoint;
    plain.push_back(before.path_length);
    shortened.push_back(after.path_length);
  }
  EXPECT_GE(via, 7) << "via points found the way in too few seeds";
  EXPECT_LT(median(shortened), 0.6 * median(plain));
}

TEST(PathShortening, TheSameSeedGivesTheSamePath) {
  const auto checker = seedScene();
  PlanOptions o;
  o.seed = 5;
  o.via_points = 120;
  o.partial_shortcuts = 20;
  o.attempts = 2;
  const PlanResult a = planMotion(checker, testing_support::aboveBlocks(), testing_support::aboveDestination(), o);
  const PlanResult b = planMotion(checker, testing_support::aboveBlocks(), testing_support::aboveDestination(), o);
  ASSERT_TRUE(a.solved());
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  for (std::size_t i = 0; i < a.waypoints.size(); ++i)
    for (std::size_t j = 0; j < kDof; ++j) EXPECT_EQ(a.waypoints[i][j], b.waypoints[i][j]);
}

// The sphere screening of via-point candidates rejects only what their exact motion checks would, so it finds the
// same path as the search without it: over ten seeds, on the scene itself and padded by 2.5 and 5 mm.
TEST(PathShortening, ScreeningViaPointsWithTheSpheresFindsTheSamePath) {
  int found = 0;
  for (double padding : {0.0, 0.0025, 0.005}) {
    const auto checker = seedScene(padding);
    PlanOptions o;
    o.checker = StateChecker::Spheres;
    const JointVector from = testing_support::aboveBlocks(), to = testing_support::aboveDestination();
    const PlanningSetup setup = makePlanningSetup(checker, from, to, o, SetupDescription::Brief);
    ASSERT_NE(setup.motion->spheres(), nullptr);
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      ViaPointOptions plain;
      plain.samples_per_spread = 360;
      plain.seed = seed;
      ViaPointOptions screened = plain;
      screened.screen = setup.motion.get();
      const auto a = viaPointPath(*setup.simple->getSpaceInformation(), from, to, plain);
      const auto b = viaPointPath(*setup.simple->getSpaceInformation(), from, to, screened);
      ASSERT_EQ(a.has_value(), b.has_value()) << "seed " << seed;
      if (!a) continue;
      ++found;
      ASSERT_EQ(a->size(), b->size()) << "seed " << seed;
      for (std::size_t i = 0; i < a->size(); ++i)
        for (std::size_t j = 0; j < kDof; ++j) EXPECT_EQ((*a)[i][j], (*b)[i][j]) << "seed " << seed;
    }
  }
  EXPECT_GE(found, 25) << "too few seeds found a via-point path to compare";
}

// The candidates checked side by side on the process's worker threads: the same path as on one thread, screened or
// not, with the first valid candidate found by whichever thread (also run under TSan: suite Concurrency).
TEST(Concurrency, ViaPointSearchFindsTheSamePathOnAnyNumberOfThreads) {
  int found = 0;
  for (double padding : {0.0, 0.005}) {
    const auto checker = seedScene(padding);
    PlanOptions o;
    o.checker = StateChecker::Spheres;
    const JointVector from = testing_support::aboveBlocks(), to = testing_support::aboveDestination();
    const PlanningSetup setup = makePlanningSetup(checker, from, to, o, SetupDescription::Brief);
    for (std::uint64_t seed = 1; seed <= 8; ++seed)
      for (const bool screen : {false, true}) {
        ViaPointOptions one;
        one.samples_per_spread = 360;
        one.seed = seed;
        if (screen) one.screen = setup.motion.get();
        const auto expected = viaPointPath(*setup.simple->getSpaceInformation(), from, to, one);
        found += expected.has_value();
        for (const unsigned threads : {2u, 4u, 0u}) {
          ViaPointOptions many = one;
          many.threads = threads;
          const auto got = viaPointPath(*setup.simple->getSpaceInformation(), from, to, many);
          ASSERT_EQ(got.has_value(), expected.has_value()) << "seed " << seed << ", " << threads << " threads";
          if (got) {
            EXPECT_EQ(*got, *expected) << "seed " << seed << ", " << threads << " threads";
          }
        }
      }
  }
  EXPECT_GE(found, 20) << "too few seeds found a via-point path to compare";
}

// The attempts after the straight motion run side by side (PlanOptions::attempt_threads): the path kept, and what
// was counted, are those of one thread, with the length and with a cost of the kind solve uses (a timing, called
// from the workers).
TEST(Concurrency, AttemptsSideBySideKeepTheSamePath) {
  const auto checker = seedScene();
  const JointVector from = testing_support::aboveBlocks(), to = testing_support::aboveDestination();
  const auto cost = [](const std::vector<JointVector>& path) {
    double worst = 0.0;  // the slowest joint's travel, a stand-in for a time that is not the length
    for (std::size_t j = 0; j < kDof; ++j) {
      double travel = 0.0;
      for (std::size_t i = 1; i < path.size(); ++i) travel += std::abs(path[i][j] - path[i - 1][j]);
      worst = std::max(worst, travel);
    }
    return worst;
  };
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
    for (const bool by_cost : {false, true}) {
      PlanOptions o = testing_support::viaPointOptions(seed);
      o.checker = StateChecker::Spheres;
      o.attempts = 5;
      if (by_cost) o.path_cost = cost;
      const PlanResult one = planMotion(checker, from, to, o);
      ASSERT_TRUE(one.solved()) << "seed " << seed;
      for (const unsigned threads : {2u, 4u, 0u}) {
        PlanOptions many = o;
        many.attempt_threads = threads;
        const PlanResult got = planMotion(checker, from, to, many);
        ASSERT_TRUE(got.solved());
        EXPECT_EQ(got.waypoints, one.waypoints) << "seed " << seed << ", " << threads << " threads";
        EXPECT_EQ(got.attempts, one.attempts);
        EXPECT_EQ(got.validity_checks, one.validity_checks);
        EXPECT_EQ(got.motion_checks, one.motion_checks);
      }
    }
}

// Each joint's travel along a path, summed over its edges.
JointVector jointTravel(const std::vector<JointVector>& path) {
  JointVector travel{};
  for (std::size_t i = 1; i < path.size(); ++i)
    for (std::size_t j = 0; j < kDof; ++j) travel[j] += std::abs(path[i][j] - path[i - 1][j]);
  return travel;
}

TEST(PathShortening, AnOvershootInOpenSpaceGoesBackToTheNearerNeighbour) {
  const auto checker = seedScene();
  const JointVector from = testing_support::aboveBlocks();
  const PlanningSetup setup = makePlanningSetup(checker, from, from, PlanOptions{}, SetupDescription::Brief);
  JointVector to = from, via = from;
  to[0] -= 0.2;  // away from the wall
  via[0] -= 0.35;  // beyond both ends in joint 1
  via[5] += 0.3;   // and in joint 6
  std::vector<JointVector> path{from, via, to};
  ASSERT_TRUE(straightMotionValid(*checker, from, via, 0.001) && straightMotionValid(*checker, via, to, 0.001));
  EXPECT_EQ(clampOvershoots(*setup.simple->getSpaceInformation(), path), 2);
  EXPECT_EQ(path[1][0], to[0]);    // the nearer neighbour's value
  EXPECT_EQ(path[1][5], from[5]);  // both neighbours have the same
  for (std::size_t j = 1; j < 5; ++j) EXPECT_EQ(path[1][j], via[j]) << "joint " << j + 1;
  EXPECT_EQ(path.front(), from);
  EXPECT_EQ(path.back(), to);
}

// Round the wall the detours must overshoot in some joints (the elbow folds and unfolds): what the clamp takes out
// keeps every edge valid and no joint's travel longer.
TEST(PathShortening, ClampingOvershootsRoundTheWallKeepsThePathValidAndNoJointLonger) {
  const double padding = 0.5 * PlanOptions{}.max_step;
  const auto checker = seedScene(padding);
  const auto scene = seedScene();
  const JointVector from = testing_support::aboveBlocks(), to = testing_support::aboveDestination();
  const PlanningSetup setup = makePlanningSetup(checker, from, to, PlanOptions{}, SetupDescription::Brief);
  int paths = 0, kept = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    ViaPointOptions via;
    via.samples_per_spread = 360;
    via.seed = seed;
    const auto found = viaPointPath(*setup.simple->getSpaceInformation(), from, to, via);
    if (!found) continue;
    ++paths;
    std::vector<JointVector> path = *found;
    kept += clampOvershoots(*setup.simple->getSpaceInformation(), path);
    ASSERT_EQ(path.size(), found->size());
    EXPECT_EQ(path.front(), from);
    EXPECT_EQ(path.back(), to);
    const JointVector before = jointTravel(*found), after = jointTravel(path);
    for (std::size_t j = 0; j < kDof; ++j) EXPECT_LE(after[j], before[j] + 1e-12) << "seed " << seed << " joint " << j + 1;
    for (std::size_t i = 1; i < path.size(); ++i)
      ASSERT_TRUE(straightMotionValid(*scene, path[i - 1], path[i], 0.2 * PlanOptions{}.max_step))
          << "seed " << seed << " edge " << i;
  }
  EXPECT_GE(paths, 8);
  EXPECT_GT(kept, 0) << "no overshoot was taken out of any detour";
}

TEST(PathShortening, MoreAttemptsNeverGiveALongerPath) {
  const auto checker = seedScene();
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    PlanOptions o;
    o.seed = seed;
    o.interpolate = false;
    const PlanResult one = planMotion(checker, testing_support::aboveBlocks(), testing_support::aboveDestination(), o);
    o.attempts = 3;
    const PlanResult three = planMotion(checker, testing_support::aboveBlocks(), testing_support::aboveDestination(), o);
    ASSERT_TRUE(one.solved() && three.solved());
    EXPECT_LE(three.path_length, one.path_length + 1e-12) << "seed " << seed;
    EXPECT_EQ(three.attempts, 3);
  }
}

// What each of `attempts` attempts of planMotion plans, run alone: the k-th seeded as planMotion seeds it, the
// first with the straight motion tried first.
std::vector<PlanResult> singleRuns(const std::shared_ptr<const CollisionChecker>& checker, const JointVector& from,
                                   const JointVector& to, const PlanOptions& o, int attempts) {
  std::vector<PlanResult> singles;
  for (int k = 0; k < attempts; ++k) {
    PlanOptions one = o;
    one.seed = k == 0 ? o.seed : deriveSeed(o.seed, static_cast<std::uint64_t>(k));
    one.direct_first = k == 0;
    singles.push_back(planMotion(checker, from, to, one));
  }
  return singles;
}

// Attempts are compared by PlanOptions::path_cost when one is given, each finished (partial shortcuts included):
// the path kept is the one the single run of the cheapest attempt's seed gives, the first of equals. Checked with
// the length and with a cost that prefers long paths, so that the two choices differ in some seed.
TEST(PathShortening, AttemptsKeepThePathOfLeastCost) {
  const auto checker = seedScene();
  const JointVector from = testing_support::aboveBlocks(), to = testing_support::aboveDestination();
  constexpr int kAttempts = 4;
  int differ = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    PlanOptions o = testing_support::viaPointOptions(seed);
    const std::vector<PlanResult> singles = singleRuns(checker, from, to, o, kAttempts);
    for (int k = 0; k < kAttempts; ++k) ASSERT_TRUE(singles[k].solved()) << "seed " << seed << " attempt " << k;
    std::vector<std::size_t> chosen;
    for (const auto& cost : {std::function<double(const std::vector<JointVector>&)>{},
                             std::function<double(const std::vector<JointVector>&)>(
                                 [](const std::vector<JointVector>& path) { return -pathLength(path); })}) {
      std::size_t expected = 0;
      const auto value = [&](const PlanResult& r) { return cost ? cost(r.waypoints) : r.path_length; };
      for (std::size_t k = 1; k < singles.size(); ++k)
        if (value(singles[k]) < value(singles[expected])) expected = k;
      o.attempts = kAttempts;
      o.path_cost = cost;
      const PlanResult all = planMotion(checker, from, to, o);
      ASSERT_TRUE(all.solved());
      EXPECT_EQ(all.attempts, kAttempts);
      EXPECT_EQ(all.waypoints, singles[expected].waypoints) << "seed " << seed << ": attempt " << expected << " expected";
      chosen.push_back(expected);
    }
    differ += chosen[0] != chosen[1];
  }
  EXPECT_GT(differ, 0) << "the two costs chose alike in every seed: the test does not tell them apart";
}

// PlanOptions::fallback_attempts: a single attempt whose path is the planner's (the straight motion blocked, no via
// points asked for) becomes that many, the first among them, and the path kept is the single run of the cheapest
// attempt's seed, on any number of threads. A via-point path is kept as it is, without more runs.
TEST(PathShortening, APlannersPathGetsTheFallbackAttemptsAndTheCheapestIsKept) {
  const auto checker = seedScene();
  const JointVector from = testing_support::aboveBlocks(), to = testing_support::aboveDestination();
  constexpr int kAttempts = 4;
  const auto cost = [](const std::vector<JointVector>& path) { return pathLength(path); };
  int improved = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    PlanOptions o = testing_support::viaPointOptions(seed);
    o.via_points = 0;
    o.path_cost = cost;
    const std::vector<PlanResult> singles = singleRuns(checker, from, to, o, kAttempts);
    for (int k = 0; k < kAttempts; ++k) {
      ASSERT_TRUE(singles[k].solved()) << "seed " << seed << " attempt " << k;
      ASSERT_EQ(singles[k].method, PlanResult::Method::Planner);
      EXPECT_EQ(singles[k].attempts, 1);
    }
    std::size_t expected = 0;
    for (std::size_t k = 1; k < singles.size(); ++k)
      if (cost(singles[k].waypoints) < cost(singles[expected].waypoints)) expected = k;
    improved += expected != 0;
    o.fallback_attempts = kAttempts;
    for (const unsigned threads : {1u, 2u}) {
      o.attempt_threads = threads;
      const PlanResult all = planMotion(checker, from, to, o);
      ASSERT_TRUE(all.solved());
      EXPECT_EQ(all.attempts, kAttempts);
      EXPECT_EQ(all.waypoints, singles[expected].waypoints)
          << "seed " << seed << ", " << threads << " threads: attempt " << expected << " expected";
      EXPECT_LE(cost(all.waypoints), cost(singles[0].waypoints));
    }
    // With via points the single run finds its path through them: no more runs.
    PlanOptions via = testing_support::viaPointOptions(seed);
    const PlanResult plain = planMotion(checker, from, to, via);
    via.fallback_attempts = kAttempts;
    via.path_cost = cost;
    const PlanResult kept = planMotion(checker, from, to, via);
    ASSERT_TRUE(plain.solved() && kept.solved());
    ASSERT_EQ(plain.method, PlanResult::Method::ViaPoint) << "seed " << seed;
    EXPECT_EQ(kept.attempts, 1);
    EXPECT_EQ(kept.waypoints, plain.waypoints);
  }
  EXPECT_GT(improved, 0) << "the first attempt was the cheapest in every seed: the test does not show the others";
}

}  // namespace
}  // namespace puma_blocks
