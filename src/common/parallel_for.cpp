#include "puma_blocks/common/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>
#include <vector>

#include "puma_blocks/common/worker_pool.h"

namespace puma_blocks {

unsigned defaultThreads() noexcept {
  // Read once: std::thread::hardware_concurrency() reads a file under /sys each time (about 6 us here).
  static const unsigned threads = std::clamp(std::thread::hardware_concurrency(), 1u, kMaxThreads);
  return threads;
}

void parallelFor(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& work) {
  if (threads == 0) threads = defaultThreads();
  const std::size_t count = std::min<std::size_t>(threads, n);
  if (count <= 1) {  // no thread started for one piece, or for one thread
    for (std::size_t i = 0; i < n; ++i) work(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_lock;
  const auto run = [&] {
    for (std::size_t i = next++; i < n && !failed.load(); i = next++) {
      try {
        work(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_lock);
        if (!failed.exchange(true)) error = std::current_exception();
      }
    }
  };
  // Helpers from the process's pool; where it has none to spare, the threads that have one do the rest.
  WorkerPool& pool = WorkerPool::shared();
  std::vector<WorkerPool::Ticket> helpers;
  helpers.reserve(count - 1);
  for (std::size_t t = 1; t < count; ++t) {
    std::optional<WorkerPool::Ticket> ticket;
    try {
      ticket = pool.tryStart(run);
    } catch (const std::system_error&) {  // no more threads to be had
    }
    if (!ticket) break;
    helpers.push_back(*ticket);
  }
  run();
  for (const WorkerPool::Ticket& t : helpers) pool.wait(t);
  if (error) std::rethrow_exception(error);
}

}  // namespace puma_blocks
