// Scenario files: the shipped scenarios, the format's reading (keys, types, defaults, paths) and its errors.
// Geometric validation has its own file (test_scenario_validation.cpp).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "puma_blocks/common/data_paths.h"
#include "puma_blocks/model/robot_model.h"
#include "test_scenario_support.h"

namespace puma_blocks {
namespace {

namespace fs = std::filesystem;
using test::errorOf;
using test::expectError;
using test::parse;
using test::Scene;
using test::sourceDir;

constexpr double kPi = 3.14159265358979323846;

/// A temporary folder, removed with everything in it at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("puma_blocks_scenario_" + std::string(info->name()) + "_" +
                                         std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string write(const std::string& name, const std::string& bytes) const {
    const fs::path p = path_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << bytes;
    return p.string();
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// ---- the shipped scenarios -------------------------------------------------------------------------------

TEST(ShippedScenarios, AllLoadAndValidateWithAGoalNamingEveryBlock) {
  const std::set<std::string> expected = {"seed-3-scattered", "seed-4-one-stack", "seed-5-two-stacks",
                                          "eight-three-stacks", "twelve-blocks", "near-wall", "crowded-table",
                                          "no-obstacles-4", "ten-block-tower"};
  std::set<std::string> found;
  for (const auto& entry : fs::directory_iterator(sourceDir() + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const Scenario s = loadScenario(entry.path().string());
    found.insert(s.name);
    EXPECT_EQ(s.name, entry.path().stem().string()) << "a scenario's name is its file name";
    EXPECT_TRUE(fs::is_regular_file(s.urdf)) << s.urdf;
    ASSERT_TRUE(s.goal.has_value());
    EXPECT_EQ(s.goal->tower.size(), s.blocks.size());
    EXPECT_EQ(s.planning.planner, "rrtconnect");
    EXPECT_EQ(s.planning.time_limit, 5.0);
    EXPECT_EQ(s.planning.seed, 1u);
    EXPECT_EQ(s.tableTop(), 0.0);
    // The blocks stand on the x > 0 side, clear of the wall's face (x = 0.01); the tower on the x < 0 side.
    for (const Block& b : s.blocks) {
      EXPECT_GT(b.position.x() - s.block_radius, 0.01 + 0.004) << b.name;
      // Within the Puma's reach: the wrist (0.175 m above the grasp point) within 0.8 m of the shoulder,
      // less the 0.15 m shoulder offset (d3), which is sideways.
      const Eigen::Vector3d wrist = b.position + Eigen::Vector3d(0, 0, 0.175) - s.base;
      const double in_plane = std::sqrt(wrist.head<2>().squaredNorm() - 0.15005 * 0.15005);
      EXPECT_LT(std::hypot(in_plane, wrist.z()), 0.8) << b.name;
    }
    EXPECT_LT(s.goal->at.x(), 0.0);
  }
  EXPECT_EQ(found, expected);
}

TEST(ShippedScenarios, SeedFiveHasTheSeedsNumbers) {
  // Independent source: docs/seed-report.md, configuration 3.
  const Scenario s = loadScenario(sourceDir() + "/scenarios/seed-5-two-stacks.yaml");
  EXPECT_EQ(s.base, Eigen::Vector3d(0.0, 0.0, 0.371));
  EXPECT_EQ(s.table.center, Eigen::Vector3d(0.0, 0.7, -0.01));
  EXPECT_EQ(s.table.size, Eigen::Vector3d(1.0, 0.4, 0.02));
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.obstacles[0].name, "wall");
  EXPECT_EQ(s.obstacles[0].size, Eigen::Vector3d(0.02, 0.4, 1.2));
  EXPECT_EQ(s.obstacles[1].name, "shelf");
  EXPECT_EQ(s.obstacles[1].center, Eigen::Vector3d(0.0, 0.7, 0.8));
  EXPECT_EQ(s.block_radius, 0.03);
  EXPECT_EQ(s.block_height, 0.06);
  const std::vector<std::pair<std::string, Eigen::Vector3d>> blocks = {
      {"green", {0.25, 0.6, 0.03}}, {"blue", {0.25, 0.6, 0.09}},  {"white", {0.25, 0.6, 0.15}},
      {"yellow", {0.15, 0.6, 0.03}}, {"red", {0.15, 0.6, 0.09}}};
  ASSERT_EQ(s.blocks.size(), blocks.size());
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    EXPECT_EQ(s.blocks[i].name, blocks[i].first);
    EXPECT_EQ(s.blocks[i].position, blocks[i].second);
  }
  EXPECT_EQ(s.goal->tower, (std::vector<std::string>{"green", "yellow", "white", "red", "blue"}));
  EXPECT_EQ(s.goal->at, Eigen::Vector2d(-0.25, 0.62));
}

TEST(ShippedScenarios, SeedThreeBuildsTheReportsFigureOneTower) {
  const Scenario s = loadScenario(sourceDir() + "/scenarios/seed-3-scattered.yaml");
  EXPECT_EQ(s.goal->tower, (std::vector<std::string>{"blue", "green", "red"}));
  ASSERT_TRUE(s.start.has_value());
  EXPECT_NEAR((*s.start)[1], kPi / 2, 1e-15);
  EXPECT_NEAR((*s.start)[2], -kPi / 2, 1e-15);
}

// ---- reading the format ----------------------------------------------------------------------------------

TEST(ScenarioFormat, ReadsEveryField) {
  Scene scene;
  scene.robot = "robot: {base: [0.1, -0.2, 0.4], yaw_deg: 90, start_deg: [10, 20, -30, 40, -50, 60]}\n";
  scene.obstacles = "obstacles:\n  - {name: post, cylinder: {center: [0.4, 0.8, 0.1], radius: 0.02, height: 0.2}}\n";
  scene.rest =
      "queries:\n"
      "  - {name: q-rad, from: [0, 1, -1, 0, 0.5, 0], to: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]}\n"
      "  - {name: q-deg, from_deg: [180, 0, 0, 0, 0, 0], to_deg: [0, 0, 0, 0, 0, -90]}\n"
      "planning: {planner: prm, time_limit: 2.5, seed: 18446744073709551615, params: {range: 0.3, goal_bias: '0.05'}}\n";
  const Scenario s = parse(scene.text());
  EXPECT_EQ(s.name, "test-scene");
  EXPECT_EQ(s.file, "test.yaml");
  EXPECT_EQ(s.base, Eigen::Vector3d(0.1, -0.2, 0.4));
  EXPECT_NEAR(s.base_yaw, kPi / 2, 1e-15);
  ASSERT_TRUE(s.start.has_value());
  const double deg[6] = {10, 20, -30, 40, -50, 60};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR((*s.start)[i], deg[i] * kPi / 180.0, 1e-15);
  EXPECT_EQ(s.startConfiguration(), *s.start);
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.obstacles[0].shape, Obstacle::Shape::Cylinder);
  EXPECT_EQ(s.obstacles[0].radius, 0.02);
  EXPECT_EQ(s.obstacles[0].height, 0.2);
  ASSERT_EQ(s.queries.size(), 2u);
  EXPECT_EQ(s.queries[0].from, (JointVector{0, 1, -1, 0, 0.5, 0}));
  EXPECT_NEAR(s.queries[1].from[0], kPi, 1e-15);
  EXPECT_NEAR(s.queries[1].to[5], -kPi / 2, 1e-15);
  EXPECT_EQ(s.planning.planner, "prm");
  EXPECT_EQ(s.planning.time_limit, 2.5);
  EXPECT_EQ(s.planning.seed, 18446744073709551615ull);
  EXPECT_EQ(s.planning.params.at("range"), "0.3");
  EXPECT_EQ(s.planning.params.at("goal_bias"), "0.05");
  EXPECT_EQ(s.blockIndex("red"), 2);
}

TEST(ScenarioFormat, OptionalSectionsTakeTheirDefaults) {
  Scene scene;
  scene.robot = "";
  scene.goal = "";
  scene.obstacles = "obstacles:\n";  // present but empty (every item commented out)
  const Scenario s = parse(scene.text());
  EXPECT_EQ(s.base, Eigen::Vector3d(0.0, 0.0, 0.371));
  EXPECT_EQ(s.base_yaw, 0.0);
  EXPECT_EQ(s.urdf, defaultUrdfPath());
  EXPECT_FALSE(s.start.has_value());
  EXPECT_EQ(s.startConfiguration(), (JointVector{0.0, kPi / 2, -kPi / 2, 0.0, 0.0, 0.0}));
  EXPECT_TRUE(s.obstacles.empty());
  EXPECT_FALSE(s.goal.has_value());
  EXPECT_TRUE(s.queries.empty());
  EXPECT_EQ(s.planning.planner, "rrtconnect");
  EXPECT_EQ(s.planning.seed, 1u);
}

// ---- the robot's URDF path -------------------------------------------------------------------------------

TEST(ScenarioUrdf, RelativePathResolvesAgainstTheScenarioFolderFirst) {
  TempDir dir;
  const std::string urdf = dir.write("models/arm.urdf", "<robot name='x'/>");
  Scene scene;
  scene.robot = "robot: {urdf: models/arm.urdf}\n";
  const Scenario s = loadScenario(dir.write("scenes/../scene.yaml", scene.text()));
  EXPECT_TRUE(fs::equivalent(s.urdf, urdf)) << s.urdf;
}

TEST(ScenarioUrdf, RelativePathFallsBackToTheDataDirectory) {
  TempDir dir;
  Scene scene;
  scene.robot = "robot: {urdf: puma560/puma560.urdf}\n";
  const Scenario s = loadScenario(dir.write("scene.yaml", scene.text()));
  EXPECT_TRUE(fs::equivalent(s.urdf, dataPath("puma560/puma560.urdf"))) << s.urdf;
}

TEST(ScenarioUrdf, AbsolutePathIsUsedAsGiven) {
  Scene scene;
  scene.robot = "robot: {urdf: '" + defaultUrdfPath() + "'}\n";
  EXPECT_TRUE(fs::equivalent(parse(scene.text()).urdf, defaultUrdfPath()));
}

TEST(ScenarioUrdf, MissingFileNamesTheScenarioAndTheKey) {
  TempDir dir;
  Scene scene;
  scene.robot = "robot:\n  urdf: no/such.urdf\n";
  const std::string path = dir.write("scene.yaml", scene.text());
  try {
    loadScenario(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ": robot.urdf: ", 0), 0u) << what;
    EXPECT_NE(what.find("'no/such.urdf' not found"), std::string::npos) << what;
    EXPECT_NE(what.find("line 3, column 9"), std::string::npos) << what;
  }
}

