// `puma-blocks bench` as a user runs it: its log read by OMPL's own ompl_benchmark_statistics into the database
// Planner Arena reads (one row per run), the same runs with threads and with shards merged, named queries, and
// bad input.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <ompl/config.h>

#include "cli_runner.h"
#include "scratch_dir.h"

namespace puma_blocks {
namespace {

using testing_support::readFile;
using testing_support::runCli;
namespace fs = std::filesystem;

std::string tempDir(const std::string& name) {
  static const testing_support::ScratchDir scratch("bench");
  return scratch.fresh(name, true).string();
}

struct Shell {
  int code = -1;
  std::string out;
};

Shell shell(const std::string& command) {
  Shell r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) r.out.append(buffer, n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// OMPL's script, through Debian's Python (the one with its dependencies).
Shell statistics(const std::string& args) {
  return shell("/usr/bin/python3 /usr/bin/ompl_benchmark_statistics " + args);
}

// Rows of an SQL query on a database, one line each, columns joined by '|'.
std::vector<std::string> sql(const std::string& db, const std::string& query) {
  const Shell r = shell("/usr/bin/python3 -c 'import sqlite3, sys; "
                        "[print(\"|\".join(map(str, row))) for row in sqlite3.connect(sys.argv[1]).execute(sys.argv[2])]' '" +
                        db + "' \"" + query + "\"");
  EXPECT_EQ(r.code, 0) << r.out;
  std::vector<std::string> lines;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The columns of a run that depend on its seed only (not on the wall clock), keyed by planner and run index.
const char* const kRunContent =
    "SELECT p.name || ':' || r.run_index, r.solved, r.run_seed, r.status, r.valid_checks, r.motion_checks, "
    "r.graph_states, r.solution_length, r.simplified_solution_length, r.solution_difference "
    "FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id ORDER BY p.name, r.run_index";

std::map<std::string, std::string> runsByKey(const std::string& db) {
  std::map<std::string, std::string> out;
  for (const std::string& row : sql(db, kRunContent)) out[row.substr(0, row.find('|'))] = row;
  return out;
}

const std::string kBench = "bench scenarios/seed-3-scattered.yaml --planners rrt,rrtconnect --runs 3 --query home "
                           "--time-limit 20";

TEST(CliBench, ItsLogLoadsIntoOmplsDatabaseWithOneRowPerRun) {
  const std::string dir = tempDir("log");
  const auto r = runCli(kBench + " --out '" + dir + "/home.log'", "bench_log");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("geometric_RRTConnect"), std::string::npos) << r.out;
  // stderr is not a terminal here: progress comes as plain lines.
  EXPECT_NE(r.err.find("6/6 runs done, 0 left"), std::string::npos) << r.err;
  const Shell loaded = statistics("'" + dir + "/home.log' -d '" + dir + "/home.db'");
  ASSERT_EQ(loaded.code, 0) << loaded.out;
  const std::string db = dir + "/home.db";
  EXPECT_EQ(sql(db, "SELECT COUNT(*) FROM runs"), std::vector<std::string>{"6"});
  EXPECT_EQ(sql(db, "SELECT p.name, COUNT(*) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
                    "GROUP BY p.name ORDER BY p.name"),
            (std::vector<std::string>{"geometric_RRT|3", "geometric_RRTConnect|3"}));
  EXPECT_EQ(sql(db, "SELECT query, scenario, seed, shard, runcount FROM experiments"),
            std::vector<std::string>{"home|seed-3-scattered|1|1/1|3"});
  // The version OMPL's log line leaves empty on Debian (OMPL_VERSION is ""), from the numeric macros.
  const std::string version = std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
                              std::to_string(OMPL_PATCH_VERSION);
  EXPECT_EQ(readFile(dir + "/home.log").rfind("OMPL version " + version + "\n", 0), 0u) << "the log's first line";
  EXPECT_EQ(sql(db, "SELECT version FROM experiments"), std::vector<std::string>{"OMPL " + version});
  // Every run has its time, memory, outcome, checks and remaining distance; solved ones their path length.
  EXPECT_EQ(sql(db, "SELECT COUNT(*) FROM runs WHERE time > 0 AND memory IS NOT NULL AND solved IN (0, 1) AND "
                    "valid_checks > 0 AND motion_checks > 0 AND solution_difference >= 0"),
            std::vector<std::string>{"6"});
  EXPECT_EQ(sql(db, "SELECT COUNT(*) FROM runs WHERE solved = 1 AND NOT solution_length > 0"),
            std::vector<std::string>{"0"});
  // The planner's solve() alone lies inside the run's time, which also holds OMPL's termination thread.
  EXPECT_EQ(sql(db, "SELECT COUNT(*) FROM runs WHERE solve_time > 0 AND solve_time <= time"),
            std::vector<std::string>{"6"});
  EXPECT_EQ(sql(db, "SELECT GROUP_CONCAT(DISTINCT run_index) FROM (SELECT run_index FROM runs ORDER BY run_index)"),
            std::vector<std::string>{"0,1,2"});
  for (const auto& entry : fs::directory_iterator(dir))  // no OMPL .console files, no temporaries
    EXPECT_TRUE(entry.path().extension() == ".log" || entry.path().extension() == ".db") << entry.path();
}

TEST(CliBench, ThreadsAndShardsGiveTheSameRuns) {
  const std::string dir = tempDir("same");
  ASSERT_EQ(runCli(kBench + " --quiet --out '" + dir + "/one.log'", "bench_one").code, 0);
  ASSERT_EQ(runCli(kBench + " --quiet --threads 2 --out '" + dir + "/two.log'", "bench_two").code, 0);
  const auto s1 = runCli(kBench + " --quiet --shard 1/2 --out '" + dir + "/shard1.log'", "bench_s1");
  const auto s2 = runCli(kBench + " --quiet --shard 2/2 --out '" + dir + "/shard2.log'", "bench_s2");
  ASSERT_EQ(s1.code, 0) << s1.err;
  ASSERT_EQ(s2.code, 0) << s2.err;
  ASSERT_EQ(statistics("'" + dir + "/one.log' -d '" + dir + "/one.db'").code, 0);
  ASSERT_EQ(statistics("'" + dir + "/two.log' -d '" + dir + "/two.db'").code, 0);
  // The documented merge: shard logs appended into one database.
  ASSERT_EQ(statistics("'" + dir + "/shard1.log' -d '" + dir + "/shards.db'").code, 0);
  ASSERT_EQ(statistics("-a '" + dir + "/shard2.log' -d '" + dir + "/shards.db'").code, 0);
  EXPECT_EQ(sql(dir + "/shards.db", "SELECT COUNT(*) FROM experiments"), std::vector<std::string>{"2"});

  const auto one = runsByKey(dir + "/one.db"), two = runsByKey(dir + "/two.db"), shards = runsByKey(dir + "/shards.db");
  ASSERT_EQ(one.size(), 6u);
  ASSERT_EQ(two.size(), 6u);
  ASSERT_EQ(shards.size(), 6u);  // disjoint slices that together are the whole sweep
  // A run that hit the time limit on a loaded machine stopped wherever it was; runs that finished are compared.
  int compared = 0;
  for (const auto& [key, row] : one) {
    if (row.compare(key.size(), 3, "|1|") != 0) continue;  // the second column: solved
    ++compared;
    EXPECT_EQ(row, two.at(key));
    EXPECT_EQ(row, shards.at(key));
  }
  EXPECT_GE(compared, 4);
}

TEST(CliBench, NamedQueriesAreListedAndOneQueryWritesExactlyTheFileNamed) {
  const std::string dir = tempDir("named");
  std::string yaml = readFile(std::string(PUMA_BLOCKS_SOURCE_DIR) + "/scenarios/seed-3-scattered.yaml");
  yaml = yaml.substr(0, yaml.find("goal:"));  // no goal: no task to solve, only the named query
  yaml += "queries:\n  - {name: reach, from_deg: [0, 90, -90, 0, 0, 0], to_deg: [30, 70, -110, 0, 20, 0]}\n";
  std::ofstream(dir + "/named.yaml") << yaml;
  const auto list = runCli("bench '" + dir + "/named.yaml' --list", "bench_list");
  ASSERT_EQ(list.code, 0) << list.err;
  EXPECT_EQ(list.out, "reach\n");
  const auto r = runCli("bench '" + dir + "/named.yaml' --planners rrtconnect --runs 2 --quiet --out '" + dir +
                            "/reach.log'", "bench_named");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/reach.log"));
  ASSERT_EQ(statistics("'" + dir + "/reach.log' -d '" + dir + "/reach.db'").code, 0);
  EXPECT_EQ(sql(dir + "/reach.db", "SELECT query, COUNT(*) FROM runs JOIN experiments e ON experimentid = e.id"),
            std::vector<std::string>{"reach|2"});
  // Several queries: one log per query, FILE.QUERY.log.
  const auto list_task = runCli("bench scenarios/seed-3-scattered.yaml --list", "bench_list_task");
  ASSERT_EQ(list_task.code, 0) << list_task.err;
  EXPECT_NE(list_task.out.find("move1-transfer-to-place\n"), std::string::npos) << list_task.out;
  EXPECT_NE(list_task.out.find("home\n"), std::string::npos) << list_task.out;
}

TEST(CliBench, BadInputExitsTwoAndSaysWhatWasExpected) {
  const std::string s = "bench scenarios/seed-3-scattered.yaml ";
  const auto planner = runCli(s + "--planners rrt,nosuch", "bench_bad1");
  EXPECT_EQ(planner.code, 2);
  EXPECT_NE(planner.err.find("rrtconnect"), std::string::npos) << planner.err;
  const auto query = runCli(s + "--query nosuch --runs 1", "bench_bad2");
  EXPECT_EQ(query.code, 2);
  EXPECT_NE(query.err.find("move1-transfer-to-pick"), std::string::npos) << query.err;
  for (const char* bad : {"--shard 3/2", "--shard 0/2", "--shard 1/0", "--shard x", "--runs 0", "--runs -3",
                          "--threads 0", "--time-limit 0", "--planners ,", "--planners rrt,rrt"})
    EXPECT_EQ(runCli(s + bad, "bench_bad3").code, 2) << bad;
  EXPECT_EQ(runCli("bench", "bench_bad4").code, 2);
  EXPECT_EQ(runCli("bench scenarios/does-not-exist.yaml", "bench_bad5").code, 2);
  EXPECT_EQ(runCli(s + "--runs 1 --query home --out /proc/no-such-dir/x.log", "bench_bad6").code, 2);
}

// Starts `bench ARGS --out LOG` (stderr to LOG.stderr), waits until its stderr shows `marker` (at once when empty)
// and then `wait` more, sends SIGINT, and returns its exit status: -1 when it did not stop within a minute (a bound
// against a hang, not a speed measurement), -4 when the marker did not appear within two minutes.
int interruptBench(const std::vector<std::string>& args, const std::string& log, const std::string& marker,
                   std::chrono::seconds wait) {
  const std::string err = log + ".stderr";
  const pid_t pid = fork();
  if (pid < 0) return -2;
  if (pid == 0) {
    if (chdir(PUMA_BLOCKS_SOURCE_DIR) != 0) _exit(126);
    const int devnull = open("/dev/null", O_WRONLY);
    const int errfd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(devnull, STDOUT_FILENO);
    dup2(errfd, STDERR_FILENO);
    std::vector<const char*> argv{PUMA_BLOCKS_CLI, "bench"};
    for (const std::string& a : args) argv.push_back(a.c_str());
    for (const char* a : {"--out", log.c_str()}) argv.push_back(a);
    argv.push_back(nullptr);
    execv(PUMA_BLOCKS_CLI, const_cast<char* const*>(argv.data()));
    _exit(127);
  }
  bool seen = marker.empty();
  for (int i = 0; i < 1200 && !seen; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    seen = readFile(err).find(marker) != std::string::npos;
  }
  if (seen) std::this_thread::sleep_for(wait);
  kill(pid, SIGINT);
  int status = 0;
  bool exited = false;
  for (int i = 0; i < 3000 && !exited; ++i) {
    exited = waitpid(pid, &status, WNOHANG) == pid;
    if (!exited) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (!exited) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return -1;
  }
  fs::remove(err);
  if (!seen) return -4;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -3;
}

TEST(CliBench, CtrlCBeforeAnyRunEndsExitsWithInterruptedAndWritesNothing) {
  const std::string dir = tempDir("cancel");
  // A sweep of hours: RRT* (an optimizing planner, which runs to its time limit) with 30 s a run on every
  // transfer; the task solve takes about a second, then the runs, none of which can end within 3 s.
  const int code = interruptBench({"scenarios/seed-5-two-stacks.yaml", "--planners", "rrtstar", "--runs", "50",
                                   "--time-limit", "30", "--quiet"},
                                  dir + "/all.log", "", std::chrono::seconds(3));
  ASSERT_NE(code, -1) << "bench did not stop within a minute of Ctrl-C";
  EXPECT_EQ(code, 130);
  EXPECT_TRUE(fs::is_empty(dir)) << "no run was complete: nothing is written";
}

TEST(CliBench, CtrlCKeepsTheRunsCompletedInAWholeLog) {
  const std::string dir = tempDir("cancel_keep");
  const std::string log = dir + "/home.log";
  // Thousands of short runs (RRTConnect on the `home` query), interrupted a second after the progress line says
  // the first is done (plain lines on a pipe): some complete before the interruption, not all.
  const int code = interruptBench({"scenarios/seed-5-two-stacks.yaml", "--planners", "rrtconnect", "--query", "home",
                                   "--runs", "100000", "--time-limit", "5"},
                                  log, "runs done", std::chrono::seconds(1));
  ASSERT_NE(code, -1) << "bench did not stop within a minute of Ctrl-C";
  ASSERT_NE(code, -4) << "bench reported no completed run within two minutes";
  EXPECT_EQ(code, 130);
  ASSERT_TRUE(fs::exists(log)) << "the runs completed are kept";
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string(), "home.log") << "a temporary file was left";
  const std::string db = dir + "/home.db";
  const Shell st = statistics("'" + log + "' -d '" + db + "'");
  ASSERT_EQ(st.code, 0) << st.out;
  const std::vector<std::string> rows = sql(db, "SELECT COUNT(*), MIN(run_index), MAX(run_index) FROM runs");
  ASSERT_EQ(rows.size(), 1u);
  const long count = std::stol(rows[0].substr(0, rows[0].find('|')));
  EXPECT_GT(count, 0);
  EXPECT_LT(count, 100000);
  // The runs kept are the first ones, without a gap: a run is taken in index order and only completed ones count
  // (single thread).
  EXPECT_EQ(rows[0], std::to_string(count) + "|0|" + std::to_string(count - 1));
}

}  // namespace
}  // namespace puma_blocks
