// The polish of a transfer for time (polishForTime): on the way round the wall it shortens the blended motion as
// the timing itself measures it, never lengthens it, keeps the ends, and leaves every edge free on the scene
// re-checked at a fifth of the planner's step, and the blended trajectory free wherever it was; the same inputs give
// the same path. Through the task, seed-5 with the polish is faster and passes every check a solve must.

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "planning_queries.h"
#include "puma_blocks/planning/motion_planner.h"
#include "puma_blocks/planning/planning_setup.h"
#include "puma_blocks/task/time_polish.h"
#include "puma_blocks/task/trajectory_recheck.h"
#include "test_collision_support.h"
#include "test_task_support.h"
#include "trajectory_test_support.h"

namespace puma_blocks {
namespace {

struct Polished {
  std::vector<JointVector> before, after;
  double saved = 0.0;
};

const KinematicLimits& limits() {
  static const KinematicLimits l = loadKinematicLimits(defaultLimitsPath());
  return l;
}

// The across-the-wall query planned as solve plans a transfer (padded by half a step, via points first), then
// polished on the same padded scene.
Polished planAndPolish(std::uint64_t seed, int evaluations) {
  PlanOptions o = testing_support::viaPointOptions(seed);
  o.checker = StateChecker::Spheres;
  const auto padded = std::make_shared<const CollisionChecker>(test::seedSceneChecker(0.5 * o.max_step, false));
  const PlanResult r = planMotion(padded, testing_support::aboveBlocks(), testing_support::aboveDestination(), o);
  EXPECT_TRUE(r.solved()) << "seed " << seed;
  Polished p;
  p.before = p.after = r.waypoints;
  const PlanningSetup setup = makePlanningSetup(padded, r.waypoints.front(), r.waypoints.back(), o);
  TimePolishOptions polish;
  polish.evaluations = evaluations;
  p.saved = polishForTime(*setup.simple->getSpaceInformation(), p.after, {}, {}, limits(), taskTiming(), polish).saved_s;
  return p;
}

double blendedDuration(const std::vector<JointVector>& path) {
  return timeParameterize(polylineSegments(path), limits(), taskTiming()).duration();
}

bool blendedFree(const CollisionChecker& scene, const std::vector<JointVector>& path) {
  const Trajectory t = timeParameterize(polylineSegments(path), limits(), taskTiming());
  RecheckOptions recheck;
  recheck.check_step = 0.001;
  recheck.acceleration = limits().accelerationLimits();
  return recheckTrajectory(scene, t, 0.0, t.duration(), recheck).valid;
}

TEST(TimePolish, ShortensTheWayRoundTheWallAndKeepsItFree) {
  const auto scene = std::make_shared<const CollisionChecker>(test::seedSceneChecker(0.0, false));
  const double fine = 0.2 * PlanOptions{}.max_step;
  int polished = 0, corners = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Polished p = planAndPolish(seed, 400);
    if (p.before.size() < 3) continue;
    ++corners;
    EXPECT_GE(p.saved, 0.0) << "seed " << seed;
    // What it reports saved is what the timing finds, path for path.
    EXPECT_NEAR(blendedDuration(p.before) - blendedDuration(p.after), p.saved, 1e-9) << "seed " << seed;
    ASSERT_EQ(p.after.size(), p.before.size());
    EXPECT_EQ(p.after.front(), p.before.front());
    EXPECT_EQ(p.after.back(), p.before.back());
    for (std::size_t i = 1; i < p.after.size(); ++i)
      EXPECT_TRUE(straightMotionValid(*scene, p.after[i - 1], p.after[i], fine)) << "seed " << seed << " edge " << i;
    // The arcs it changed were checked: what was free blended stays free.
    if (blendedFree(*scene, p.before)) {
      EXPECT_TRUE(blendedFree(*scene, p.after)) << "seed " << seed;
    }
    polished += p.saved > 0.05;
  }
  // A path whose blends already clip the wall keeps them (every arc a move changes must be free): seeds 2, 3 and 6
  // here. The others gain 0.06 to 1.6 s.
  ASSERT_GE(corners, 5) << "too few paths round the wall with a via point to test";
  EXPECT_GE(polished, 3) << "the polish took less than 50 ms off too many paths round the wall";
}

TEST(TimePolish, TheSameInputsGiveTheSamePath) {
  const Polished a = planAndPolish(3, 300), b = planAndPolish(3, 300);
  EXPECT_EQ(a.after, b.after);
  EXPECT_EQ(a.saved, b.saved);
}

TEST(TimePolish, WithoutABudgetOrAnInteriorVertexNothingMoves) {
  const Polished none = planAndPolish(2, 0);
  EXPECT_EQ(none.saved, 0.0);
  EXPECT_EQ(none.after, none.before);

  const auto scene = std::make_shared<const CollisionChecker>(test::seedSceneChecker(0.0, false));
  JointVector b = testing_support::aboveBlocks();
  b[0] += 0.1;
  std::vector<JointVector> straight{testing_support::aboveBlocks(), b};
  const PlanningSetup setup = makePlanningSetup(scene, straight.front(), straight.back(), PlanOptions{});
  const std::vector<JointVector> kept = straight;
  const TimePolishResult r = polishForTime(*setup.simple->getSpaceInformation(), straight, {}, {}, limits(), taskTiming());
  EXPECT_EQ(r.saved_s, 0.0);
  EXPECT_EQ(r.timings, 0);
  EXPECT_EQ(straight, kept);
}

TEST(TimePolish, SeedFiveIsFasterPolishedAndSoundAsEverySolve) {
  test::Fixture plain = test::load("seed-5-two-stacks");
  test::Fixture polished = test::load("seed-5-two-stacks");
  polished.options.polish = 400;
  const TaskResult a = solveTask(plain.robot, plain.scenario, plain.matrix, plain.options);
  const TaskResult b = solveTask(polished.robot, polished.scenario, polished.matrix, polished.options);
  ASSERT_TRUE(a.solved && b.solved) << a.failure << b.failure;
  EXPECT_EQ(a.polish.changed, 0);
  EXPECT_GT(b.polish.changed, 4);
  EXPECT_GT(b.polish.timings, b.polish.changed);
  EXPECT_LE(b.polish.timings, 400 * 17) << "more timings than 400 for each of the 17 transfers";
  EXPECT_LT(b.duration_s, a.duration_s - 1.0) << "the polish took less than a second off seed-5";
  EXPECT_EQ(b.moves.size(), a.moves.size());
  test::expectTowerBuilt(polished, b);
  test::expectTrajectorySound(polished, b);
  EXPECT_GE(b.min_clearance, polished.options.margin - 1e-4) << "the polished transfers give up the margin";
}

// A move's two transfers are polished side by side: the trajectory is the one thread's, on any number (also run
// under ThreadSanitizer, scripts/sanitize).
TEST(Concurrency, ThePolishedSolveIsTheSameOnAnyNumberOfThreads) {
  std::vector<Trajectory> runs;
  for (unsigned threads : {1u, 2u, 3u}) {
    test::Fixture f = test::load("seed-4-one-stack");
    f.options.polish = 150;
    f.options.threads = threads;
    const TaskResult r = solveTask(f.robot, f.scenario, f.matrix, f.options);
    ASSERT_TRUE(r.solved) << r.failure;
    ASSERT_GT(r.polish.changed, 0);
    runs.push_back(r.trajectory);
  }
  for (std::size_t k = 1; k < runs.size(); ++k) {
    SCOPED_TRACE("threads " + std::to_string(k + 1));
    test::expectSameTiming(runs[k], runs[0]);
  }
}

}  // namespace
}  // namespace puma_blocks