// ---- file-level errors -----------------------------------------------------------------------------------

std::string loadError(const std::string& path) {
  try {
    loadScenario(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path);
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError for " << path;
  return "";
}

TEST(ScenarioFile, MissingFile) {
  TempDir dir;
  const std::string path = (dir.path() / "absent.yaml").string();
  EXPECT_EQ(loadError(path), path + ": cannot open the scenario file: no such file");
}

TEST(ScenarioFile, Directory) {
  TempDir dir;
  EXPECT_NE(loadError(dir.path().string()).find("is a directory"), std::string::npos);
}

TEST(ScenarioFile, EmptyFileAndCommentsOnly) {
  TempDir dir;
  for (const std::string text : {"", "\n\n", "# only a comment\n", "---\n"}) {
    const std::string what = loadError(dir.write("empty.yaml", text));
    EXPECT_NE(what.find("the file is empty; expected a YAML map with keys name, robot, table"), std::string::npos)
        << what;
  }
}

TEST(ScenarioFile, BinaryGarbage) {
  TempDir dir;
  std::string bytes = "\x7f" "ELF";
  for (int i = 0; i < 256; ++i) bytes += static_cast<char>((i * 37) & 0xff);
  const std::string what = loadError(dir.write("garbage.yaml", bytes));
  EXPECT_NE(what.find("not a YAML text file: byte 0x7f at line 1, column 1"), std::string::npos) << what;
}

TEST(ScenarioFile, NulByteAndBrokenUtf8) {
  EXPECT_NE(std::string(errorOf(std::string("name: a\0b\n", 10)).what())
                .find("byte 0x00 at line 1, column 8 (binary data?)"),
            std::string::npos);
  EXPECT_NE(std::string(errorOf("name: x\nnote: caf\xe9\n").what()).find("byte 0xe9 at line 2, column 10"),
            std::string::npos);
  // Valid UTF-8 (a block called "grün") is text.
  Scene scene;
  scene.items = "    - {name: gr\xc3\xbcn, position: [0.25, 0.6, 0.03]}\n";
  scene.goal = "";
  EXPECT_EQ(parse(scene.text()).blocks[0].name, "gr\xc3\xbcn");
}

TEST(ScenarioFile, SyntaxErrorGivesLineAndColumn) {
  expectError("name: x\ntable: {center: [0, 0.7, -0.01], size: [1, 0.4, 0.02]\nblocks: {}\n", "",
              "not valid YAML: ");
  const std::string what = errorOf("name: x\nblocks:\n  items: [1, 2\n").what();
  EXPECT_NE(what.find("line 4, column 1"), std::string::npos) << what;
}

// yaml-cpp 0.7's LoadAll loops forever, growing, on these (found by tests/fuzz/fuzz_scenario): the loader must
// end with an error naming the character. Each would hang this test, not fail it, if the loader regressed;
// ctest's timeout turns that into a failure.
TEST(ScenarioFile, StrayFlowIndicatorsEndWithASyntaxError) {
  for (const std::string text : {",", "\n,\n", "]", "}", ", name: x", "- a\n,\n"}) {
    const std::string what = errorOf(text).what();
    EXPECT_NE(what.find("not valid YAML: "), std::string::npos) << text << " -> " << what;
  }
  EXPECT_NE(std::string(errorOf("\n\n  ,\n").what()).find("unexpected ',' where a value belongs (line 3, column 3)"),
            std::string::npos);
  Scene scene;
  expectError(scene.text() + "---\n,\n", "", "unexpected ',' where a value belongs");
}

TEST(ScenarioFile, SeveralDocuments) {
  Scene scene;
  expectError(scene.text() + "---\n" + scene.text(), "", "holds 2 YAML documents");
}

TEST(ScenarioFile, TopLevelMustBeAMap) {
  expectError("- name\n- table\n", "", "expected a map with keys name, robot, table, obstacles, blocks, goal, "
                                       "queries, planning, got a list of 2 items (line 1, column 1)");
  expectError("just some words\n", "", "got 'just some words'");
}

// ---- structure: maps, lists, keys -------------------------------------------------------------------------

TEST(ScenarioStructure, ListWhereAMapBelongs) {
  Scene scene;
  scene.table = "table: [0.0, 0.7, -0.01]\n";
  expectError(scene.text(), "table", "expected a map {center: [x, y, z], size: [x, y, z]}, got a list of 3 items");
}

TEST(ScenarioStructure, MapWhereAListBelongs) {
  Scene scene;
  scene.items = "    green: [0.25, 0.6, 0.03]\n";
  expectError(scene.text(), "blocks.items", "expected a list of blocks {name: ..., position: [x, y, z]}, got a map");
}

TEST(ScenarioStructure, MapWhereAPointBelongsNamesTheItem) {
  Scene scene;
  scene.items += "    - {name: white, position: {x: 0.35, y: 0.6, z: 0.03}}\n";
  const std::string what = errorOf(scene.text()).what();
  EXPECT_EQ(what, "test.yaml: blocks.items[3].position: expected a list of 3 finite numbers [x, y, z] (metres), "
                  "got a map (line 14, column 31)");
}

TEST(ScenarioStructure, UnknownKeysAtEveryLevelAreRefusedWithASuggestion) {
  struct Case {
    std::string section, replacement, field, fragment;
  };
  const std::vector<Case> cases = {
      {"name", "nmae: test\n", "nmae", "unknown key; did you mean 'name'?"},
      {"robot", "robot: {bsae: [0, 0, 0.371]}\n", "robot.bsae", "did you mean 'base'?"},
      {"robot", "robot: {start_degs: [0, 0, 0, 0, 0, 0]}\n", "robot.start_degs", "did you mean 'start_deg'?"},
      {"table", "table: {centre: [0, 0.7, -0.01], size: [1, 0.4, 0.02]}\n", "table.centre",
       "did you mean 'center'?"},
      {"obstacles", "obstacles:\n  - {name: w, bx: {center: [0, 0.7, 0.6], size: [0.02, 0.4, 1.2]}}\n",
       "obstacles[0].bx", "did you mean 'box'?"},
      {"obstacles", "obstacles:\n  - {name: w, box: {center: [0, 0.7, 0.6], sizes: [0.02, 0.4, 1.2]}}\n",
       "obstacles[0].box.sizes", "did you mean 'size'?"},
      {"obstacles", "obstacles:\n  - {name: p, cylinder: {center: [0, 0.7, 0.6], radus: 0.1, height: 1}}\n",
       "obstacles[0].cylinder.radus", "did you mean 'radius'?"},
      {"blocks_head", "blocks:\n  raduis: 0.03\n  height: 0.06\n  items:\n", "blocks.raduis",
       "did you mean 'radius'?"},
      {"items", "    - {name: green, postion: [0.25, 0.6, 0.03]}\n", "blocks.items[0].postion",
       "did you mean 'position'?"},
      {"goal", "goal: {towers: [red, green, blue], at: [-0.25, 0.62]}\n", "goal.towers", "did you mean 'tower'?"},
      {"rest", "queries: [{name: q, form: [0, 0, 0, 0, 0, 0], to: [0, 0, 0, 0, 0, 0]}]\n", "queries[0].form",
       "did you mean 'from'?"},
      {"rest", "planning: {time_limt: 3}\n", "planning.time_limt", "did you mean 'time_limit'?"},
      {"rest", "colour: blue\n", "colour", "unknown key (expected one of: name, robot, table"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.replacement);
    Scene scene;
    if (c.section == "name") scene.name = c.replacement;
    if (c.section == "robot") scene.robot = c.replacement;
    if (c.section == "table") scene.table = c.replacement;
    if (c.section == "obstacles") scene.obstacles = c.replacement;
    if (c.section == "blocks_head") scene.blocks_head = c.replacement;
    if (c.section == "items") scene.items = c.replacement;
    if (c.section == "goal") scene.goal = c.replacement;
    if (c.section == "rest") scene.rest = c.replacement;
    expectError(scene.text(), c.field, c.fragment);
  }
  // A far-off word gets the list of keys but no guess.
  Scene scene;
  scene.rest = "colour: blue\n";
  EXPECT_EQ(std::string(errorOf(scene.text()).what()).find("did you mean"), std::string::npos);
}

TEST(ScenarioStructure, RepeatedKeyIsRefused) {
  Scene scene;
  scene.table = "table:\n  center: [0, 0.7, -0.01]\n  size: [1, 0.4, 0.02]\n  center: [0, 0.5, -0.01]\n";
  expectError(scene.text(), "table.center", "key given twice (first at line 4, column 3)");
}

TEST(ScenarioStructure, MissingRequiredFields) {
  struct Case {
    std::string field, yaml, fragment;
  };
  Scene base;
  auto without = [&](std::string Scene::*section, const std::string& replacement = "") {
    Scene s;
    s.*section = replacement;
    return s.text();
  };
  const std::vector<Case> cases = {
      {"name", without(&Scene::name), "missing; expected the scenario's name"},
      {"table", without(&Scene::table), "missing; expected the table as {center"},
      {"blocks", base.name + base.robot + base.table + base.goal,
       "missing; expected a map with keys radius, height, items"},
      {"blocks.items", base.name + base.table + "blocks: {radius: 0.03, height: 0.06}\n",
       "missing; expected a list of blocks"},
      {"blocks.radius", without(&Scene::blocks_head, "blocks:\n  height: 0.06\n  items:\n"),
       "missing; expected the block radius (metres)"},
      {"blocks.height", without(&Scene::blocks_head, "blocks:\n  radius: 0.03\n  items:\n"),
       "missing; expected the block height (metres)"},
      {"table.size", without(&Scene::table, "table: {center: [0, 0.7, -0.01]}\n"), "missing; expected a list of 3"},
      {"obstacles[0].name", without(&Scene::obstacles, "obstacles: [{box: {center: [0, 0.7, 0.6], size: [1, 1, 1]}}]\n"),
       "missing; expected the obstacle's name"},
      {"obstacles[0]", without(&Scene::obstacles, "obstacles: [{name: w}]\n"),
       "missing its shape; expected 'box: {center, size}' or 'cylinder: {center, radius, height}'"},
      {"blocks.items[1].position", without(&Scene::items, "    - {name: a, position: [0.25, 0.6, 0.03]}\n    - {name: b}\n"),
       "missing; expected the block's centre"},
      {"goal.at", without(&Scene::goal, "goal: {tower: [red, green, blue]}\n"), "missing; expected the tower's position"},
      {"goal.tower", without(&Scene::goal, "goal: {at: [-0.25, 0.62]}\n"), "missing; expected the block names"},
      {"queries[0].to", without(&Scene::rest, "queries: [{name: q, from: [0, 0, 0, 0, 0, 0]}]\n"),
       "missing; expected the goal configuration"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.field);
    expectError(c.yaml, c.field, c.fragment);
  }
}

TEST(ScenarioStructure, WrongTypes) {
  struct Case {
    std::string section, replacement, field, fragment;
  };
  const std::vector<Case> cases = {
      {"name", "name: [a, b]\n", "name", "expected a name (text), got a list of 2 items"},
      {"name", "name:\n", "name", "expected a name (text), got nothing (an empty value)"},
      {"blocks_head", "blocks:\n  radius: thin\n  height: 0.06\n  items:\n", "blocks.radius",
       "expected a finite number (metres), got 'thin'"},
      {"blocks_head", "blocks:\n  radius: \"0.03\"\n  height: 0.06\n  items:\n", "blocks.radius",
       "got the quoted text \"0.03\""},
      {"blocks_head", "blocks:\n  radius: true\n  height: 0.06\n  items:\n", "blocks.radius", "got 'true'"},
      {"items", "    - {name: green, position: [0.25, 0.6]}\n", "blocks.items[0].position",
       "expected a list of 3 finite numbers [x, y, z] (metres), got a list of 2 items"},
      {"items", "    - {name: green, position: [0.25, 0.6, low]}\n", "blocks.items[0].position[2]",
       "expected a finite number, got 'low'"},
      {"items", "    - {name: [g], position: [0.25, 0.6, 0.03]}\n", "blocks.items[0].name", "got a list of 1 item"},
      {"items", "    - green\n", "blocks.items[0]", "expected a map {name: ..., position: [x, y, z]}, got 'green'"},
      {"goal", "goal: {tower: red, at: [-0.25, 0.62]}\n", "goal.tower", "expected a list of block names, got 'red'"},
      {"goal", "goal: {tower: [red, green, blue], at: [-0.25, 0.62, 0]}\n", "goal.at",
       "expected a list of 2 finite numbers [x, y] (metres), got a list of 3 items"},
      {"rest", "planning: {seed: -1}\n", "planning.seed", "expected a non-negative integer seed, got the number -1"},
      {"rest", "planning: {seed: 1.5}\n", "planning.seed", "expected a non-negative integer seed, got the number 1.5"},
      {"rest", "planning: {seed: lucky}\n", "planning.seed", "expected a non-negative integer seed, got 'lucky'"},
      {"rest", "planning: {seed: 18446744073709551616}\n", "planning.seed", "larger than 2^64 - 1"},
      {"rest", "planning: {time_limit: 5s}\n", "planning.time_limit", "expected a finite number of seconds, got '5s'"},
      {"rest", "planning: {params: {range: [1, 2]}}\n", "planning.params.range", "expected a parameter value"},
      {"rest", "planning: {params: [range]}\n", "planning.params", "expected a map of planner parameter names"},
      {"rest", "queries: {name: q}\n", "queries", "expected a list of queries, got a map"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.replacement);
    Scene scene;
    if (c.section == "name") scene.name = c.replacement;
    if (c.section == "blocks_head") scene.blocks_head = c.replacement;
    if (c.section == "items") {
      scene.items = c.replacement;
      scene.goal = "";
    }
    if (c.section == "goal") scene.goal = c.replacement;
    if (c.section == "rest") scene.rest = c.replacement;
    expectError(scene.text(), c.field, c.fragment);
  }
}

TEST(ScenarioStructure, NonFiniteAndOutOfRangeNumbers) {
  for (const std::string bad : {".nan", ".NaN", ".inf", "-.inf", "+.Inf"}) {
    Scene scene;
    scene.items = "    - {name: green, position: [0.25, " + bad + ", 0.03]}\n";
    scene.goal = "";
    expectError(scene.text(), "blocks.items[0].position[1]", "expected a finite number, got the non-finite number " + bad);
  }
  Scene scene;
  scene.blocks_head = "blocks:\n  radius: 1e400\n  height: 0.06\n  items:\n";
  expectError(scene.text(), "blocks.radius", "1e400, which is out of the range of a double");
}

TEST(ScenarioStructure, Configurations) {
  Scene scene;
  scene.robot = "robot: {start: [0, 1.57, -1.57, 0, 0]}\n";
  expectError(scene.text(), "robot.start", "expected a list of 6 finite joint angles (radians), got a list of 5 items");
  scene.robot = "robot: {start_deg: [0, 90, .nan, 0, 0, 0]}\n";
  expectError(scene.text(), "robot.start_deg[2]", "non-finite number .nan");
  scene.robot = "robot: {start: [0, 0, 0, 0, 0, 0], start_deg: [0, 0, 0, 0, 0, 0]}\n";
  expectError(scene.text(), "robot.start_deg", "given together with 'start'; give only one of them");
  scene = Scene();
  scene.rest = "queries: [{name: q, from: [0, 0, 0, 0, 0, 0], to_deg: [0, 0, 0, 0, 0, .inf]}]\n";
  expectError(scene.text(), "queries[0].to_deg[5]", "non-finite number .inf");
  scene.rest = "queries: [{name: q, from: [0, 0, 0, 0, 0, 0], to: [0, 0, 0, 0, 0, 0], to_deg: [0, 0, 0, 0, 0, 0]}]\n";
  expectError(scene.text(), "queries[0].to_deg", "given together with 'to'");
  // Joint limits are the robot's business, not the file's: a far-out but finite value loads.
  scene.rest = "queries: [{name: q, from: [0, 0, 0, 0, 0, 0], to: [10, 0, 0, 0, 0, 0]}]\n";
  EXPECT_EQ(parse(scene.text()).queries[0].to[0], 10.0);
}

TEST(ScenarioStructure, TooManyBlocksIsRefusedBeforeReadingThem) {
  Scene scene;
  scene.items.clear();
  for (int i = 0; i < 1001; ++i) scene.items += "    - {name: b" + std::to_string(i) + ", position: nonsense}\n";
  scene.goal = "";
  expectError(scene.text(), "blocks.items", "has 1001 blocks; at most 1000 are accepted");
}

}  // namespace
}  // namespace puma_blocks
