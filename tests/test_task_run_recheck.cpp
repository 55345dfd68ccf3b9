// Motions re-checked on their runs as the timing finishes them (RunRecheck, and BackgroundTiming with a re-check):
// each motion in one blended run is judged as a state-by-state check of the whole timed trajectory judges it,
// a motion not in one run is left to the caller, and the results do not depend on when or where they were made.

#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "planning_queries.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/common/joint_distance.h"
#include "puma_blocks/task/background_timing.h"
#include "puma_blocks/task/blend_repair.h"
#include "puma_blocks/task/motion_measures.h"
#include "puma_blocks/task/run_recheck.h"
#include "puma_blocks/task/task_solver.h"
#include "puma_blocks/trajectory/time_parameterization.h"
#include "recheck_test_support.h"
#include "test_collision_support.h"
#include "test_task_support.h"
#include "trajectory_test_support.h"

namespace puma_blocks {
namespace {

using test::firstCollisionByBruteForce;
using test::pumaLimits;

// Above the taller stack and above the destination (the seed scene's across-wall query): the straight joint
// motion between them passes through the wall.
const JointVector kAboveStack{1.4885796944900416, 1.0258568953567977, -2.992576076461869, 0.0, -1.1748734724847218,
                              -1.6530129590997518};
const JointVector kAboveTower{2.1804650203628055, 0.7233810002841337, -2.957338379593006, 0.0, -0.9076352742809211,
                              -0.9611276332269874};

// Four motions as a task hands them over: a free one (its corner into the next rounded within 0.1 rad) whose run goes
// on into the second, which crosses the wall and ends at a rest; a function segment (in no run); a free one back, ending at a rest.
std::vector<std::vector<PathSegment>> fourMotions() {
  JointVector away = kAboveStack;  // joint 1 turned away from the wall
  away[0] -= 0.5;
  away[5] += 0.4;
  std::vector<PathSegment> free_start = polylineSegments({away, kAboveStack});
  free_start.back().rest_at_end = false;
  std::vector<PathSegment> through_wall = polylineSegments({kAboveStack, kAboveTower});
  through_wall.back().rest_at_end = true;
  const std::vector<PathSegment> function = {functionSegment([](double s) {
    JointVector q = kAboveTower;
    q[5] += 0.2 * s;
    return q;
  })};
  JointVector wrist = kAboveTower;
  wrist[5] += 0.2;
  JointVector back = wrist;
  back[3] = 0.3;
  back[5] = -0.6;
  std::vector<PathSegment> free_end = polylineSegments({wrist, back});
  free_end.back().rest_at_end = true;
  return {free_start, through_wall, function, free_end};
}

TimingOptions blended() { return test::blendedTiming(0.1); }

RecheckOptions recheckOptions() {
  RecheckOptions o;
  o.acceleration = pumaLimits().accelerationLimits();
  return o;
}

MeasureSpec measureSpec(const std::shared_ptr<const CollisionChecker>& scene) {
  MeasureSpec spec;
  spec.robot = test::puma();
  spec.scene = scene;
  return spec;
}

// Measures are compared to the bit: where they are made must not change what is reported.
void expectSameMeasures(const std::optional<MotionMeasures>& got, const std::optional<MotionMeasures>& want) {
  ASSERT_EQ(got.has_value(), want.has_value());
  if (!got) return;
  EXPECT_EQ(got->joint_length, want->joint_length);
  EXPECT_EQ(got->tool_length, want->tool_length);
  EXPECT_EQ(got->min_clearance, want->min_clearance);
}

void expectSameResult(const std::optional<RecheckResult>& got, const std::optional<RecheckResult>& want) {
  ASSERT_EQ(got.has_value(), want.has_value());
  if (!got) return;
  EXPECT_EQ(got->valid, want->valid);
  EXPECT_EQ(got->t, want->t);
  EXPECT_EQ(got->q, want->q);
  EXPECT_EQ(got->exact_checks, want->exact_checks);
  EXPECT_EQ(got->bounds, want->bounds);
}

TEST(RunRecheck, JudgesEachMotionInOneRunAsTheWholeTrajectoryStateByState) {
  const auto checker = std::make_shared<const CollisionChecker>(test::seedSceneChecker(0.0, false));
  ASSERT_TRUE(checker->isValid(kAboveStack));
  ASSERT_TRUE(checker->isValid(kAboveTower));
  const KinematicLimits limits = pumaLimits();
  std::vector<PathSegment> all;
  RunRecheck runs(recheckOptions(), blended().dt);
  std::vector<std::pair<std::size_t, std::size_t>> ranges;  // each motion's segments
  for (const std::vector<PathSegment>& motion : fourMotions()) {
    ranges.emplace_back(all.size(), all.size() + motion.size() - 1);
    all.insert(all.end(), motion.begin(), motion.end());
    runs.add(motion.size(), checker);
  }
  SpanTimings timings;
  runs.check(timings, timings.prepare(all, 0, limits, blended()));
  const std::vector<std::optional<RecheckResult>>& got = runs.results();
  ASSERT_EQ(got.size(), 4u);
  EXPECT_FALSE(got[2].has_value()) << "a function segment is in no run";

  const Trajectory whole = timeParameterize(all, limits, blended());
  std::vector<bool> brute_free;
  for (const auto& [first, last] : ranges)
    brute_free.push_back(firstCollisionByBruteForce(*checker, whole, whole.segment_times[first].t0,
                                                    whole.segment_times[last].t1) < 0.0);
  // Not vacuous: the second motion hits the wall, the others are free.
  ASSERT_TRUE(brute_free[0]);
  ASSERT_FALSE(brute_free[1]);
  ASSERT_TRUE(brute_free[3]);
  for (std::size_t i : {0u, 1u, 3u}) {
    ASSERT_TRUE(got[i].has_value()) << "motion " << i;
    EXPECT_EQ(got[i]->valid, brute_free[i]) << "motion " << i;
  }
  // The colliding state lies on the run, in the second motion's time (from the run's start: the first motion's).
  EXPECT_FALSE(checker->isValid(got[1]->q));
  EXPECT_GT(got[1]->t, whole.segment_times[ranges[1].first].t0);
  EXPECT_LT(got[1]->t, whole.segment_times[ranges[1].second].t1);
}

TEST(RunRecheck, FindsTheSameMotionByMotionAsAtTheEnd) {
  const auto checker = std::make_shared<const CollisionChecker>(test::seedSceneChecker(0.005, false));
  const KinematicLimits limits = pumaLimits();
  std::vector<PathSegment> all;
  RunRecheck at_end(recheckOptions(), blended().dt), as_they_come(recheckOptions(), blended().dt);
  SpanTimings timings_end, timings_coming;
  std::size_t from = 0;
  for (const std::vector<PathSegment>& motion : fourMotions()) {
    all.insert(all.end(), motion.begin(), motion.end());
    at_end.add(motion.size(), checker, measureSpec(checker));
    as_they_come.add(motion.size(), checker, measureSpec(checker));
    from = timings_coming.prepare(all, from, limits, blended());
    as_they_come.check(timings_coming, from);
  }
  at_end.check(timings_end, timings_end.prepare(all, 0, limits, blended()));
  ASSERT_EQ(at_end.results().size(), as_they_come.results().size());
  for (std::size_t i = 0; i < at_end.results().size(); ++i) {
    SCOPED_TRACE(i);
    expectSameResult(as_they_come.results()[i], at_end.results()[i]);
    expectSameMeasures(as_they_come.measures()[i], at_end.measures()[i]);
  }
  EXPECT_FALSE(at_end.measures()[2].has_value()) << "a function segment is in no run";
  EXPECT_GT(at_end.measures()[1]->joint_length, 0.5);
}

// The first run starts the trajectory, so on it alone a motion has the samples and the time it has on the whole
// trajectory: measured on either, its lengths and clearance are the same to the bit; and they are what a fine walk
// along the motion gives (lengths to 0.1 %, the clearance no less than the least over every sample).
TEST(RunRecheck, MeasuresAMotionOnItsRunAsOnTheWholeTrajectory) {
  const auto checker = std::make_shared<const CollisionChecker>(test::seedSceneChecker(0.0, false));
  const KinematicLimits limits = pumaLimits();
  std::vector<PathSegment> all;
  RunRecheck runs(recheckOptions(), blended().dt);
  std::vector<std::pair<std::size_t, std::size_t>> ranges;  // each motion's segments [first, end)
  for (const std::vector<PathSegment>& motion : fourMotions()) {
    ranges.emplace_back(all.size(), all.size() + motion.size());
    all.insert(all.end(), motion.begin(), motion.end());
    runs.add(motion.size(), nullptr, measureSpec(checker));
  }
  SpanTimings timings;
  runs.check(timings, timings.prepare(all, 0, limits, blended()));
  const Trajectory whole = timeParameterize(all, limits, blended());
  const auto time = [&](std::size_t segment) { return whole.segment_times[segment]; };
  // The first two motions share the first run and split their blend arc in the middle.
  const double split = 0.5 * (time(ranges[0].second - 1).t1 + time(ranges[1].first).t0);
  const MotionMeasures first = measureMotion(measureSpec(checker), whole, 0.0, split, time(ranges[0].first).t0,
                                             time(ranges[0].second - 1).t1);
  const MotionMeasures second = measureMotion(measureSpec(checker), whole, split, time(ranges[1].second - 1).t1,
                                              time(ranges[1].first).t0, time(ranges[1].second - 1).t1);
  expectSameMeasures(runs.measures()[0], first);
  expectSameMeasures(runs.measures()[1], second);

  // Lengths against a walk at a tenth of the step, the clearance against every sample's.
  for (std::size_t i : {0u, 1u}) {
    SCOPED_TRACE(i);
    const double t0 = i == 0 ? 0.0 : split, t1 = i == 0 ? split : time(ranges[1].second - 1).t1;
    double joints = 0.0, least = std::numeric_limits<double>::infinity();
    constexpr int kSteps = 4000;
    for (int k = 1; k <= kSteps; ++k)
      joints += jointDistance(whole.at(t0 + (t1 - t0) * (k - 1) / kSteps).q, whole.at(t0 + (t1 - t0) * k / kSteps).q);
    for (const TrajectoryPoint& p : whole.points)
      if (p.t >= time(ranges[i].first).t0 && p.t <= time(ranges[i].second - 1).t1)
        least = std::min(least, checker->clearance(p.q, std::numeric_limits<double>::infinity()));
    EXPECT_NEAR(runs.measures()[i]->joint_length, joints, 1e-3 * joints);
    EXPECT_GE(runs.measures()[i]->min_clearance, least);
  }
}

TEST(Concurrency, BackgroundTimingRechecksEachMotionAsRunRecheckDoes) {
  const auto checker = std::make_shared<const CollisionChecker>(test::seedSceneChecker(0.005, true));
  const KinematicLimits limits = pumaLimits();
  std::vector<PathSegment> all;
  RunRecheck here(recheckOptions(), blended().dt);
  for (const std::vector<PathSegment>& motion : fourMotions()) {
    all.insert(all.end(), motion.begin(), motion.end());
    here.add(motion.size(), checker, measureSpec(checker));
  }
  SpanTimings timings;
  here.check(timings, timings.prepare(all, 0, limits, blended()));
  for (int repeat = 0; repeat < 10; ++repeat) {
    BackgroundTiming background(limits, blended(), recheckOptions());
    for (const std::vector<PathSegment>& motion : fourMotions()) background.add(motion, checker, measureSpec(checker));
    ASSERT_NE(background.finish(), nullptr);
    const std::vector<std::optional<RecheckResult>> checks = background.checks();
    ASSERT_EQ(checks.size(), here.results().size());
    for (std::size_t i = 0; i < checks.size(); ++i) {
      SCOPED_TRACE(i);
      expectSameResult(checks[i], here.results()[i]);
    }
    const std::vector<std::optional<MotionMeasures>> measures = background.measures();
    ASSERT_EQ(measures.size(), here.measures().size());
    for (std::size_t i = 0; i < measures.size(); ++i) {
      SCOPED_TRACE(i);
      expectSameMeasures(measures[i], here.measures()[i]);
    }
  }
}

// seed-5's solve rounds four blends less after the re-check finds them through an obstacle: found and rounded less
// on the runs ahead (RunRecheck::Repair), the repair makes the very trajectory it makes from the whole trajectory's
// re-check, on one thread and two.
TEST(RunRecheck, TheBlendRepairFromTheRunsCollisionsIsTheWholeTrajectorys) {
  test::Fixture f = test::load("seed-5-two-stacks");
  f.options.recheck_ahead = false;
  f.options.threads = 1;
  const TaskResult whole = solveTask(f.robot, f.scenario, f.matrix, f.options);
  ASSERT_TRUE(whole.solved) << whole.failure;
  ASSERT_GT(whole.blends_reduced, 0) << "expected blends to repair, so that the test is not vacuous";
  for (const unsigned threads : {1u, 2u}) {
    SCOPED_TRACE(testing::Message() << threads << " threads");
    f.options.recheck_ahead = true;
    f.options.threads = threads;
    const TaskResult ahead = solveTask(f.robot, f.scenario, f.matrix, f.options);
    ASSERT_TRUE(ahead.solved) << ahead.failure;
    EXPECT_EQ(ahead.blends_reduced, whole.blends_reduced);
    ASSERT_EQ(ahead.trajectory.points.size(), whole.trajectory.points.size());
    for (std::size_t i = 0; i < whole.trajectory.points.size(); ++i)
      ASSERT_EQ(ahead.trajectory.points[i].q, whole.trajectory.points[i].q) << "sample " << i;
    EXPECT_EQ(ahead.min_clearance, whole.min_clearance);
    // Every motion's lengths and clearance, measured on the runs ahead or at the end, alike to the bit.
    ASSERT_EQ(ahead.moves.size(), whole.moves.size());
    for (std::size_t m = 0; m < whole.moves.size(); ++m)
      for (std::size_t k = 0; k < whole.moves[m].motions.size(); ++k) {
        SCOPED_TRACE(testing::Message() << "move " << m << " motion " << k);
        const MotionRecord &a = ahead.moves[m].motions[k], &w = whole.moves[m].motions[k];
        EXPECT_EQ(a.joint_length, w.joint_length);
        EXPECT_EQ(a.tool_length, w.tool_length);
        EXPECT_EQ(a.min_clearance, w.min_clearance);
      }
    // Most of the checking was done on the runs, and less of it in all.
    EXPECT_LT(ahead.recheck_bounds, whole.recheck_bounds);
  }
}

// A path round the wall, blended far wider than the room the wall leaves (max_deviation 1.5 rad), in one run from rest
// to rest: its arcs clip the wall, its polyline does not.
std::vector<PathSegment> clippingRun(const std::shared_ptr<const CollisionChecker>& checker) {
  const PlanResult path = testing_support::roundTheWall(checker);
  EXPECT_TRUE(path.solved()) << path.message;
  EXPECT_GE(path.waypoints.size(), 3u) << "a path round the wall has corners";
  return polylineSegments(path.waypoints);
}

// What the repair tests share: the bare seed scene, the Puma's limits, blends up to 1.5 rad, the re-check.
struct ClippingScene {
  std::shared_ptr<const CollisionChecker> checker =
      std::make_shared<const CollisionChecker>(test::seedSceneChecker(0.0, false));
  KinematicLimits limits = pumaLimits();
  TimingOptions timing = test::blendedTiming(1.5);
  RecheckOptions recheck = recheckOptions();
};

TEST(SpanTimings, RetimeRunTimesARunAsAFreshPrepareDoes) {
  const auto checker = std::make_shared<const CollisionChecker>(test::seedSceneChecker(0.0, false));
  const KinematicLimits limits = pumaLimits();
  const TimingOptions timing = test::blendedTiming(1.5);
  std::vector<PathSegment> segments = clippingRun(checker);
  ASSERT_GE(segments.size(), 2u);
  SpanTimings kept;
  ASSERT_EQ(kept.prepare(segments, 0, limits, timing), segments.size());
  const Trajectory before = kept.runTrajectory(0, timing.dt);
  segments[0].blend_deviation = 0.01;
  kept.retimeRun(segments, 0, limits, timing);
  SpanTimings fresh;
  fresh.prepare(segments, 0, limits, timing);
  const Trajectory got = kept.runTrajectory(0, timing.dt), want = fresh.runTrajectory(0, timing.dt);
  EXPECT_NE(got.duration(), before.duration()) << "the corner's change must show, or the test proves nothing";
  ASSERT_EQ(got.points.size(), want.points.size());
  for (std::size_t i = 0; i < got.points.size(); ++i) ASSERT_EQ(got.points[i].q, want.points[i].q) << i;
  EXPECT_THROW(kept.retimeRun(segments, 1, limits, timing), InputError) << "no run starts at segment 1";
}

// The repair made on a run as it is timed (RunRecheck::Repair, ahead) rounds the same corners as the repair of the
// whole timed trajectory (timeWithBlendRepair), into the same trajectory.
TEST(RunRecheck, RepairsARunsBlendsAsTheWholeTrajectorysRepairDoes) {
  const ClippingScene s;
  std::vector<PathSegment> whole_segments = clippingRun(s.checker);
  const BlendRepair whole = timeWithBlendRepair(whole_segments, s.limits, s.timing, [&](const Trajectory& t, const std::vector<int>&) {
    const RecheckResult r = recheckTrajectory(*s.checker, t, 0.0, t.duration(), s.recheck);
    return r.valid ? std::vector<double>{} : std::vector<double>{r.t};
  });
  ASSERT_GT(whole.reduced, 0) << "the blends do not reach the wall: the test proves nothing";
  ASSERT_TRUE(whole.collisions.empty());

  std::vector<PathSegment> segments = clippingRun(s.checker);
  RunRecheck runs(s.recheck, s.timing.dt);
  runs.add(segments.size(), s.checker);
  SpanTimings timings;
  RunRecheck::Repair repair{segments, s.limits, s.timing};
  runs.check(timings, timings.prepare(segments, 0, s.limits, s.timing), repair);
  EXPECT_EQ(repair.reduced, whole.reduced);
  ASSERT_EQ(segments.size(), whole_segments.size());
  for (std::size_t k = 0; k < segments.size(); ++k)
    EXPECT_EQ(segments[k].blend_deviation, whole_segments[k].blend_deviation) << "segment " << k;
  ASSERT_TRUE(runs.results()[0].has_value());
  EXPECT_TRUE(runs.results()[0]->valid);
  // The repaired run is the one kept: the timing that follows takes it as it is.
  const Trajectory taken = timeParameterize(segments, s.limits, s.timing, timings);
  EXPECT_EQ(timings.reused(), 1);
  ASSERT_EQ(taken.points.size(), whole.trajectory.points.size());
  for (std::size_t i = 0; i < taken.points.size(); ++i) ASSERT_EQ(taken.points[i].q, whole.trajectory.points[i].q) << i;
}

TEST(Concurrency, BackgroundTimingRepairsEachRunAsRunRecheckDoes) {
  const ClippingScene s;
  std::vector<PathSegment> segments = clippingRun(s.checker);
  RunRecheck here(s.recheck, s.timing.dt);
  here.add(segments.size(), s.checker, measureSpec(s.checker));
  SpanTimings timings;
  RunRecheck::Repair repair{segments, s.limits, s.timing};
  here.check(timings, timings.prepare(segments, 0, s.limits, s.timing), repair);
  ASSERT_GT(repair.reduced, 0) << "the blends do not reach the wall: the test proves nothing";
  for (int repeat = 0; repeat < 5; ++repeat) {
    BackgroundTiming background(s.limits, s.timing, s.recheck, /*repair_blends=*/true);
    background.add(clippingRun(s.checker), s.checker, measureSpec(s.checker));
    ASSERT_NE(background.finish(), nullptr);
    EXPECT_EQ(background.blendsReduced(), repair.reduced);
    const std::vector<double> deviations = background.deviations();
    ASSERT_EQ(deviations.size(), segments.size());
    for (std::size_t k = 0; k < segments.size(); ++k) EXPECT_EQ(deviations[k], segments[k].blend_deviation) << k;
    ASSERT_EQ(background.checks().size(), 1u);
    expectSameResult(background.checks()[0], here.results()[0]);
    expectSameMeasures(background.measures()[0], here.measures()[0]);
  }
  // Without repair_blends it leaves the corners as given.
  BackgroundTiming plain(s.limits, s.timing, s.recheck);
  const std::vector<PathSegment> given = clippingRun(s.checker);
  plain.add(given, s.checker);
  ASSERT_NE(plain.finish(), nullptr);
  EXPECT_EQ(plain.blendsReduced(), 0);
  const std::vector<double> kept = plain.deviations();
  ASSERT_EQ(kept.size(), given.size());
  for (std::size_t k = 0; k < given.size(); ++k) EXPECT_EQ(kept[k], given[k].blend_deviation) << k;
  EXPECT_FALSE(plain.checks()[0]->valid) << "unrepaired, the blends clip the wall";
}

}  // namespace
}  // namespace puma_blocks
