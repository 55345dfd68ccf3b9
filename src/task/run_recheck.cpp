#include "puma_blocks/task/run_recheck.h"

#include <utility>

namespace puma_blocks {

RunRecheck::RunRecheck(const RecheckOptions& options, double dt) : options_(options), dt_(dt) {}

void RunRecheck::add(std::size_t segments, std::shared_ptr<const CollisionChecker> checker,
                     std::optional<MeasureSpec> measure) {
  motions_.push_back(Motion{segments_, segments_ + segments, std::move(checker), std::move(measure)});
  results_.emplace_back();
  measures_.emplace_back();
  segments_ += segments;
}

void RunRecheck::check(const SpanTimings& timings, std::size_t timed_until) {
  for (; next_ < motions_.size() && motions_[next_].end <= timed_until; ++next_) {
    const Motion& m = motions_[next_];
    if (m.first == m.end || (!m.checker && !m.measure)) continue;
    const std::optional<std::size_t> run = timings.keptRun(m.first, m.end - 1);
    if (!run) continue;
    if (run_first_ != run) {
      run_ = timings.runTrajectory(*run, dt_);
      run_first_ = run;
    }
    if (m.checker) {
      const auto [a, b] = sampleCover(run_, run_.segment_times[m.first - *run].t0, run_.segment_times[m.end - 1 - *run].t1);
      results_[next_] = recheckTrajectory(*m.checker, run_, a, b, options_);
    }
    if (m.measure) measures_[next_] = measureOnRun(*m.measure, run_, *run, m.first, m.end);
  }
}

}  // namespace puma_blocks
