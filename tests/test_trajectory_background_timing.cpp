// Runs timed ahead, motion by motion (SpanTimings::prepare, BackgroundTiming): the timing that follows takes
// every complete run from them and is the one timing everything afresh gives, to the bit.

#include <vector>

#include <gtest/gtest.h>

#include "puma_blocks/common/input_error.h"
#include "puma_blocks/task/background_timing.h"
#include "puma_blocks/trajectory/time_parameterization.h"
#include "trajectory_test_support.h"

namespace puma_blocks {
namespace {

using test::expectSameTiming;
using test::pumaLimits;

// Three motions as a task hands them over: a blended run to a rest, a run split over two motions, a function
// segment between them.
std::vector<std::vector<PathSegment>> threeMotions() {
  const JointVector a{0, 0, 0, 0, 0, 0}, b{0.2, 0.4, -0.4, 0, 0.3, 0}, c{0.3, 0.8, -0.9, 0.0, 0.6, 0.0};
  std::vector<PathSegment> first = polylineSegments({a, b, c});
  first.back().rest_at_end = true;
  std::vector<PathSegment> second = {functionSegment([c](double s) {
    JointVector q = c;
    q[1] += 0.1 * s;
    return q;
  })};
  JointVector d = c;
  d[1] += 0.1;
  std::vector<PathSegment> third = polylineSegments({d, {-0.4, 0.6, -0.5, 0.2, 0.2, 0.5}});
  third.back().rest_at_end = false;  // the run goes on in the next motion
  const std::vector<PathSegment> fourth =
      polylineSegments({{-0.4, 0.6, -0.5, 0.2, 0.2, 0.5}, {-0.6, 0.2, -0.2, 0.4, 0.1, 0.9}, a});
  return {first, second, third, fourth};
}

TimingOptions blended() { return test::blendedTiming(0.2); }

TEST(TimeParameterize, RunsPreparedMotionByMotionGiveTheFreshTimingToTheBit) {
  const KinematicLimits limits = pumaLimits();
  const TimingOptions options = blended();
  std::vector<PathSegment> all;
  SpanTimings ahead;
  std::size_t from = 0;
  std::vector<std::size_t> froms;
  for (const std::vector<PathSegment>& motion : threeMotions()) {
    all.insert(all.end(), motion.begin(), motion.end());
    from = ahead.prepare(all, from, limits, options);
    froms.push_back(from);
  }
  // After the first motion its run is complete; the function segment is passed over; the third motion's run
  // waits for the fourth, which ends the segments at a rest.
  EXPECT_EQ(froms[0], 2u);
  EXPECT_EQ(froms[1], 3u);
  EXPECT_EQ(froms[2], 3u);
  EXPECT_EQ(froms[3], all.size());
  const Trajectory got = timeParameterize(all, limits, options, ahead);
  EXPECT_EQ(ahead.timed(), 0);  // both polyline runs were ready
  EXPECT_EQ(ahead.reused(), 2);
  expectSameTiming(got, timeParameterize(all, limits, options));
}

TEST(TimeParameterize, RunsPreparedForOtherSegmentsAreTimedAgain) {
  const KinematicLimits limits = pumaLimits();
  const TimingOptions options = blended();
  std::vector<PathSegment> all;
  for (const std::vector<PathSegment>& motion : threeMotions()) all.insert(all.end(), motion.begin(), motion.end());
  SpanTimings ahead;
  EXPECT_EQ(ahead.prepare(all, 0, limits, options), all.size());
  all[0].blend_deviation = 0.05;  // the first run's corner, rounded less after it was prepared
  const Trajectory got = timeParameterize(all, limits, options, ahead);
  EXPECT_EQ(ahead.timed(), 1);
  EXPECT_EQ(ahead.reused(), 1);
  expectSameTiming(got, timeParameterize(all, limits, options));
}

TEST(Concurrency, BackgroundTimingTimesEveryCompleteRunAsTimeParameterizeWould) {
  const KinematicLimits limits = pumaLimits();
  const TimingOptions options = blended();
  for (int repeat = 0; repeat < 20; ++repeat) {
    BackgroundTiming background(limits, options);
    std::vector<PathSegment> all;
    for (const std::vector<PathSegment>& motion : threeMotions()) {
      background.add(motion);
      all.insert(all.end(), motion.begin(), motion.end());
    }
    const std::unique_ptr<SpanTimings> ahead = background.finish();
    ASSERT_NE(ahead, nullptr);
    EXPECT_EQ(background.finish(), nullptr);
    const Trajectory got = timeParameterize(all, limits, options, *ahead);
    EXPECT_EQ(ahead->timed(), 0);
    expectSameTiming(got, timeParameterize(all, limits, options));
  }
}

TEST(Concurrency, BackgroundTimingLeavesSegmentsThatDoNotMeetToTheCaller) {
  const KinematicLimits limits = pumaLimits();
  const TimingOptions options = blended();
  BackgroundTiming background(limits, options);
  std::vector<PathSegment> broken = polylineSegments({{0, 0, 0, 0, 0, 0}, {0.2, 0, 0, 0, 0, 0}});
  const std::vector<PathSegment> apart = polylineSegments({{0.5, 0, 0, 0, 0, 0}, {0.7, 0, 0, 0, 0, 0}});
  broken.back().rest_at_end = false;
  broken.insert(broken.end(), apart.begin(), apart.end());
  background.add(broken);
  const std::unique_ptr<SpanTimings> ahead = background.finish();
  ASSERT_NE(ahead, nullptr);
  EXPECT_THROW(timeParameterize(broken, limits, options, *ahead), InputError);
}

}  // namespace
}  // namespace puma_blocks
