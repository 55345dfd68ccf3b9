// solveTask end to end on the seed's three scenes with RRTConnect: the tower is built, the move count is the
// blocks world's lower bound, the trajectory respects the joint limits (independent finite-difference check),
// attach/detach events pair up, and the same seed gives the same trajectory.

#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/common/data_paths.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/io/solution_writer.h"
#include "puma_blocks/scenario/scenario.h"
#include "puma_blocks/task/task_solver.h"
#include "puma_blocks/trajectory/limit_check.h"
#include "test_task_support.h"

namespace puma_blocks {
namespace {

using test::expectTowerBuilt;
using test::expectTrajectorySound;
using test::Fixture;
using test::load;

class SeedScenes : public ::testing::TestWithParam<const char*> {};

TEST_P(SeedScenes, RrtConnectBuildsTheTowerInTheFewestMoves) {
  const Fixture f = load(GetParam());
  const TaskResult r = solveTask(f.robot, f.scenario, f.matrix, f.options);
  ASSERT_TRUE(r.solved) << r.failure;
  EXPECT_EQ(static_cast<int>(r.moves.size()), r.lower_bound);
  EXPECT_GT(r.checked_states, 0u);
  expectTowerBuilt(f, r);
  expectTrajectorySound(f, r);
}

INSTANTIATE_TEST_SUITE_P(Seed, SeedScenes,
                         ::testing::Values("seed-3-scattered", "seed-4-one-stack", "seed-5-two-stacks"));

TEST(TaskSolver, SameSeedGivesTheSameTrajectory) {
  const Fixture f = load("seed-5-two-stacks", "rrtconnect", 7);
  const TaskResult a = solveTask(f.robot, f.scenario, f.matrix, f.options);
  const TaskResult b = solveTask(f.robot, f.scenario, f.matrix, f.options);
  ASSERT_TRUE(a.solved) << a.failure;
  EXPECT_EQ(trajectoryCsv(a), trajectoryCsv(b));
}

// The files written from a solve carry its trajectory exactly: solution.json's points (written as text, not
// through nlohmann::json) read back to the same doubles, and trajectory.csv is what printf's "%.6f" and "%.12f"
// give (it is written with std::to_chars), with the velocities and accelerations after the positions.
TEST(TaskSolver, TheSphereCheckerGivesTheSameTrajectoryAsFclAlone) {
  // The spheres answer "free" only where FCL would, and FCL confirms what they call colliding: every answer the
  // planners get is FCL's, so the same seed must give the same trajectory, byte for byte, on every seed scene.
  for (const char* scene : {"seed-3-scattered", "seed-4-one-stack", "seed-5-two-stacks"}) {
    Fixture f = load(scene, "rrtconnect", 3);
    const TaskResult fcl = solveTask(f.robot, f.scenario, f.matrix, f.options);
    f.options.plan.checker = StateChecker::Spheres;
    const TaskResult spheres = solveTask(f.robot, f.scenario, f.matrix, f.options);
    ASSERT_TRUE(spheres.solved) << scene << ": " << spheres.failure;
    EXPECT_EQ(trajectoryCsv(fcl), trajectoryCsv(spheres)) << scene;
  }
}

TEST(TaskSolver, TheSolutionFilesCarryTheTrajectoryExactly) {
  const Fixture f = load("seed-3-scattered");
  const TaskResult r = solveTask(f.robot, f.scenario, f.matrix, f.options);
  ASSERT_TRUE(r.solved) << r.failure;
  const nlohmann::json j = nlohmann::json::parse(solutionJson(*f.robot, f.scenario, f.options, r));
  EXPECT_EQ(j.at("status"), "solved");
  EXPECT_EQ(j.at("timing").at("total_s").get<double>(), r.timing.total_s);
  const nlohmann::json& points = j.at("trajectory").at("points");
  ASSERT_EQ(points.size(), r.trajectory.points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_EQ(points[i].at("t").get<double>(), r.trajectory.points[i].t) << "point " << i;
    for (std::size_t k = 0; k < kDof; ++k) {
      ASSERT_EQ(points[i].at("q").at(k).get<double>(), r.trajectory.points[i].q[k]) << "point " << i;
      ASSERT_EQ(points[i].at("qd").at(k).get<double>(), r.trajectory.points[i].qd[k]) << "point " << i;
      ASSERT_EQ(points[i].at("qdd").at(k).get<double>(), r.trajectory.points[i].qdd[k]) << "point " << i;
    }
  }
  std::istringstream csv(trajectoryCsv(r));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t,q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6,qdd1,qdd2,qdd3,qdd4,qdd5,qdd6");
  for (const TrajectoryPoint& p : r.trajectory.points) {
    ASSERT_TRUE(std::getline(csv, line));
    char number[64];
    std::snprintf(number, sizeof number, "%.6f", p.t);
    std::string expected = number;
    for (const JointVector* v : {&p.q, &p.qd, &p.qdd})
      for (double x : *v) {
        // A value that prints as zero is written without a sign.
        std::snprintf(number, sizeof number, ",%.12f", std::abs(x) < 5e-13 ? 0.0 : x);
        expected += number;
      }
    ASSERT_EQ(line, expected);
  }
  EXPECT_FALSE(std::getline(csv, line));
}

TEST(TaskSolver, SeedAndTableStrategiesAlsoBuildTheTower) {
  for (const char* strategy : {"seed", "table"}) {
    Fixture f = load("seed-5-two-stacks");
    f.options.strategy = strategy;
    const TaskResult r = solveTask(f.robot, f.scenario, f.matrix, f.options);
    ASSERT_TRUE(r.solved) << strategy << ": " << r.failure;
    expectTowerBuilt(f, r);
    EXPECT_GE(static_cast<int>(r.moves.size()), r.lower_bound) << strategy;
  }
}

TEST(TaskSolver, ASpotTheArmCannotPlaceAtMakesTheNextTrySomewhereElse) {
  // Ten blocks in two columns, each set on its own spot (the table strategy): for a3, the spots nearest the
  // column leave no collision-free placement (the column's neighbour, the arm's reach). The grid's neighbours of
  // such a spot fail alike, so the candidates tried are spread a block's width apart; nearest-first without the
  // spreading failed here (move 3: "no collision-free top-down placement of 'a3'").
  std::string yaml =
      "name: ten-in-two-columns\n"
      "robot: {urdf: puma560/puma560.urdf, base: [0.0, 0.0, 0.471], start_deg: [0, 90, -90, 0, 0, 0]}\n"
      "table: {center: [0.0, 0.7, -0.01], size: [1.0, 0.4, 0.02]}\n"
      "obstacles:\n  - {name: wall, box: {center: [0.0, 0.7, 0.6], size: [0.02, 0.4, 1.2]}}\n"
      "blocks:\n  radius: 0.03\n  height: 0.06\n  items:\n";
  std::string tower;
  for (const char* column : {"a", "b"})
    for (int i = 0; i < 5; ++i)
      yaml += std::string("    - {name: ") + column + std::to_string(i + 1) + ", position: [" +
              (column[0] == 'a' ? "0.25" : "0.15") + ", 0.6, " + std::to_string(0.03 + 0.06 * i) + "]}\n";
  for (int i = 0; i < 5; ++i) tower += (i ? ", a" : "a") + std::to_string(i + 1) + ", b" + std::to_string(i + 1);
  yaml += "goal: {tower: [" + tower + "], at: [-0.25, 0.62]}\n";
  Fixture f = load("seed-5-two-stacks");
  f.scenario = parseScenario(yaml, "ten-in-two-columns", dataPath(""));
  f.options.strategy = "table";
  const TaskResult r = solveTask(f.robot, f.scenario, f.matrix, f.options);
  ASSERT_TRUE(r.solved) << r.failure;
  expectTowerBuilt(f, r);
  EXPECT_EQ(static_cast<int>(r.moves.size()), r.lower_bound);
}

TEST(TaskSolver, TheSeedRuleTakesTheSeedApproachOnTheSeedTableAndSaysWhy) {
  // The seed's table, 1.0 x 0.4 m, scanned in 2 cm cells: 51 x 20 (the far row edge falls just outside in floating
  // point, and inside the edge margin anyway) = 1020 > 5^2, so the report's first approach.
  Fixture f = load("seed-5-two-stacks");
  f.options.strategy = "seed";
  const TaskResult seed = solveTask(f.robot, f.scenario, f.matrix, f.options);
  f.options.strategy = "seed-rule";
  const TaskResult rule = solveTask(f.robot, f.scenario, f.matrix, f.options);
  ASSERT_TRUE(rule.solved) << rule.failure;
  expectTowerBuilt(f, rule);
  EXPECT_NE(rule.strategy_rule.find("25 < L x B = 51 x 20 = 1020"), std::string::npos) << rule.strategy_rule;
  EXPECT_NE(rule.strategy_rule.find("first approach"), std::string::npos) << rule.strategy_rule;
  ASSERT_EQ(rule.moves.size(), seed.moves.size());
  for (std::size_t i = 0; i < rule.moves.size(); ++i) {
    EXPECT_EQ(rule.moves[i].block, seed.moves[i].block) << "move " << i + 1;
    EXPECT_TRUE(rule.moves[i].to.isApprox(seed.moves[i].to)) << "move " << i + 1;
  }
  EXPECT_TRUE(seed.strategy_rule.empty());
}

TEST(TaskSolver, APlanningFailureIsReportedWithTheMoveAndReason) {
  Fixture f = load("seed-5-two-stacks");
  f.options.plan.time_limit = 1e-6;  // no planner finds the way round the wall in a microsecond
  const TaskResult r = solveTask(f.robot, f.scenario, f.matrix, f.options);
  EXPECT_FALSE(r.solved);
  EXPECT_GE(r.failed_move, 0);
  EXPECT_NE(r.failure.find("move"), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("rrtconnect"), std::string::npos) << r.failure;
}

TEST(TaskSolver, AScenarioWithoutAGoalIsBadInput) {
  Fixture f = load("seed-3-scattered");
  f.scenario.goal.reset();
  EXPECT_THROW(solveTask(f.robot, f.scenario, f.matrix, f.options), InputError);
}

}  // namespace
}  // namespace puma_blocks
