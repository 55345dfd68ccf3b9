// Ctrl-C during a long solve: the process stops at the planner's next check, exits 130 and writes nothing.
// The solve below would otherwise run for minutes (RRT* uses its whole 30 s budget on every transfer).

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "puma_blocks/common/cancellation.h"

namespace {

namespace fs = std::filesystem;

struct Finished {
  bool exited = false;
  int status = 0;
};

// Polls for the child's end for up to `bound` (a hang guard, not a speed measurement); kills it after.
Finished waitWithBound(pid_t pid, std::chrono::seconds bound) {
  const auto deadline = std::chrono::steady_clock::now() + bound;
  Finished f;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &f.status, WNOHANG) == pid) {
      f.exited = true;
      return f;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &f.status, 0);
  return f;
}

TEST(CancelCli, SigintStopsSolveAndWritesNothing) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("puma_blocks_cancel_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string out = (dir / "out").string(), html = (dir / "view.html").string();
  const std::string scenario = std::string(PUMA_BLOCKS_SOURCE_DIR) + "/scenarios/seed-5-two-stacks.yaml";

  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(PUMA_BLOCKS_CLI, PUMA_BLOCKS_CLI, "solve", scenario.c_str(), "--planner", "rrtstar", "--planner-only", "--time-limit", "30",
          "--out", out.c_str(), "--html", html.c_str(), "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Let it load the scene and enter the first transfer's planning.
  std::this_thread::sleep_for(std::chrono::seconds(3));
  ASSERT_EQ(kill(pid, SIGINT), 0);
  // 20 s bound: far below the uninterrupted run (>= 30 s per transfer), far above a prompt stop (~0.1 s).
  const Finished f = waitWithBound(pid, std::chrono::seconds(20));
  ASSERT_TRUE(f.exited) << "solve did not stop after SIGINT";
  ASSERT_TRUE(WIFEXITED(f.status)) << "solve died from a signal instead of stopping cleanly";
  EXPECT_EQ(WEXITSTATUS(f.status), 130);
  EXPECT_FALSE(fs::exists(out + "/solution.json"));
  EXPECT_FALSE(fs::exists(out + "/trajectory.csv"));
  EXPECT_FALSE(fs::exists(html));
  // No temporary file of an atomic write left either.
  if (fs::exists(out))
    for (const auto& entry : fs::directory_iterator(out)) ADD_FAILURE() << "left behind: " << entry.path();
  fs::remove_all(dir);
}

TEST(Cancellation, FlagSetAndCleared) {
  puma_blocks::clearCancel();
  EXPECT_FALSE(puma_blocks::cancelRequested());
  puma_blocks::requestCancel();
  EXPECT_TRUE(puma_blocks::cancelRequested());
  puma_blocks::clearCancel();
  EXPECT_FALSE(puma_blocks::cancelRequested());
}

}  // namespace
