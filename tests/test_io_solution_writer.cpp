// writeSolution: the two files written side by side are the texts solutionJson and trajectoryCsv make, on any
// number of threads; a file that cannot be written is an InputError naming it, and leaves no temporary file. And
// docs/output-formats.md, the users' reference for both files, names every key solutionJson writes and no other.

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "puma_blocks/common/input_error.h"
#include "puma_blocks/io/solution_writer.h"
#include "output_reference.h"
#include "scratch_dir.h"
#include "test_task_support.h"

namespace puma_blocks {
namespace {

std::string readAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class SolutionWriter : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fixture_ = new test::Fixture(test::load("seed-4-one-stack"));
    result_ = new TaskResult(solveTask(fixture_->robot, fixture_->scenario, fixture_->matrix, fixture_->options));
    ASSERT_TRUE(result_->solved) << result_->failure;
  }
  static void TearDownTestSuite() {
    delete result_;
    delete fixture_;
  }
  static void write(const std::filesystem::path& dir, unsigned threads, const TaskResult* result = nullptr,
                    std::string* json = nullptr) {
    TaskOptions options = fixture_->options;
    options.threads = threads;
    writeSolution(dir.string(), *fixture_->robot, fixture_->scenario, options, result ? *result : *result_, json);
  }
  static test::Fixture* fixture_;
  static TaskResult* result_;
  testing_support::ScratchDir scratch_{"solution_writer"};
};
test::Fixture* SolutionWriter::fixture_ = nullptr;
TaskResult* SolutionWriter::result_ = nullptr;

TEST_F(SolutionWriter, WritesTheTextsOfSolutionJsonAndTrajectoryCsvOnAnyThreads) {
  const std::string json = solutionJson(*fixture_->robot, fixture_->scenario, fixture_->options, *result_);
  const std::string csv = trajectoryCsv(*result_);
  ASSERT_GT(csv.size(), 10000u);
  // The texts are built in pieces, a number that depends on the threads (three: uneven pieces).
  for (const unsigned threads : {1u, 2u, 3u, 0u}) {
    const std::filesystem::path dir = scratch_.fresh("out" + std::to_string(threads), false);
    std::string returned;
    write(dir, threads, nullptr, &returned);
    EXPECT_EQ(readAll(dir / "solution.json"), json) << threads << " threads";
    EXPECT_EQ(readAll(dir / "trajectory.csv"), csv) << threads << " threads";
    EXPECT_EQ(returned, json) << threads << " threads";
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 2);
  }
}

TEST_F(SolutionWriter, FewerPointsThanPiecesAreWrittenWhole) {
  for (const std::size_t points : {0u, 1u, 3u}) {
    TaskResult shortened = *result_;
    shortened.trajectory.points.resize(points);
    const std::filesystem::path dir = scratch_.fresh("short" + std::to_string(points), false);
    write(dir, 4, &shortened);
    const std::string json = readAll(dir / "solution.json");
    EXPECT_EQ(json, solutionJson(*fixture_->robot, fixture_->scenario, fixture_->options, shortened)) << points;
    EXPECT_EQ(nlohmann::json::parse(json)["trajectory"]["points"].size(), points);
    EXPECT_EQ(readAll(dir / "trajectory.csv"), trajectoryCsv(shortened)) << points;
  }
}

TEST_F(SolutionWriter, AFileThatCannotBeWrittenIsAnErrorNamingItAndLeavesNoTemporaryFile) {
  for (const char* blocked : {"solution.json", "trajectory.csv"}) {
    const std::filesystem::path dir = scratch_.fresh(std::string("blocked-") + blocked, true);
    std::filesystem::create_directories(dir / blocked / "inside");  // a folder where the file belongs
    try {
      write(dir, 2);
      ADD_FAILURE() << "wrote over the folder " << blocked;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(blocked), std::string::npos) << e.what();
    }
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
    EXPECT_TRUE(std::filesystem::is_directory(dir / blocked / "inside"));
  }
  // Both blocked: the error names solution.json, whichever write failed first.
  const std::filesystem::path both = scratch_.fresh("blocked-both", true);
  std::filesystem::create_directories(both / "solution.json" / "inside");
  std::filesystem::create_directories(both / "trajectory.csv" / "inside");
  for (int run = 0; run < 5; ++run) {
    try {
      write(both, 2);
      ADD_FAILURE() << "wrote over both folders";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("solution.json"), std::string::npos) << e.what();
    }
  }
}

TEST_F(SolutionWriter, TheOutputReferenceNamesEveryKeyItWritesAndNoOther) {
  // The solved seed scene, then the same result with every optional part the writer has: a recovery's tries, the
  // seed rule, roomy spots, the polish, the arm search, a motion's message, and a failure.
  TaskOptions options = fixture_->options;
  TaskResult full = *result_;
  options.polish = 10;
  full.arm_search.solves = 2;
  full.strategy_rule = "seed: N^2 < L x B";
  full.roomy_spots = 0.1;
  full.attempts = {TaskAttempt{"as asked", "optimal", 0.0, false, 2, "move 2: blocked", 0.1},
                   TaskAttempt{"roomy spots", "optimal", 0.1, true, 4, "", 0.2}};
  ASSERT_FALSE(full.moves.empty());
  ASSERT_FALSE(full.moves.front().motions.empty());
  full.moves.front().motions.front().message = "kept half the margin";
  TaskResult failed = full;
  failed.solved = false;
  failed.failure = "move 1: no collision-free top-down grasp";
  failed.failed_move = 0;
  std::set<std::string> written;
  for (const TaskResult* r : {result_, &full, &failed}) {
    const nlohmann::json json = nlohmann::json::parse(solutionJson(*fixture_->robot, fixture_->scenario, options, *r));
    test::collectKeys(json, "", written);
  }
  const std::set<std::string> documented = test::documentedKeys(test::outputReference(), "## `solution.json`");
  ASSERT_GT(documented.size(), 50u) << "the reference's tables were not read";
  EXPECT_EQ(test::missingFrom(written, documented), "") << "written but not in docs/output-formats.md";
  EXPECT_EQ(test::missingFrom(documented, written), "") << "in docs/output-formats.md but never written";
}

}  // namespace
}  // namespace puma_blocks
