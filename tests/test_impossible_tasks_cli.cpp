// Impossible and hard tasks through the real `puma-blocks` program: a block or a tower out of the arm's reach, a
// block walled in on every side and above, a start configuration in collision (solve and plan), and a plan whose
// goal is walled off in joint space. Each must end on its own within its time limit plus a margin, with exit 1
// naming the failing move and why (exit 2 for a start in collision: bad input, issue 3), never hang or crash.
//
// The hang guard: a run is killed after kTransfers(...) x --time-limit + kMargin. kMargin (10 s) covers process
// start, loading the URDF, scene and self-collision matrix, the grasp search and the final re-check, which take
// well under a second here; it is a bound against hangs, not a speed measurement (speed is in benchmarks/).

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "scratch_dir.h"

namespace {

namespace fs = std::filesystem;
using puma_blocks::testing_support::BoundedCliRun;
using puma_blocks::testing_support::readFile;
using puma_blocks::testing_support::runCli;
using puma_blocks::testing_support::runCliWithin;

constexpr double kTimeLimit = 0.5;  // s per transfer (--time-limit)
constexpr double kMargin = 10.0;    // s, see the top of the file

// solve tries at most TaskOptions::max_candidates (4) pick grasps, each with a transfer to it and up to 4
// transfers to a placement: 20 planner calls per move that reaches planning at all.
constexpr int kTransfersPerMove = 4 * (1 + 4);

std::chrono::milliseconds guard(int planner_calls) {
  return std::chrono::milliseconds(static_cast<long>((planner_calls * kTimeLimit + kMargin) * 1e3));
}

fs::path tempDir(const std::string& name) {
  static const puma_blocks::testing_support::ScratchDir scratch("impossible");
  return scratch.fresh(name, true);
}

std::string writeScenario(const fs::path& dir, const std::string& yaml) {
  const fs::path p = dir / "scenario.yaml";
  std::ofstream(p) << yaml;
  return p.string();
}

const std::string kBlocks = "blocks:\n  radius: 0.03\n  height: 0.06\n  items:\n";
// A table reaching 2 m out from the arm (y from 0.4 to 2.0): the arm reaches about 0.9 m.
const std::string kLongTable = "table: {center: [0.0, 1.2, -0.01], size: [1.0, 1.6, 0.02]}\n";
const std::string kSeedTable = "table: {center: [0.0, 0.7, -0.01], size: [1.0, 0.4, 0.02]}\n";

struct Expected {
  int failed_move;          // 0-based, as in solution.json's failure.move
  std::string move_text;    // e.g. "move 2 of 2 (far to tower)"
  std::string reason_text;  // part of the reason
};

// Runs `solve` with --out and checks the not-solved contract: exit 1 within the guard, the move and reason in
// the output and in solution.json (status failed), and no temporary file left beside the outputs.
void expectNotSolved(const std::string& scenario, const fs::path& dir, int planner_calls, const Expected& want) {
  const fs::path out = dir / "out";
  const BoundedCliRun r = runCliWithin({"solve", scenario, "--time-limit", std::to_string(kTimeLimit), "--quiet",
                                        "--out", out.string()},
                                       guard(planner_calls), "impossible_solve");
  ASSERT_TRUE(r.finished) << "solve still running after " << r.seconds << " s (killed)";
  ASSERT_FALSE(r.signalled) << "solve crashed: " << r.run.err;
  EXPECT_EQ(r.run.code, 1) << r.run.out << r.run.err;
  EXPECT_NE(r.run.out.find("FAILED"), std::string::npos) << r.run.out;
  EXPECT_NE(r.run.out.find(want.move_text), std::string::npos) << r.run.out;
  EXPECT_NE(r.run.out.find(want.reason_text), std::string::npos) << r.run.out;

  const auto j = nlohmann::json::parse(readFile((out / "solution.json").string()));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_EQ(j["failure"]["move"], want.failed_move);
  const std::string reason = j["failure"]["reason"];
  EXPECT_NE(reason.find(want.move_text), std::string::npos) << reason;
  EXPECT_NE(reason.find(want.reason_text), std::string::npos) << reason;
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_NE(entry.path().filename().string().rfind('.', 0), 0u) << "left behind: " << entry.path();
}

TEST(ImpossibleTasksCli, BlockOutOfReachFailsItsMoveAndKeepsTheMovesBefore) {
  const fs::path dir = tempDir("far_block");
  const std::string file = writeScenario(dir, "name: block-out-of-reach\n" + kLongTable + kBlocks +
                                                  "    - {name: near, position: [0.25, 0.6, 0.03]}\n"
                                                  "    - {name: far, position: [0.0, 1.8, 0.03]}\n"
                                                  "goal: {tower: [near, far], at: [-0.25, 0.62]}\n");
  // Move 1 (near) is planned; move 2 fails at its grasp, before any planner call.
  expectNotSolved(file, dir, kTransfersPerMove,
                  {1, "move 2 of 2 (far to tower)", "out of the arm's reach (no inverse-kinematics solution"});
  const auto j = nlohmann::json::parse(readFile((dir / "out" / "solution.json").string()));
  ASSERT_EQ(j["moves"].size(), 2u);
  EXPECT_FALSE(j["moves"][0]["motions"].empty());  // what was planned before the failure is kept
}

TEST(ImpossibleTasksCli, TowerDestinationOutOfReachFailsTheFirstPlace) {
  const fs::path dir = tempDir("far_tower");
  const std::string file = writeScenario(dir, "name: tower-out-of-reach\n" + kLongTable + kBlocks +
                                                  "    - {name: near, position: [0.25, 0.6, 0.03]}\n"
                                                  "goal: {tower: [near], at: [0.0, 1.8]}\n");
  expectNotSolved(file, dir, 0,
                  {0, "move 1 of 1 (near to tower)",
                   "no top-down placement of 'near' at (0.000, 1.800, 0.030): out of the arm's reach"});
}

TEST(ImpossibleTasksCli, BlockWalledInOnEverySideAndAboveHasNoGrasp) {
  const fs::path dir = tempDir("walled_in");
  // Four walls 1 cm from the block and a lid 4 cm above its top: no room for the fingers, and the straight line
  // down from the pre-grasp pose (tool 10 cm above the block's centre) passes through the lid.
  const std::string file = writeScenario(
      dir, "name: block-walled-in\n" + kSeedTable +
               "obstacles:\n"
               "  - {name: cage-west,  box: {center: [0.205, 0.6, 0.05], size: [0.01, 0.1, 0.1]}}\n"
               "  - {name: cage-east,  box: {center: [0.295, 0.6, 0.05], size: [0.01, 0.1, 0.1]}}\n"
               "  - {name: cage-south, box: {center: [0.25, 0.555, 0.05], size: [0.1, 0.01, 0.1]}}\n"
               "  - {name: cage-north, box: {center: [0.25, 0.645, 0.05], size: [0.1, 0.01, 0.1]}}\n"
               "  - {name: cage-lid,   box: {center: [0.25, 0.6, 0.105], size: [0.1, 0.1, 0.01]}}\n" +
               kBlocks + "    - {name: caged, position: [0.25, 0.6, 0.03]}\n"
               "goal: {tower: [caged], at: [-0.25, 0.62]}\n");
  expectNotSolved(file, dir, 0,
                  {0, "move 1 of 1 (caged to tower)",
                   "no collision-free top-down grasp of 'caged' at (0.250, 0.600, 0.030): every inverse-kinematics "
                   "solution collides (12 yaws x every IK branch tried); what they hit: cage-lid in "});
}

// The fingers in the shelf (`check` confirms: finger_left - shelf, finger_right - shelf), within the limits.
const std::string kStartInShelf = "90 -20 0 0 0 0";
std::string startInShelfScenario(const fs::path& dir) {
  return writeScenario(dir, "name: start-in-collision\nrobot: {start_deg: [90, -20, 0, 0, 0, 0]}\n" + kSeedTable +
                                "obstacles:\n  - {name: shelf, box: {center: [0.0, 0.7, 0.8], size: [1.0, 0.4, 0.02]}}\n" +
                                kBlocks + "    - {name: red, position: [0.25, 0.6, 0.03]}\n"
                                "goal: {tower: [red], at: [-0.25, 0.62]}\n");
}

TEST(ImpossibleTasksCli, SolveFromAStartInCollisionIsBadInputAndWritesNothing) {
  const fs::path dir = tempDir("start_solve");
  const std::string file = startInShelfScenario(dir);
  const fs::path out = dir / "new" / "out";  // neither folder exists: solve must not leave them behind
  const BoundedCliRun r = runCliWithin({"solve", file, "--time-limit", std::to_string(kTimeLimit), "--quiet", "--out",
                                        out.string(), "--html", (dir / "view.html").string()},
                                       guard(0), "impossible_start_solve");
  ASSERT_TRUE(r.finished) << "solve still running after " << r.seconds << " s (killed)";
  ASSERT_FALSE(r.signalled) << r.run.err;
  EXPECT_EQ(r.run.code, 2) << r.run.out << r.run.err;
  EXPECT_NE(r.run.err.find(file + ": robot.start: is in collision"), std::string::npos) << r.run.err;
  EXPECT_NE(r.run.err.find("shelf"), std::string::npos) << r.run.err;
  EXPECT_FALSE(fs::exists(dir / "new")) << "output folder left behind";
  EXPECT_FALSE(fs::exists(dir / "view.html"));
}

TEST(ImpossibleTasksCli, PlanFromAStartInCollisionIsBadInput) {
  const fs::path dir = tempDir("start_plan");
  const std::string file = startInShelfScenario(dir);
  const BoundedCliRun r = runCliWithin({"plan", file, "--deg", "--from", "90", "-20", "0", "0", "0", "0", "--to", "0",
                                        "90", "-90", "0", "0", "0", "--time-limit", std::to_string(kTimeLimit)},
                                       guard(0), "impossible_start_plan");
  ASSERT_TRUE(r.finished) << "plan still running after " << r.seconds << " s (killed)";
  ASSERT_FALSE(r.signalled) << r.run.err;
  EXPECT_EQ(r.run.code, 2) << r.run.out << r.run.err;
  EXPECT_NE(r.run.err.find("start configuration in collision: finger_left-shelf"), std::string::npos) << r.run.err;
  EXPECT_TRUE(r.run.out.empty()) << r.run.out;
  // The premise, by the independent `check` command: the start collides, the goal does not.
  EXPECT_EQ(runCli("check '" + file + "' " + kStartInShelf + " --deg", "impossible_check").code, 1);
  EXPECT_EQ(runCli("check '" + file + "' 0 90 -90 0 0 0 --deg", "impossible_check").code, 0);
}

// A box beside the shoulder, where link2's shoulder cylinder (on joint 2's axis, so placed by joint 1 alone)
// sweeps at q1 = 0. Joint 1 is limited to +-160 deg, so every path from q1 = -90 to q1 = +90 deg passes q1 = 0,
// where link2 is in the box whatever the other joints do: the goal is free but unreachable.
TEST(ImpossibleTasksCli, PlanToAGoalWalledOffInJointSpaceStopsAtItsTimeLimit) {
  const fs::path dir = tempDir("walled_goal");
  const std::string file = writeScenario(
      dir, "name: shoulder-post\n" + kSeedTable +
               "obstacles:\n  - {name: post, box: {center: [0.0, -0.2, 0.371], size: [0.06, 0.06, 0.06]}}\n" +
               kBlocks + "    - {name: red, position: [0.25, 0.6, 0.03]}\n");
  // The premise: start and goal are free; at q1 = 0 link2 hits the post (other joints as at the ends, and bent).
  EXPECT_EQ(runCli("check '" + file + "' -90 90 -90 0 0 0 --deg", "impossible_check").code, 0);
  EXPECT_EQ(runCli("check '" + file + "' 90 90 -90 0 0 0 --deg", "impossible_check").code, 0);
  for (const char* q : {"0 90 -90 0 0 0", "0 45 -30 90 60 0", "0 170 -200 0 0 0"}) {
    const auto c = runCli("check '" + file + "' " + q + " --deg", "impossible_check");
    EXPECT_NE(c.out.find("link2 - post"), std::string::npos) << q << ": " << c.out;
  }
  const BoundedCliRun r = runCliWithin({"plan", file, "--deg", "--from", "-90", "90", "-90", "0", "0", "0", "--to",
                                        "90", "90", "-90", "0", "0", "0", "--time-limit", std::to_string(kTimeLimit),
                                        "--json"},
                                       guard(1), "impossible_walled_goal");
  ASSERT_TRUE(r.finished) << "plan still running after " << r.seconds << " s (killed)";
  ASSERT_FALSE(r.signalled) << r.run.err;
  EXPECT_EQ(r.run.code, 1) << r.run.out << r.run.err;
  const auto j = nlohmann::json::parse(r.run.out);
  EXPECT_NE(j["status"], "exact");
  const std::string message = j["message"];
  EXPECT_NE(message.find("in 0.5 s"), std::string::npos) << message;
  // Whatever partial path is reported must not cross q1 = 0 (it would go through the post).
  for (const auto& q : j["path"]) EXPECT_LT(q[0].get<double>(), 0.0);
}

}  // namespace
