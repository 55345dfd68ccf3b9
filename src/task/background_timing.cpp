#include "puma_blocks/task/background_timing.h"

#include <system_error>
#include <utility>

namespace puma_blocks {

BackgroundTiming::BackgroundTiming(const KinematicLimits& limits, const TimingOptions& options,
                                   std::optional<RecheckOptions> recheck, bool repair_blends)
    : limits_(limits), options_(options), timings_(std::make_unique<SpanTimings>()), repair_(repair_blends) {
  if (recheck) recheck_.emplace(*recheck, options.dt);
  // On a worker of the process's pool. Where none is free, nothing is timed ahead: the task times it all itself,
  // to the same answer.
  try {
    ticket_ = WorkerPool::shared().tryStart([this] { work(); });
  } catch (const std::system_error&) {
  }
}

BackgroundTiming::~BackgroundTiming() { finish(); }

void BackgroundTiming::add(const std::vector<PathSegment>& segments, std::shared_ptr<const CollisionChecker> checker,
                           std::optional<MeasureSpec> measure) {
  if (!ticket_) return;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    incoming_.insert(incoming_.end(), segments.begin(), segments.end());
    incoming_motions_.push_back(Incoming{segments.size(), std::move(checker), std::move(measure)});
  }
  wake_.notify_one();
}

std::unique_ptr<SpanTimings> BackgroundTiming::finish() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  if (!ticket_) return nullptr;
  WorkerPool::shared().wait(*ticket_);
  ticket_.reset();
  return std::move(timings_);
}

std::vector<std::optional<RecheckResult>> BackgroundTiming::checks() const {
  if (!recheck_) return {};
  return recheck_->results();
}

std::vector<double> BackgroundTiming::deviations() const {
  std::vector<double> out;
  out.reserve(segments_.size());
  for (const PathSegment& s : segments_) out.push_back(s.blend_deviation);
  return out;
}

std::vector<std::optional<MotionMeasures>> BackgroundTiming::measures() const {
  if (!recheck_) return {};
  return recheck_->measures();
}

void BackgroundTiming::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || !incoming_.empty(); });
    if (incoming_.empty()) return;  // stopped, and everything added is timed
    for (PathSegment& s : incoming_) segments_.push_back(std::move(s));
    incoming_.clear();
    std::vector<Incoming> motions;
    motions.swap(incoming_motions_);
    lock.unlock();
    try {
      if (recheck_)
        for (Incoming& m : motions) recheck_->add(m.segments, std::move(m.checker), std::move(m.measure));
      from_ = timings_->prepare(segments_, from_, limits_, options_);
      if (recheck_ && repair_) {
        RunRecheck::Repair repair{segments_, limits_, options_};
        recheck_->check(*timings_, from_, repair);
        reduced_ += repair.reduced;
      } else if (recheck_) {
        recheck_->check(*timings_, from_);
      }
    } catch (...) {
      // Segments that do not time (they do not meet, say) are the caller's to report: its own timing meets
      // them and throws. The runs timed before them stay good; the motions not re-checked are the caller's.
      lock.lock();
      return;
    }
    lock.lock();
  }
}

}  // namespace puma_blocks
