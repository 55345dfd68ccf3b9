// The arms of the picks and places: an arm asked for is the arm used, and the arm search (changing one at a time,
// keeping what shortens the motion) shortens the motion beside the wall, stays sound, is written out, and gives
// the same trajectory with any number of threads.

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "puma_blocks/io/solution_writer.h"
#include "puma_blocks/model/inverse_kinematics.h"
#include "test_task_support.h"
#include "trajectory_test_support.h"

namespace puma_blocks {
namespace {

using test::Fixture;
using test::load;

TEST(MoveArms, AnArmAskedForIsTheArmUsedWhereItHasAFreeGrasp) {
  Fixture f = load("seed-4-one-stack");
  const TaskResult nearest = solveTask(f.robot, f.scenario, f.matrix, f.options);
  ASSERT_TRUE(nearest.solved) << nearest.failure;
  const MoveArms first = nearest.moves.front().arms;
  ASSERT_GE(first.pick, 0);
  ASSERT_GE(first.place, 0);
  // Every other arm at the first pick: the ones with a free grasp are used, the others fall back to the nearest.
  int used = 0;
  for (int arm = 0; arm < 4; ++arm) {
    if (arm == first.pick) continue;
    f.options.arms = {MoveArms{arm, -1}};
    const TaskResult r = solveTask(f.robot, f.scenario, f.matrix, f.options);
    ASSERT_TRUE(r.solved) << armName(arm) << ": " << r.failure;
    EXPECT_TRUE(r.moves.front().arms.pick == arm || r.moves.front().arms.pick == first.pick) << armName(arm);
    used += r.moves.front().arms.pick == arm;
    test::expectTrajectorySound(f, r);
  }
  EXPECT_GE(used, 1) << "a block on the open table has a grasp of more than one arm";
}

// Beside the wall the nearest grasps' arm is not the fastest on several moves (measured on seed 1: 67.6 s -> 62.9 s
// with 40 solves, 2 changes, -6.9 %; 62.4 s with 80). Each transfer is planned once (no fallback attempts): the
// search alone is what this measures, and with 80 solves and four planner runs on the tries' planner transfers
// the test ran past its 240 s under ASan and UBSan.
TEST(ArmSearch, ShortensTheMotionBesideTheWallAndStaysSound) {
  Fixture f = load("near-wall");
  f.options.fallback_attempts = 1;
  const TaskResult plain = solveTask(f.robot, f.scenario, f.matrix, f.options);
  ASSERT_TRUE(plain.solved) << plain.failure;
  EXPECT_EQ(plain.arm_search.solves, 0);
  f.options.arm_search = 40;
  std::vector<std::string> changes;  // the progress lines of the changes kept
  f.options.progress = [&changes](const std::string& line) {
    if (line.rfind("arm search: move ", 0) == 0) changes.push_back(line);
  };
  const TaskResult r = solveTask(f.robot, f.scenario, f.matrix, f.options);
  ASSERT_TRUE(r.solved) << r.failure;
  EXPECT_EQ(static_cast<int>(changes.size()), r.arm_search.changes);
  test::expectTrajectorySound(f, r);
  EXPECT_EQ(r.moves.size(), plain.moves.size());
  EXPECT_LE(r.arm_search.solves, 40);
  EXPECT_GE(r.arm_search.changes, 1);
  EXPECT_DOUBLE_EQ(r.arm_search.initial_duration_s, plain.duration_s);
  EXPECT_LT(r.duration_s, 0.95 * plain.duration_s);
  EXPECT_NEAR(r.trajectory.duration(), r.duration_s, 1e-9);

  const nlohmann::json j = nlohmann::json::parse(solutionJson(*f.robot, f.scenario, f.options, r));
  EXPECT_EQ(j.at("arm_search").at("solves").get<int>(), r.arm_search.solves);
  EXPECT_EQ(j.at("arm_search").at("changes").get<int>(), r.arm_search.changes);
  EXPECT_DOUBLE_EQ(j.at("arm_search").at("initial_duration_s").get<double>(), plain.duration_s);
  for (std::size_t k = 0; k < r.moves.size(); ++k) {
    EXPECT_EQ(j.at("moves").at(k).at("arms").at("pick").get<std::string>(), armName(r.moves[k].arms.pick));
    EXPECT_EQ(j.at("moves").at(k).at("arms").at("place").get<std::string>(), armName(r.moves[k].arms.place));
  }
}

// Seed-4 with a 30-solve arm search, solved as `first` and then as `second` set its options.
std::pair<TaskResult, TaskResult> searchedTwice(Fixture& f, const std::function<void(TaskOptions&)>& first,
                                                const std::function<void(TaskOptions&)>& second) {
  f.options.arm_search = 30;
  first(f.options);
  TaskResult a = solveTask(f.robot, f.scenario, f.matrix, f.options);
  second(f.options);
  TaskResult b = solveTask(f.robot, f.scenario, f.matrix, f.options);
  EXPECT_TRUE(a.solved && b.solved) << a.failure << b.failure;
  return {std::move(a), std::move(b)};
}

TEST(ArmSearch, TheSameTrajectoryWithAnyNumberOfThreads) {
  Fixture f = load("seed-4-one-stack");
  const auto [one, two] =
      searchedTwice(f, [](TaskOptions& o) { o.threads = 1; }, [](TaskOptions& o) { o.threads = 2; });
  ASSERT_TRUE(one.solved && two.solved);
  EXPECT_EQ(one.arm_search.solves, two.arm_search.solves);
  EXPECT_GE(one.arm_search.changes, 1) << "measured: 2 changes, 43.5 s -> 40.9 s";
  EXPECT_EQ(one.arm_search.changes, two.arm_search.changes);
  test::expectSameTiming(two.trajectory, one.trajectory);
}

// With the polish, the search compares its tries unpolished and the arms it keeps are solved again polished: the
// same arms and changes as the search alone, the trajectory of a solve with those arms and the polish, and shorter.
TEST(ArmSearch, WithThePolishTheArmsKeptArePolished) {
  Fixture f = load("seed-4-one-stack");
  const auto [searched, polished] = searchedTwice(f, [](TaskOptions&) {}, [](TaskOptions& o) { o.polish = 200; });
  ASSERT_TRUE(searched.solved && polished.solved);
  EXPECT_EQ(polished.arm_search.solves, searched.arm_search.solves);
  EXPECT_EQ(polished.arm_search.changes, searched.arm_search.changes);
  EXPECT_DOUBLE_EQ(polished.arm_search.initial_duration_s, searched.arm_search.initial_duration_s);
  ASSERT_EQ(polished.moves.size(), searched.moves.size());
  for (std::size_t k = 0; k < searched.moves.size(); ++k) {
    EXPECT_EQ(polished.moves[k].arms.pick, searched.moves[k].arms.pick) << "move " << k + 1;
    EXPECT_EQ(polished.moves[k].arms.place, searched.moves[k].arms.place) << "move " << k + 1;
  }
  EXPECT_GT(polished.polish.changed, 0);
  EXPECT_LT(polished.duration_s, searched.duration_s - 0.5);
  test::expectTrajectorySound(f, polished);

  Fixture direct = load("seed-4-one-stack");
  direct.options.polish = 200;
  for (const MoveRecord& m : searched.moves) direct.options.arms.push_back(m.arms);
  const TaskResult same = solveTask(direct.robot, direct.scenario, direct.matrix, direct.options);
  ASSERT_TRUE(same.solved) << same.failure;
  test::expectSameTiming(polished.trajectory, same.trajectory);
}

TEST(ArmSearch, NoneWithoutABudget) {
  Fixture f = load("seed-3-scattered");
  const TaskResult r = solveTask(f.robot, f.scenario, f.matrix, f.options);
  ASSERT_TRUE(r.solved) << r.failure;
  EXPECT_EQ(r.arm_search.solves, 0);
  const nlohmann::json j = nlohmann::json::parse(solutionJson(*f.robot, f.scenario, f.options, r));
  EXPECT_FALSE(j.contains("arm_search"));
  EXPECT_TRUE(j.at("moves").at(0).contains("arms"));
}

}  // namespace
}  // namespace puma_blocks
