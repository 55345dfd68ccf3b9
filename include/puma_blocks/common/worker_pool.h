#pragma once
// Threads kept for the whole process and lent out a task at a time. Starting a thread here costs about 50 us, and
// its stack's pages fault in again each time (glibc gives a finished thread's stack back to the kernel): some
// 150 us for a thread that touches 64 KiB, against a solve of a few tens of milliseconds with half a dozen
// parallel steps. A pooled worker keeps its stack.

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace puma_blocks {

/// \brief A few threads that run one task each at a time, started as they are first needed and joined at exit.
///
/// tryStart never queues: a task runs at once on an idle worker (or a new one), or not at all, so a caller that
/// does the work itself when refused (parallelFor) cannot wait on a task that is not running, even when tasks
/// start tasks. Thread safety: every member may be called from any thread, tasks included.
class WorkerPool {
 public:
  /// Workers at most: enough for parallelFor's kMaxThreads - 1 helpers on two nested levels (the arm search
  /// solves in parallel, and each solve re-checks in parallel) with a background timing each.
  static constexpr std::size_t kMaxWorkers = 12;

  /// A task started by tryStart; wait for it before anything it uses goes away.
  struct Ticket {
    std::size_t worker = 0;    ///< the worker running it
    std::uint64_t number = 0;  ///< the worker's count of tasks once this one is started
  };

  /// The process's pool.
  static WorkerPool& shared();

  WorkerPool();
  /// Joins the workers (none may be running a task then).
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Runs `task` on an idle worker, starting one while fewer than kMaxWorkers exist. Returns nullopt, and runs
  /// nothing, when all are busy. `task` must not throw. \throws std::system_error when a thread cannot start.
  std::optional<Ticket> tryStart(std::function<void()> task);
  /// Returns once the ticket's task has finished.
  void wait(const Ticket& ticket);
  /// Workers started so far.
  std::size_t size() const;

 private:
  struct Worker {
    std::function<void()> task;  // set while busy, until the worker takes it
    bool busy = false;
    std::uint64_t started = 0, finished = 0;
    std::condition_variable wake;
    std::thread thread;
  };
  void loop(Worker& worker);

  mutable std::mutex mutex_;
  std::condition_variable done_;  // a worker finished a task
  std::vector<std::unique_ptr<Worker>> workers_;
  bool stop_ = false;
};

}  // namespace puma_blocks
