// Bad input through the command line, for the classes the loader-level tests do not reach end to end:
// a 10,000-block scenario, a goal tower inside an obstacle, non-positive time limits, output folders and files
// that cannot be written, unknown commands and options, missing values. Each: exit 2, a message naming the
// file / option and what was expected, and no output file left.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "cli_runner.h"
#include "scratch_dir.h"

namespace {

namespace fs = std::filesystem;
using puma_blocks::testing_support::CliRun;
using puma_blocks::testing_support::runCli;

fs::path tempDir() {
  static const puma_blocks::testing_support::ScratchDir scratch("bad_input");
  return scratch.path();
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const fs::path p = tempDir() / name;
  std::ofstream(p) << text;
  return p.string();
}

const char* kHead =
    "name: bad\n"
    "table: {center: [0.0, 0.7, -0.01], size: [1.0, 0.4, 0.02]}\n"
    "obstacles:\n  - {name: wall, box: {center: [0.0, 0.7, 0.6], size: [0.02, 0.4, 1.2]}}\n";

TEST(BadInputCli, TenThousandBlocksAreRefusedWithTheLimit) {
  std::ostringstream yaml;
  yaml << kHead << "blocks:\n  radius: 0.03\n  height: 0.06\n  items:\n";
  for (int i = 0; i < 10000; ++i)
    yaml << "    - {name: b" << i << ", position: [" << 0.1 + 0.0001 * (i % 100) << ", 0.6, 0.03]}\n";
  const std::string file = writeTemp("ten-thousand.yaml", yaml.str());
  const CliRun r = runCli("solve '" + file + "' --quiet", "bad_input_10k");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("blocks.items"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(BadInputCli, GoalTowerInsideAnObstacleIsRefused) {
  const std::string file = writeTemp(
      "goal-in-wall.yaml", std::string(kHead) +
                               "blocks:\n  radius: 0.03\n  height: 0.06\n  items:\n"
                               "    - {name: red, position: [0.25, 0.6, 0.03]}\n"
                               "goal: {tower: [red], at: [0.0, 0.7]}\n");
  const fs::path out = tempDir() / "goal-in-wall-out";
  const CliRun r = runCli("solve '" + file + "' --quiet --out '" + out.string() + "'", "bad_input_goal");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("goal"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("wall"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "solution.json"));
}

TEST(BadInputCli, TimeLimitMustBePositive) {
  for (const char* limit : {"0", "-1", "nan"}) {
    const CliRun solve = runCli(std::string("solve scenarios/seed-4-one-stack.yaml --quiet --time-limit ") + limit,
                                "bad_input_tl");
    EXPECT_EQ(solve.code, 2) << limit << ": " << solve.err;
    EXPECT_NE(solve.err.find("--time-limit"), std::string::npos) << solve.err;
    const CliRun plan = runCli(std::string("plan scenarios/seed-4-one-stack.yaml --from 0 1.5708 -1.5708 0 0 0 "
                                           "--to 0 1.2 -1.5708 0 0 0 --time-limit ") + limit,
                               "bad_input_tl");
    EXPECT_EQ(plan.code, 2) << limit << ": " << plan.err;
    EXPECT_NE(plan.err.find("--time-limit"), std::string::npos) << plan.err;
  }
}

TEST(BadInputCli, MotionOptionsOutOfRangeExitTwoNamingTheOption) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--timing smooth", "--timing"},        {"--margin -0.001", "--margin"},     {"--margin nan", "--margin"},
      {"--max-deviation 0", "--max-deviation"}, {"--sample-period 0", "--sample-period"},
      {"--sample-period 5", "--sample-period"}, {"--attempts 0", "--attempts"},
      {"--threads -1", "--threads: expected a whole number from 0 to 64, got -1"}, {"--threads 65", "--threads"},
      {"--arm-search -1", "--arm-search: expected a number of solves from 0 to 100000, got -1"},
      {"--arm-search many", "--arm-search"},
      {"--polish -5", "--polish: expected a number of timings from 0 to 100000, got -5"},
      {"--polish 1e9", "--polish"},
      {"--fallback-attempts 0", "--fallback-attempts: expected a whole number from 1 to 64, got 0"},
      {"--fallback-attempts 65", "--fallback-attempts"},
      {"--approach-height 0.05", "--approach-height: expected metres from 0.06 to 0.3 (the last 0.05 are straight)"},
      {"--approach-height 0.5", "--approach-height"}, {"--approach-height nan", "--approach-height"}};
  for (const auto& [arguments, option] : cases) {
    const CliRun solve = runCli("solve scenarios/seed-4-one-stack.yaml --quiet " + arguments, "bad_input_motion");
    EXPECT_EQ(solve.code, 2) << arguments << ": " << solve.err;
    EXPECT_NE(solve.err.find(option), std::string::npos) << solve.err;
    EXPECT_TRUE(solve.out.empty()) << arguments;
  }
}

TEST(BadInputCli, AnUnknownCheckerExitsTwoOnEveryCommandThatPlans) {
  for (const std::string command : {"solve scenarios/seed-4-one-stack.yaml --quiet",
                                    "bench scenarios/seed-4-one-stack.yaml --runs 1 --query home --quiet",
                                    "plan scenarios/seed-4-one-stack.yaml --from 0 0 0 0 0 0 --to 0.1 0 0 0 0 0"}) {
    const CliRun run = runCli(command + " --checker vamp", "bad_input_checker");
    EXPECT_EQ(run.code, 2) << command << ": " << run.err;
    EXPECT_NE(run.err.find("--checker: expected fcl or spheres, got 'vamp'"), std::string::npos) << run.err;
    EXPECT_TRUE(run.out.empty()) << command;
  }
}

// program_options alone would read "-1" into an unsigned seed or count as 2^64 - 1 and run with it.
TEST(BadInputCli, ANegativeSeedOrCountExitsTwoNamingTheOption) {
  for (const std::string command : {"solve scenarios/seed-4-one-stack.yaml --quiet --seed -1",
                                    "bench scenarios/seed-4-one-stack.yaml --runs 1 --query home --quiet --seed=-3",
                                    "plan scenarios/seed-4-one-stack.yaml --from 0 0 0 0 0 0 --to 0.1 0 0 0 0 0 --seed -1",
                                    "self-collision-matrix --samples -5"}) {
    const CliRun run = runCli(command, "bad_input_negative");
    EXPECT_EQ(run.code, 2) << command << ": " << run.err;
    EXPECT_NE(run.err.find("expected a non-negative whole number, got '-"), std::string::npos) << run.err;
    EXPECT_TRUE(run.out.empty()) << command;
  }
  EXPECT_EQ(runCli("plan scenarios/seed-4-one-stack.yaml --from 0 0 0 0 0 0 --to 0.1 0 0 0 0 0 --seed 7").code, 0);
}

TEST(BadInputCli, PlanMarginOutOfRangeOrTooLargeForTheStartExitsTwo) {
  const std::string plan = "plan scenarios/seed-4-one-stack.yaml --from 0 0 0 0 0 0 --to 0.1 0 0 0 0 0";
  for (const std::string margin : {"-0.001", "nan", "inf"}) {
    const CliRun run = runCli(plan + " --margin " + margin, "bad_input_plan_margin");
    EXPECT_EQ(run.code, 2) << margin << ": " << run.err;
    EXPECT_NE(run.err.find("--margin: expected a distance >= 0 in metres"), std::string::npos) << run.err;
    EXPECT_TRUE(run.out.empty()) << margin;
  }
  // Half a metre round every object takes the arm's start in: the error says the margin did it.
  const CliRun wide = runCli(plan + " --margin 0.5", "bad_input_plan_margin");
  EXPECT_EQ(wide.code, 2) << wide.err;
  EXPECT_NE(wide.err.find("start configuration in collision"), std::string::npos) << wide.err;
  EXPECT_NE(wide.err.find("within the 500 mm margin; --margin 0 tests the shapes as they are"), std::string::npos)
      << wide.err;
  const CliRun bare = runCli(plan + " --margin 0", "bad_input_plan_margin");
  EXPECT_EQ(bare.code, 0) << bare.err;
}

TEST(BadInputCli, UnwritableOutputsExitTwoNamingThePath) {
  // A regular file where a folder is needed, and a folder under it, cannot be created whoever runs the test.
  const std::string blocker = writeTemp("not-a-folder", "x");
  const std::string under = blocker + "/sub";
  const CliRun solve = runCli("solve scenarios/seed-4-one-stack.yaml --quiet --out '" + under + "'", "bad_input_out");
  EXPECT_EQ(solve.code, 2) << solve.err;
  EXPECT_NE(solve.err.find(under), std::string::npos) << solve.err;
  const CliRun solve_file = runCli("solve scenarios/seed-4-one-stack.yaml --quiet --out '" + blocker + "'",
                                   "bad_input_out");
  EXPECT_EQ(solve_file.code, 2) << solve_file.err;
  const CliRun matrix = runCli("self-collision-matrix --out '" + under + "/m.yaml'", "bad_input_out");
  EXPECT_EQ(matrix.code, 2) << matrix.err;
  EXPECT_NE(matrix.err.find(under), std::string::npos) << matrix.err;
  EXPECT_FALSE(fs::exists(under));
}

TEST(BadInputCli, UnknownCommandsOptionsAndMissingValues) {
  const CliRun command = runCli("sovle scenarios/seed-4-one-stack.yaml", "bad_input_cmd");
  EXPECT_EQ(command.code, 2);
  EXPECT_NE(command.err.find("unknown command 'sovle'"), std::string::npos) << command.err;
  const CliRun option = runCli("solve scenarios/seed-4-one-stack.yaml --planer rrt", "bad_input_cmd");
  EXPECT_EQ(option.code, 2);
  EXPECT_NE(option.err.find("planer"), std::string::npos) << option.err;
  const CliRun missing = runCli("solve scenarios/seed-4-one-stack.yaml --time-limit", "bad_input_cmd");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("time-limit"), std::string::npos) << missing.err;
  // Forward kinematics takes any finite angles (outside the limits it warns); not a number is bad input.
  const CliRun joints = runCli("fk --q 9 0 0 0 0 nan", "bad_input_cmd");
  EXPECT_EQ(joints.code, 2);
  EXPECT_NE(joints.err.find("joint 6 is not finite"), std::string::npos) << joints.err;
  for (const CliRun* r : {&command, &option, &missing, &joints}) EXPECT_TRUE(r->out.empty()) << r->out;
}

}  // namespace
