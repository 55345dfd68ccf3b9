// What `plan`, `check`, `fk` and `ik` print with --json, against docs/output-formats.md: each command's section
// names every key the command prints and no other (run through the real program, on the seed scene).

#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "output_reference.h"

namespace puma_blocks {
namespace {

using testing_support::runCli;

// The keys of the JSON every one of `runs` printed (each a command line), checked to be one object a run.
std::set<std::string> printedKeys(const std::vector<std::string>& runs, int expected_code) {
  std::set<std::string> keys;
  for (const std::string& args : runs) {
    const testing_support::CliRun r = runCli(args, "json_outputs");
    EXPECT_EQ(r.code, expected_code) << args << "\n" << r.err;
    const nlohmann::json json = nlohmann::json::parse(r.out, nullptr, false);
    EXPECT_TRUE(json.is_object()) << args << " printed: " << r.out;
    test::collectKeys(json, "", keys);
  }
  return keys;
}

void expectDocumented(const std::string& heading, const std::set<std::string>& printed) {
  const std::set<std::string> documented = test::documentedKeys(test::outputReference(), heading);
  ASSERT_FALSE(documented.empty()) << "no table under " << heading << " in docs/output-formats.md";
  EXPECT_EQ(test::missingFrom(printed, documented), "") << "printed but not under " << heading;
  EXPECT_EQ(test::missingFrom(documented, printed), "") << "under " << heading << " but never printed";
}

const std::string kScene = "scenarios/seed-5-two-stacks.yaml";

TEST(CliJsonOutputs, PlanPrintsWhatTheReferenceSays) {
  expectDocumented("### `plan --json`",
                   printedKeys({"plan " + kScene + " --from 0 90 -90 0 0 0 --to 60 60 -120 0 -30 0 --deg --json"}, 0));
}

TEST(CliJsonOutputs, CheckPrintsWhatTheReferenceSaysFreeOrColliding) {
  // Free, and with the forearm in the shelf (collisions listed).
  std::set<std::string> keys = printedKeys({"check " + kScene + " 0 60 -60 0 0 0 --deg --json"}, 0);
  for (const std::string& k : printedKeys({"check " + kScene + " 90 45 -100 0 -30 0 --deg --json"}, 1)) keys.insert(k);
  expectDocumented("### `check --json`", keys);
}

TEST(CliJsonOutputs, FkAndIkPrintWhatTheReferenceSays) {
  expectDocumented("### `fk --json`", printedKeys({"fk 0 0 0 0 0 0 --json", "fk 0 0 0 0 0 0 --frame tool --json"}, 0));
  expectDocumented("### `ik --json`", printedKeys({"ik 0.5 0.1 0.3 0 180 0 --deg --json"}, 0));
}

}  // namespace
}  // namespace puma_blocks
