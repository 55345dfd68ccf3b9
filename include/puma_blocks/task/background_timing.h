#pragma once
// A task's motions timed on another thread (a worker of the process's pool) while the task plans the next ones.

#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "puma_blocks/common/worker_pool.h"
#include "puma_blocks/trajectory/kinematic_limits.h"
#include "puma_blocks/trajectory/path_segment.h"
#include "puma_blocks/trajectory/time_parameterization.h"

namespace puma_blocks {

/// \brief Times the runs of a task's segments (SpanTimings::prepare) on a pool worker as the task hands
/// them over, motion by motion, so that the timing after planning finds most runs done and only assembles them.
/// What it times is what timeParameterize() would make of the same segments, to the bit: the trajectory does not
/// depend on whether, or how far, it got (nor on whether a worker was free: where none is, nothing is timed
/// ahead and finish() gives nullptr). Not copyable; the destructor stops it and waits for the worker.
class BackgroundTiming {
 public:
  BackgroundTiming(const KinematicLimits& limits, const TimingOptions& options);
  ~BackgroundTiming();
  BackgroundTiming(const BackgroundTiming&) = delete;
  BackgroundTiming& operator=(const BackgroundTiming&) = delete;

  /// Appends the segments of the next motion (in the order the task will time them).
  void add(const std::vector<PathSegment>& segments);
  /// Lets the thread time what was added (the caller would have to wait for that timing anyway), stops it and
  /// hands over what it timed, for timeParameterize() of the segments in the order they were added. Empty
  /// (nullptr) after the first call, or when no worker ran it.
  std::unique_ptr<SpanTimings> finish();

 private:
  void work();

  const KinematicLimits limits_;
  const TimingOptions options_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<PathSegment> incoming_;  // added, not yet taken by the thread (guarded by mutex_)
  bool stop_ = false;                  // guarded by mutex_
  std::vector<PathSegment> segments_;  // the thread's own
  std::size_t from_ = 0;               // the first segment of the first run not yet timed
  std::unique_ptr<SpanTimings> timings_;
  std::optional<WorkerPool::Ticket> ticket_;  // the pool's worker running work(); none when no worker was free
};

}  // namespace puma_blocks
