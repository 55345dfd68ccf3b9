// `puma-blocks solve` and `plan` as a user runs them: exit codes, the files written (whole, byte-identical
// for the same seed apart from wall-clock fields), and bad input.

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "puma_blocks/common/data_paths.h"
#include "scratch_dir.h"

namespace puma_blocks {
namespace {

using testing_support::readFile;
using testing_support::runCli;
namespace fs = std::filesystem;

std::string tempDir(const std::string& name) {
  static const testing_support::ScratchDir scratch("cli_solve");
  return scratch.fresh(name, false).string();  // solve --out makes it
}

// solution.json without its wall-clock fields.
nlohmann::json withoutTimes(nlohmann::json j) {
  j.erase("timing");
  for (auto& m : j["moves"]) {
    m.erase("planning_time_s");
    for (auto& x : m["motions"]) x.erase("planning_time_s");
  }
  return j;
}

// Also with another number of threads: the re-check and the clearances split the motions among them.
TEST(CliSolve, WritesTheSolutionAndTrajectoryIdenticallyForTheSameSeedWithAnyThreads) {
  const std::string a = tempDir("solve_a"), b = tempDir("solve_b");
  const std::string solve = "solve scenarios/seed-5-two-stacks.yaml --seed 3 --quiet";
  const auto ra = runCli(solve + " --threads 1 --out '" + a + "'", "solve_a");
  const auto rb = runCli(solve + " --threads 3 --out '" + b + "'", "solve_b");
  ASSERT_EQ(ra.code, 0) << ra.out << ra.err;
  ASSERT_EQ(rb.code, 0) << rb.out << rb.err;
  EXPECT_EQ(readFile(a + "/trajectory.csv"), readFile(b + "/trajectory.csv"));
  const auto ja = nlohmann::json::parse(readFile(a + "/solution.json"));
  const auto jb = nlohmann::json::parse(readFile(b + "/solution.json"));
  EXPECT_EQ(withoutTimes(ja), withoutTimes(jb));
  EXPECT_EQ(ja["status"], "solved");
  EXPECT_EQ(ja["planner"], "rrtconnect");
  EXPECT_EQ(ja["moves"].size(), 8u);
  for (const char* key : {"scenario", "strategy", "seed", "moves", "final", "trajectory", "timing"})
    EXPECT_TRUE(ja.contains(key)) << key;
  EXPECT_EQ(ja["trajectory"]["joint_names"].size(), 6u);
  EXPECT_GT(ja["trajectory"]["points"].size(), 100u);
  // No temporary files left beside the outputs.
  for (const auto& entry : fs::directory_iterator(a)) EXPECT_EQ(entry.path().filename().string().rfind('.', 0), std::string::npos);
}

// solve embeds its solution.json in the page unparsed (SolutionCheck::Trusted); `view`, which checks the file,
// must then write the very same page for it.
TEST(CliSolve, ThePageIsTheOneViewWritesForTheSolutionFile) {
  if (!fs::exists(dataPath("viewer/node_modules/three/package.json"))) GTEST_SKIP() << "three.js is not installed";
  const std::string out = tempDir("solve_html");
  const auto solved = runCli("solve scenarios/seed-5-two-stacks.yaml --quiet --out '" + out + "' --html '" + out +
                                 "/solve.html'", "solve_html");
  ASSERT_EQ(solved.code, 0) << solved.out << solved.err;
  const auto viewed = runCli("view '" + out + "/solution.json' -o '" + out + "/view.html'", "view_html");
  ASSERT_EQ(viewed.code, 0) << viewed.out << viewed.err;
  const std::string page = readFile(out + "/solve.html");
  EXPECT_EQ(page, readFile(out + "/view.html"));
  const std::string open = "<script type=\"application/json\" id=\"puma-data\">";
  const std::size_t begin = page.find(open) + open.size();
  const auto data = nlohmann::json::parse(page.substr(begin, page.find("</script>", begin) - begin));
  EXPECT_EQ(data["solution"], nlohmann::json::parse(readFile(out + "/solution.json")));
}

// Beside the wall one transfer of near-wall (seed 1) is the planner's when it is planned once: solution.json says
// of every transfer how its path was made and how many runs were compared, and the fallback attempts give that
// one four (--fallback-attempts, 4 by default) and nothing else more than one.
TEST(CliSolve, EachTransferSaysHowManyRunsWereComparedAndThePlannersGetFour) {
  const auto transfers = [](const nlohmann::json& solution) {
    std::vector<std::pair<std::string, int>> out;  // method, planner runs
    for (const auto& move : solution["moves"])
      for (const auto& m : move["motions"])
        if (m.contains("method")) out.emplace_back(m["method"].get<std::string>(), m["planner_runs"].get<int>());
    return out;
  };
  std::vector<std::vector<std::pair<std::string, int>>> runs;
  for (const char* fallback : {"1", "4"}) {
    const std::string dir = tempDir(std::string("fallback_") + fallback);
    const auto r = runCli("solve scenarios/near-wall.yaml --quiet --fallback-attempts " + std::string(fallback) +
                              " --out '" + dir + "'",
                          "fallback");
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    runs.push_back(transfers(nlohmann::json::parse(readFile(dir + "/solution.json"))));
    ASSERT_FALSE(runs.back().empty());
  }
  int planner = 0;
  for (const auto& [method, n] : runs[0]) {
    EXPECT_EQ(n, 1) << method;
    planner += method == "planner";
  }
  ASSERT_GT(planner, 0) << "near-wall planned no transfer with the planner: the test shows nothing";
  int four = 0;
  for (const auto& [method, n] : runs[1]) {
    EXPECT_TRUE(n == 1 || n == 4) << method << " " << n;
    if (n == 4) ++four;
    else EXPECT_NE(method, "planner") << "a planner's path compared over one run";
  }
  EXPECT_GT(four, 0);
}

TEST(CliSolve, BadInputExitsTwoAndWritesNothing) {
  const std::string out = tempDir("solve_bad");
  EXPECT_EQ(runCli("solve scenarios/seed-5-two-stacks.yaml --strategy fastest --out '" + out + "'").code, 2);
  EXPECT_EQ(runCli("solve scenarios/seed-5-two-stacks.yaml --planner nosuch --out '" + out + "'").code, 2);
  EXPECT_EQ(runCli("solve scenarios/seed-5-two-stacks.yaml --param nosuch=1 --out '" + out + "'").code, 2);
  EXPECT_EQ(runCli("solve scenarios/seed-5-two-stacks.yaml --time-limit 0 --out '" + out + "'").code, 2);
  EXPECT_EQ(runCli("solve scenarios/does-not-exist.yaml --out '" + out + "'").code, 2);
  EXPECT_EQ(runCli("solve").code, 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(runCli("solve scenarios/seed-5-two-stacks.yaml --quiet --out /proc/no-such-dir").code, 2);
}

TEST(CliSolve, ANotSolvedTaskExitsOneAndSaysWhichMove) {
  const std::string out = tempDir("solve_fail");
  const auto r = runCli("solve scenarios/seed-5-two-stacks.yaml --time-limit 0.000001 --quiet --out '" + out + "'");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("move"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(readFile(out + "/solution.json"));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_TRUE(j["failure"].contains("reason"));
}

TEST(CliPlan, SameSeedSamePathAndExitCodes) {
  const std::string q_from = "--from 0 90 -90 0 0 0 --deg";
  const std::string q_to = "--to 85.289 49.510 -176.221 0 -53.289 -94.711";
  const auto a = runCli("plan scenarios/seed-5-two-stacks.yaml " + q_from + " " + q_to + " --seed 5 --json");
  const auto b = runCli("plan scenarios/seed-5-two-stacks.yaml " + q_from + " " + q_to + " --seed 5 --json");
  ASSERT_EQ(a.code, 0) << a.err;
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(ja["path"].dump(), jb["path"].dump());
  EXPECT_EQ(ja["status"], "exact");
  // Goal through the table: bad input (2). Unknown planner: 2, with the list of valid names.
  EXPECT_EQ(runCli("plan scenarios/seed-5-two-stacks.yaml " + q_from + " --to 70 10 -150 0 0 0").code, 2);
  const auto bad = runCli("plan scenarios/seed-5-two-stacks.yaml " + q_from + " " + q_to + " --planner nosuch");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("rrtconnect"), std::string::npos) << bad.err;
  EXPECT_EQ(runCli("plan scenarios/seed-5-two-stacks.yaml " + q_from + " --to 0 500 0 0 0 0").code, 2);
  // A microsecond is not enough: not solved (1).
  EXPECT_EQ(runCli("plan scenarios/seed-5-two-stacks.yaml " + q_from + " " + q_to + " --time-limit 0.000001").code, 1);
}

// OMPL's names for a planner work where ours do, on the command line and in a scenario; a planner or parameter the
// scenario file gets wrong is that file's error, naming it and the field.
TEST(CliPlan, TakesOmplsPlannerNamesAndBlamesTheScenarioFileForItsOwn) {
  const std::string query = "--from 0 90 -90 0 0 0 --deg --to 85.289 49.510 -176.221 0 -53.289 -94.711 --seed 5 --json";
  const auto ours = runCli("plan scenarios/seed-5-two-stacks.yaml " + query + " --planner rrtconnect");
  const auto omplName = runCli("plan scenarios/seed-5-two-stacks.yaml " + query + " --planner RRTConnect");
  ASSERT_EQ(ours.code, 0) << ours.err;
  ASSERT_EQ(omplName.code, 0) << omplName.err;
  EXPECT_EQ(nlohmann::json::parse(omplName.out)["planner"], "rrtconnect");
  EXPECT_EQ(nlohmann::json::parse(ours.out)["path"].dump(), nlohmann::json::parse(omplName.out)["path"].dump());

  std::string text = readFile(dataPath("scenarios/seed-5-two-stacks.yaml"));
  const std::string planning = "planning: {planner: rrtconnect,";
  const std::size_t at = text.find(planning);
  ASSERT_NE(at, std::string::npos);
  const auto withPlanning = [&](const std::string& name, const std::string& replacement) {
    static const testing_support::ScratchDir scratch("cli_planner_names");
    const std::string path = scratch.fresh(name, false).string();
    std::string changed = text;
    changed.replace(at, planning.size(), replacement);
    std::ofstream(path) << changed;
    return path;
  };
  const std::string kpiece = withPlanning("kpiece.yaml", "planning: {planner: geometric_KPIECE1,");
  const auto viaFile = runCli("plan '" + kpiece + "' " + query);
  ASSERT_EQ(viaFile.code, 0) << viaFile.err;
  EXPECT_EQ(nlohmann::json::parse(viaFile.out)["planner"], "kpiece");

  const std::string typo = withPlanning("typo.yaml", "planning: {planner: rrtconect,");
  const auto bad = runCli("plan '" + typo + "' " + query);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find(typo + ": planning.planner: unknown planner 'rrtconect'"), std::string::npos) << bad.err;
  const std::string param = withPlanning("param.yaml", "planning: {params: {rnage: 0.5}, planner: rrtconnect,");
  const auto badParam = runCli("plan '" + param + "' " + query);
  EXPECT_EQ(badParam.code, 2);
  EXPECT_NE(badParam.err.find(param + ": planning.params.rnage: planner 'RRTConnect' has no parameter 'rnage'"),
            std::string::npos)
      << badParam.err;
}

// The attempts run side by side on --threads and are gathered in order: the same path on one thread or three.
TEST(CliPlan, AttemptsGiveTheSamePathOnAnyNumberOfThreads) {
  const std::string query = "plan scenarios/seed-5-two-stacks.yaml --deg --from 85.289334 49.510059 -176.220683 0 "
                            "-53.289376 -94.710666 --to 124.931443 45.608419 -168.993444 0 -56.614975 -55.068557 "
                            "--seed 2 --attempts 4 --json";
  const auto one = runCli(query + " --threads 1", "plan_threads_1");
  const auto three = runCli(query + " --threads 3", "plan_threads_3");
  ASSERT_EQ(one.code, 0) << one.err;
  ASSERT_EQ(three.code, 0) << three.err;
  const auto j1 = nlohmann::json::parse(one.out), j3 = nlohmann::json::parse(three.out);
  EXPECT_EQ(j1["path"].dump(), j3["path"].dump());
  EXPECT_EQ(j1["validity_checks"], j3["validity_checks"]);
  EXPECT_EQ(runCli(query + " --threads -1", "plan_threads_bad").code, 2);
}

TEST(CliPlan, NoSimplifyKeepsThePlannersRawPath) {
  // The across-the-wall query (tests/planning_queries.h), whose raw paths have detours to cut.
  const std::string query = "plan scenarios/seed-5-two-stacks.yaml --deg --from 85.289334 49.510059 -176.220683 0 "
                            "-53.289376 -94.710666 --to 124.931443 45.608419 -168.993444 0 -56.614975 -55.068557 "
                            "--seed 1 --json";
  const auto simplified = runCli(query);
  const auto raw = runCli(query + " --no-simplify");
  ASSERT_EQ(simplified.code, 0) << simplified.err;
  ASSERT_EQ(raw.code, 0) << raw.err;
  const auto js = nlohmann::json::parse(simplified.out), jr = nlohmann::json::parse(raw.out);
  EXPECT_EQ(jr["simplify_time_s"], 0.0);
  EXPECT_GT(js["simplify_time_s"].get<double>(), 0.0);
  // The same search (same seed), so the raw path is the one the simplifier started from: never shorter.
  EXPECT_GT(jr["waypoints"].size(), js["waypoints"].size());
  EXPECT_GT(jr["path_length"].get<double>(), js["path_length"].get<double>());
}

}  // namespace
}  // namespace puma_blocks
