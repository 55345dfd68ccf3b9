// `puma-blocks view`: the command writes the page for a solution, and on bad input exits 2 with an error
// naming the file and field, leaving no output file.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "browser/viewer_fixture.h"
#include "puma_blocks/common/data_paths.h"

namespace puma_blocks {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct CliRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

CliRun runCli(const std::string& args) {
  CliRun run;
  const std::string command = std::string("\"") + PUMA_BLOCKS_CLI + "\" " + args + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) run.output.append(buffer, n);
  const int status = ::pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

std::string quoted(const fs::path& p) { return "\"" + p.string() + "\""; }

class ViewCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(dataPath("viewer/node_modules/three/package.json")))
      GTEST_SKIP() << "three.js is not installed (run scripts/setup: npm ci in viewer/)";
    dir_ = fs::temp_directory_path() / ("puma_view_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const RobotModel model = RobotModel::fromUrdfFile(defaultUrdfPath());
    solution_ = json::parse(test::makeViewerFixture(model, test::seedFiveBlockScenario()).solution_json);
    solution_["scenario_file"] = dataPath("scenarios/seed-5-two-stacks.yaml");
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  // Runs `view` on `text` and expects exit 2, `words` in the message and no page written.
  void expectRejected(const std::string& text, const std::string& words, const std::string& extra = "") const {
    const fs::path in = write("bad.json", text);
    const CliRun run = runCli("view " + quoted(in) + " -o " + quoted(dir_ / "page.html") + extra);
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_NE(run.output.find(words), std::string::npos) << "output: " << run.output << "expected: " << words;
    EXPECT_FALSE(fs::exists(dir_ / "page.html"));
  }

  fs::path dir_;
  json solution_;
};

TEST_F(ViewCommand, WritesThePageForASolution) {
  const fs::path in = write("solution.json", solution_.dump());
  const CliRun run = runCli("view " + quoted(in) + " -o " + quoted(dir_ / "page.html"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream page(dir_ / "page.html");
  std::ostringstream html;
  html << page.rdbuf();
  EXPECT_NE(html.str().find("id=\"puma-data\""), std::string::npos);
  EXPECT_NE(html.str().find("<title>seed-5-two-stacks - puma-blocks</title>"), std::string::npos);
  // Only the page itself in the folder besides the input: no temporary file left.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}), 2);
}

// The page embeds the solution's text as it is: a byte order mark, which the check's parser skips, must not
// go in with it (the page's JSON.parse would stop at it).
TEST_F(ViewCommand, LeavesAByteOrderMarkOutOfThePage) {
  const fs::path in = write("solution.json", "\xEF\xBB\xBF" + solution_.dump());
  const CliRun run = runCli("view " + quoted(in) + " -o " + quoted(dir_ / "page.html"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream page(dir_ / "page.html");
  std::ostringstream html;
  html << page.rdbuf();
  const std::string open = "<script type=\"application/json\" id=\"puma-data\">";
  const std::size_t begin = html.str().find(open) + open.size();
  const std::string data = html.str().substr(begin, html.str().find("</script>", begin) - begin);
  EXPECT_EQ(data.find("\xEF\xBB\xBF"), std::string::npos);
  EXPECT_EQ(json::parse(data)["solution"], solution_);
}

TEST_F(ViewCommand, TakesRelativePathsFromTheSolutionsFolderAndLongOutputOption) {
  fs::copy_file(dataPath("scenarios/seed-5-two-stacks.yaml"), dir_ / "scene.yaml");
  solution_["scenario_file"] = "scene.yaml";
  const fs::path in = write("solution.json", solution_.dump());
  const CliRun run = runCli("view " + quoted(in) + " --output " + quoted(dir_ / "page.html"));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::exists(dir_ / "page.html"));
}

TEST_F(ViewCommand, RejectsBadInputWithExitTwoAndNoOutput) {
  const CliRun missing = runCli("view " + quoted(dir_ / "nope.json") + " -o " + quoted(dir_ / "page.html"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("nope.json: cannot be opened"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(dir_ / "page.html"));

  expectRejected("{\"status\": ", "bad.json: is not valid JSON");
  expectRejected("[1, 2]", "bad.json: expected a JSON object");
  json doc = solution_;
  doc.erase("scenario_file");
  expectRejected(doc.dump(), "bad.json: scenario_file: is missing or empty: give the scenario with --scenario FILE");
  doc = solution_;
  doc["scenario_file"] = (dir_ / "absent.yaml").string();
  expectRejected(doc.dump(), "absent.yaml");
  doc = solution_;
  doc["scenario"] = "seed-3-scattered";
  expectRejected(doc.dump(), "bad.json: scenario: is 'seed-3-scattered', but");
  doc = solution_;
  doc.erase("trajectory");
  expectRejected(doc.dump(), "bad.json: trajectory: is missing");
  doc = solution_;
  doc["events"][0]["block"] = "magenta";
  expectRejected(doc.dump(), "bad.json: events[0].block: block 'magenta' is not in scenario 'seed-5-two-stacks'");
  // --scenario overrides scenario_file: a scene without the solution's blocks is refused.
  expectRejected(solution_.dump(), "bad.json: scenario: is 'seed-5-two-stacks', but",
                 " --scenario " + quoted(fs::path(dataPath("scenarios/seed-3-scattered.yaml"))));
}

TEST_F(ViewCommand, UsageErrorsExitTwo) {
  const fs::path in = write("solution.json", solution_.dump());
  const CliRun no_output = runCli("view " + quoted(in));
  EXPECT_EQ(no_output.exit_code, 2);
  EXPECT_NE(no_output.output.find("missing -o FILE.html"), std::string::npos) << no_output.output;
  const CliRun no_input = runCli("view -o " + quoted(dir_ / "page.html"));
  EXPECT_EQ(no_input.exit_code, 2);
  const CliRun help = runCli("view --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("Usage: puma-blocks view SOLUTION.json -o FILE.html"), std::string::npos) << help.output;
}

}  // namespace
}  // namespace puma_blocks
