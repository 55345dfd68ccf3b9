// WorkerPool: tasks run at once on a free worker or not at all, workers are reused, tasks may start tasks.
// scripts/sanitize runs this file under ThreadSanitizer (suite "Concurrency").

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "puma_blocks/common/parallel_for.h"
#include "puma_blocks/common/worker_pool.h"

namespace puma_blocks {
namespace {

// Holds tasks until opened.
class Gate {
 public:
  void pass() {
    std::unique_lock<std::mutex> lock(mutex_);
    ++waiting_;
    changed_.notify_all();
    changed_.wait(lock, [&] { return open_; });
  }
  void awaitWaiting(int n) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return waiting_ >= n; });
  }
  void open() {
    const std::lock_guard<std::mutex> lock(mutex_);
    open_ = true;
    changed_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  int waiting_ = 0;
  bool open_ = false;
};

TEST(Concurrency, WorkerPoolRunsATaskAndReusesTheIdleWorker) {
  WorkerPool pool;
  EXPECT_EQ(pool.size(), 0u);
  for (int round = 0; round < 50; ++round) {
    std::atomic<int> ran{0};
    const std::optional<WorkerPool::Ticket> ticket = pool.tryStart([&] { ++ran; });
    ASSERT_TRUE(ticket.has_value());
    pool.wait(*ticket);
    EXPECT_EQ(ran.load(), 1) << "round " << round;
  }
  // Each task was done before the next was started: one worker served them all.
  EXPECT_EQ(pool.size(), 1u);
}

TEST(Concurrency, WorkerPoolRefusesATaskWhenEveryWorkerIsBusy) {
  WorkerPool pool;
  Gate gate;
  std::vector<WorkerPool::Ticket> tickets;
  for (std::size_t k = 0; k < WorkerPool::kMaxWorkers; ++k) {
    const std::optional<WorkerPool::Ticket> ticket = pool.tryStart([&] { gate.pass(); });
    ASSERT_TRUE(ticket.has_value()) << "task " << k;
    tickets.push_back(*ticket);
  }
  gate.awaitWaiting(static_cast<int>(WorkerPool::kMaxWorkers));
  bool ran = false;
  EXPECT_FALSE(pool.tryStart([&] { ran = true; }).has_value());
  gate.open();
  for (const WorkerPool::Ticket& t : tickets) pool.wait(t);
  EXPECT_FALSE(ran);
  EXPECT_EQ(pool.size(), WorkerPool::kMaxWorkers);
  // Free again: the next task runs.
  const std::optional<WorkerPool::Ticket> again = pool.tryStart([&] { ran = true; });
  ASSERT_TRUE(again.has_value());
  pool.wait(*again);
  EXPECT_TRUE(ran);
}

// parallelFor inside parallelFor, more deeply than the pool has workers for: the callers do the work the pool
// cannot take, so every index runs once and nothing waits forever.
TEST(Concurrency, ParallelForsNestedBeyondThePoolsWorkersCallEveryIndexOnce) {
  constexpr std::size_t kOuter = 6, kInner = 40;
  std::vector<std::atomic<int>> calls(kOuter * kOuter * kInner);
  for (auto& c : calls) c = 0;
  parallelFor(kOuter, 4, [&](std::size_t i) {
    parallelFor(kOuter, 4, [&](std::size_t j) {
      parallelFor(kInner, 4, [&](std::size_t k) { ++calls[(i * kOuter + j) * kInner + k]; });
    });
  });
  for (std::size_t i = 0; i < calls.size(); ++i) EXPECT_EQ(calls[i].load(), 1) << "index " << i;
  EXPECT_LE(WorkerPool::shared().size(), WorkerPool::kMaxWorkers);
}

}  // namespace
}  // namespace puma_blocks
