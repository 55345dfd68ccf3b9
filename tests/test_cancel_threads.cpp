// Planning from several threads at once (the threaded benchmark path), a cancellation from another thread, and a
// solve whose final re-check and clearances run on several threads.
// scripts/sanitize runs this file under ThreadSanitizer (suite "Concurrency").

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "puma_blocks/common/cancellation.h"
#include "puma_blocks/planning/motion_planner.h"
#include "test_collision_support.h"
#include "test_task_support.h"

namespace {

using namespace puma_blocks;
using puma_blocks::test::degrees;

std::shared_ptr<const CollisionChecker> seedChecker() {
  static const Scenario scene = test::seedFiveBlockScene();
  return std::make_shared<const CollisionChecker>(test::puma(), scene, WorldState::initial(scene),
                                                  test::shippedMatrix());
}

// Upright arm to a pose reaching over the table on the far side of the wall.
const JointVector kFrom = degrees(0, 90, -90, 0, 0, 0);
const JointVector kTo = degrees(-60, 30, -60, 0, 45, 0);

TEST(Concurrency, ParallelPlansOnOneCheckerMatchTheSerialPlan) {
  clearCancel();
  const auto checker = seedChecker();
  PlanOptions options;
  options.seed = 7;
  const PlanResult serial = planMotion(checker, kFrom, kTo, options);
  ASSERT_TRUE(serial.solved()) << serial.message;

  constexpr int kThreads = 3;
  std::vector<PlanResult> got(kThreads);
  std::vector<std::thread> pool;
  for (int t = 0; t < kThreads; ++t)
    pool.emplace_back([&, t] { got[static_cast<std::size_t>(t)] = planMotion(checker, kFrom, kTo, options); });
  for (std::thread& th : pool) th.join();
  for (int t = 0; t < kThreads; ++t) {
    const PlanResult& r = got[static_cast<std::size_t>(t)];
    ASSERT_TRUE(r.solved()) << "thread " << t << ": " << r.message;
    EXPECT_EQ(r.waypoints, serial.waypoints) << "thread " << t;
  }
}

TEST(Concurrency, CancelFromAnotherThreadStopsEveryPlanner) {
  clearCancel();
  const auto checker = seedChecker();
  PlanOptions options;
  options.planner = "rrtstar";  // uses its whole time budget unless stopped
  options.time_limit = 60.0;
  constexpr int kThreads = 2;
  std::vector<PlanResult> got(kThreads);
  std::atomic<int> started{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < kThreads; ++t)
    pool.emplace_back([&, t] {
      ++started;
      got[static_cast<std::size_t>(t)] = planMotion(checker, kFrom, kTo, options);
    });
  while (started.load() < kThreads) std::this_thread::yield();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  requestCancel();
  for (std::thread& th : pool) th.join();
  for (const PlanResult& r : got) {
    EXPECT_EQ(r.status, PlanResult::Status::Failed);
    EXPECT_EQ(r.message, "interrupted");
    // Stopped long before the 60 s budget (a hang guard with a wide margin, not a speed check).
    EXPECT_LT(r.planning_time, 30.0);
  }
  // A new plan after the request is refused at once until the flag is cleared.
  EXPECT_EQ(planMotion(checker, kFrom, kTo, options).message, "interrupted");
  clearCancel();
}

// The re-check and the clearance measurements take a motion a thread: the same trajectory and records as one
// thread, blended or stopping at every waypoint (tool lines are then timed along their inverse kinematics, which
// the threads evaluate side by side).
class ThreadedRecheck : public ::testing::TestWithParam<bool> {};

TEST_P(ThreadedRecheck, GivesTheSerialSolve) {
  clearCancel();
  test::Fixture f = test::load("seed-3-scattered");
  f.options.timing.blend = GetParam();
  f.options.threads = 1;
  const TaskResult serial = solveTask(f.robot, f.scenario, f.matrix, f.options);
  ASSERT_TRUE(serial.solved) << serial.failure;
  f.options.threads = 3;
  const TaskResult threaded = solveTask(f.robot, f.scenario, f.matrix, f.options);
  ASSERT_TRUE(threaded.solved) << threaded.failure;
  ASSERT_EQ(threaded.trajectory.points.size(), serial.trajectory.points.size());
  for (std::size_t i = 0; i < serial.trajectory.points.size(); ++i)
    ASSERT_EQ(threaded.trajectory.points[i].q, serial.trajectory.points[i].q) << "sample " << i;
  EXPECT_EQ(threaded.checked_states, serial.checked_states);
  EXPECT_EQ(threaded.recheck_bounds, serial.recheck_bounds);
  EXPECT_EQ(threaded.min_clearance, serial.min_clearance);
  ASSERT_EQ(threaded.moves.size(), serial.moves.size());
  for (std::size_t m = 0; m < serial.moves.size(); ++m)
    for (std::size_t k = 0; k < serial.moves[m].motions.size(); ++k) {
      EXPECT_EQ(threaded.moves[m].motions[k].min_clearance, serial.moves[m].motions[k].min_clearance);
      EXPECT_EQ(threaded.moves[m].motions[k].joint_length, serial.moves[m].motions[k].joint_length);
    }
}

INSTANTIATE_TEST_SUITE_P(Concurrency, ThreadedRecheck, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& info) { return info.param ? "Blended" : "Stopping"; });

}  // namespace
