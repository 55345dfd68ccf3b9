// The built puma-blocks binary: `check` in text and JSON with its exit codes (0 valid, 1 in collision or out
// of limits, 2 bad input), and `self-collision-matrix` writing a file the checker reads.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/common/data_paths.h"

namespace puma_blocks {
namespace {

using testing_support::CliRun;

// `puma-blocks ARGS` (testing_support::runCli).
CliRun cli(const std::string& args) { return testing_support::runCli(args, "collision_cli"); }

const std::string kScene = "'" + dataPath("scenarios/seed-5-two-stacks.yaml") + "'";

TEST(CheckCommand, FreeConfigurationIsValidWithItsClearance) {
  const CliRun r = cli("check " + kScene + " 0 90 -90 0 0 0 --deg --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["valid"].get<bool>());
  EXPECT_TRUE(j["within_limits"].get<bool>());
  EXPECT_TRUE(j["collisions"].empty());
  EXPECT_NEAR(j["clearance"].get<double>(), 0.41, 1e-4);  // trunk (radius 0.09) to the wall's end at y = 0.5
  EXPECT_EQ(j["nearest"], nlohmann::json({"link1", "wall"}));
}

TEST(CheckCommand, CollisionExitsOneAndNamesThePairs) {
  // Straight horizontal arm at q1 = 100 degrees, through the wall (radians this time).
  const CliRun r = cli("check " + kScene + " 1.7453292519943295 0 -1.5707963267948966 0 0 0 --json");
  ASSERT_EQ(r.code, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["valid"].get<bool>());
  EXPECT_EQ(j["collisions"], nlohmann::json::parse(R"([["link3","wall"],["link4","wall"],["link5","wall"]])"));
  EXPECT_EQ(j["clearance"].get<double>(), 0.0);

  // Wrist folded 99 degrees: the flange rotor swings back into the wrist housing.
  const CliRun text = cli("check " + kScene + " 0 90 -90 0 99 0 --deg");
  EXPECT_EQ(text.code, 1);
  EXPECT_NE(text.out.find("invalid"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("link4 - link6"), std::string::npos) << text.out;
}

TEST(CheckCommand, OutsideTheLimitsExitsOne) {
  const CliRun r = cli("check " + kScene + " 170 90 -90 0 0 0 --deg --json");
  ASSERT_EQ(r.code, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["within_limits"].get<bool>());
  EXPECT_FALSE(j["valid"].get<bool>());
  EXPECT_TRUE(j["collisions"].empty());
}

TEST(CheckCommand, BadInputExitsTwo) {
  EXPECT_EQ(cli("check /nonexistent/scene.yaml 0 0 0 0 0 0").code, 2);
  const CliRun few = cli("check " + kScene + " 0 0 0");
  EXPECT_EQ(few.code, 2);
  EXPECT_NE(few.err.find("six joint values"), std::string::npos) << few.err;
  EXPECT_EQ(cli("check").code, 2);
  const CliRun matrix = cli("check " + kScene + " 0 0 0 0 0 0 --matrix /nonexistent/m.srdf");
  EXPECT_EQ(matrix.code, 2);
  EXPECT_NE(matrix.err.find("/nonexistent/m.srdf"), std::string::npos) << matrix.err;
}

TEST(SelfCollisionMatrixCommand, WritesAFileTheCheckerReads) {
  const std::string out = ::testing::TempDir() + "puma_blocks_scm_" + std::to_string(::getpid()) + ".srdf";
  const CliRun r = cli("self-collision-matrix --samples 2000 --seed 3 --out '" + out + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(out);
  std::string line;
  for (int k = 0; k < 4; ++k) std::getline(in, line);
  EXPECT_NE(line.find("self-collision-matrix, options samples 2000, seed 3"), std::string::npos) << line;
  const RobotModel robot = RobotModel::fromUrdfFile(defaultUrdfPath());
  const SelfCollisionMatrix m = SelfCollisionMatrix::load(out, robot);
  EXPECT_FALSE(m.disabled.empty());
  std::remove(out.c_str());
  EXPECT_EQ(cli("self-collision-matrix --samples 0").code, 2);
}

}  // namespace
}  // namespace puma_blocks
