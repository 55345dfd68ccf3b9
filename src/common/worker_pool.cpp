#include "puma_blocks/common/worker_pool.h"

#include "puma_blocks/common/process_heap.h"

namespace puma_blocks {

WorkerPool& WorkerPool::shared() {
  static WorkerPool pool;
  return pool;
}

// Room for every worker from the start: a worker's thread must never be left running because its slot could not be
// allocated.
WorkerPool::WorkerPool() { workers_.reserve(kMaxWorkers); }

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  for (const auto& w : workers_) w->wake.notify_one();
  for (const auto& w : workers_) w->thread.join();
}

std::optional<WorkerPool::Ticket> WorkerPool::tryStart(std::function<void()> task) {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::size_t index = 0;
  while (index < workers_.size() && workers_[index]->busy) ++index;
  if (index == workers_.size()) {
    if (workers_.size() >= kMaxWorkers) return std::nullopt;
    auto worker = std::make_unique<Worker>();
    Worker& w = *worker;
    // Started under the lock: the new thread's loop waits for it, and so sees the task set below.
    w.thread = std::thread([this, &w] { loop(w); });
    workers_.push_back(std::move(worker));
  }
  Worker& w = *workers_[index];
  w.task = std::move(task);
  w.busy = true;
  const Ticket ticket{index, ++w.started};
  w.wake.notify_one();
  return ticket;
}

void WorkerPool::wait(const Ticket& ticket) {
  std::unique_lock<std::mutex> lock(mutex_);
  const Worker& w = *workers_[ticket.worker];
  done_.wait(lock, [&] { return w.finished >= ticket.number; });
}

std::size_t WorkerPool::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return workers_.size();
}

void WorkerPool::loop(Worker& w) {
  adviseThreadArena();
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    w.wake.wait(lock, [&] { return stop_ || w.task != nullptr; });
    if (w.task == nullptr) return;  // stopped
    const std::function<void()> task = std::move(w.task);
    w.task = nullptr;
    lock.unlock();
    task();
    lock.lock();
    // Idle again before anyone learns the task is done, so that a caller's next tryStart finds this worker.
    w.busy = false;
    ++w.finished;
    done_.notify_all();
  }
}

}  // namespace puma_blocks
