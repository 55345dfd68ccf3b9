#pragma once
// A task's motions timed on another thread (a worker of the process's pool) while the task plans the next ones.

#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/common/worker_pool.h"
#include "puma_blocks/task/run_recheck.h"
#include "puma_blocks/trajectory/kinematic_limits.h"
#include "puma_blocks/trajectory/path_segment.h"
#include "puma_blocks/trajectory/time_parameterization.h"

namespace puma_blocks {

/// \brief Times the runs of a task's segments (SpanTimings::prepare) on a pool worker as the task hands
/// them over, motion by motion, so that the timing after planning finds most runs done and only assembles them;
/// with `recheck`, re-checks there too each motion whose run is timed, and measures those given what to measure with
/// (RunRecheck).
/// What it times is what timeParameterize() would make of the same segments, to the bit: the trajectory does not
/// depend on whether, or how far, it got (nor on whether a worker was free: where none is, nothing is timed
/// ahead and finish() gives nullptr). With `repair_blends` (and a re-check) it also repairs each run's blends there
/// (RunRecheck::Repair): the segments it was given then time as deviations() says. Not copyable; the destructor
/// stops it and waits for the worker.
class BackgroundTiming {
 public:
  /// `recheck`: re-check each motion on its run (sampled every options.dt), for checks() to hand over.
  /// `repair_blends`: round less, run by run, the corners whose arcs a re-check finds colliding.
  BackgroundTiming(const KinematicLimits& limits, const TimingOptions& options,
                   std::optional<RecheckOptions> recheck = std::nullopt, bool repair_blends = false);
  ~BackgroundTiming();
  BackgroundTiming(const BackgroundTiming&) = delete;
  BackgroundTiming& operator=(const BackgroundTiming&) = delete;

  /// Appends the segments of the next motion (in the order the task will time them) and, to re-check it on, its
  /// scene (null: not re-checked), and what to measure it with (none: not measured; both need `recheck`).
  void add(const std::vector<PathSegment>& segments, std::shared_ptr<const CollisionChecker> checker = nullptr,
           std::optional<MeasureSpec> measure = std::nullopt);
  /// Lets the thread time (and re-check) what was added (the caller would have to wait for that anyway), stops it
  /// and hands over what it timed, for timeParameterize() of the segments in the order they were added. Empty
  /// (nullptr) after the first call, or when no worker ran it.
  std::unique_ptr<SpanTimings> finish();
  /// After finish() gave its timings: the re-checks, per motion in the order added (RunRecheck::results).
  std::vector<std::optional<RecheckResult>> checks() const;
  /// After finish() gave its timings: the measures, per motion in the order added (RunRecheck::measures).
  std::vector<std::optional<MotionMeasures>> measures() const;
  /// After finish() gave its timings: the blend deviation of each segment it was given, as the repair left it (the
  /// given ones without `repair_blends`; empty when nothing was timed ahead).
  std::vector<double> deviations() const;
  /// After finish() gave its timings: the corners the repair rounded less (a corner rounded twice counts twice).
  int blendsReduced() const { return reduced_; }

 private:
  void work();

  const KinematicLimits limits_;
  const TimingOptions options_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<PathSegment> incoming_;  // added, not yet taken by the thread (guarded by mutex_)
  // The motions added and not yet taken: their segment counts, scenes and measures (guarded by mutex_).
  struct Incoming {
    std::size_t segments = 0;
    std::shared_ptr<const CollisionChecker> checker;
    std::optional<MeasureSpec> measure;
  };
  std::vector<Incoming> incoming_motions_;
  bool stop_ = false;                  // guarded by mutex_
  std::vector<PathSegment> segments_;  // the thread's own
  std::size_t from_ = 0;               // the first segment of the first run not yet timed
  std::unique_ptr<SpanTimings> timings_;
  std::optional<RunRecheck> recheck_;  // the thread's own
  const bool repair_;
  int reduced_ = 0;                    // the thread's own
  std::optional<WorkerPool::Ticket> ticket_;  // the pool's worker running work(); none when no worker was free
};

}  // namespace puma_blocks
