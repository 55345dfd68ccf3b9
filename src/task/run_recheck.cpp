#include "puma_blocks/task/run_recheck.h"

#include <algorithm>
#include <utility>

#include "puma_blocks/task/blend_repair.h"

namespace puma_blocks {
namespace {

// As many rounds as timeWithBlendRepair() makes at most.
constexpr int kMaxRepairRounds = 64;

}  // namespace

RunRecheck::RunRecheck(const RecheckOptions& options, double dt) : options_(options), dt_(dt) {}

void RunRecheck::add(std::size_t segments, std::shared_ptr<const CollisionChecker> checker,
                     std::optional<MeasureSpec> measure) {
  motions_.push_back(Motion{segments_, segments_ + segments, std::move(checker), std::move(measure)});
  results_.emplace_back();
  measures_.emplace_back();
  segments_ += segments;
}

void RunRecheck::check(const SpanTimings& timings, std::size_t timed_until) {
  checkUpTo(nullptr, timings, timed_until, nullptr);
}

void RunRecheck::check(SpanTimings& timings, std::size_t timed_until, Repair& repair) {
  checkUpTo(&timings, timings, timed_until, repair.options.blend ? &repair : nullptr);
}

void RunRecheck::checkUpTo(SpanTimings* retime, const SpanTimings& timings, std::size_t timed_until, Repair* repair) {
  while (next_ < motions_.size() && motions_[next_].end <= timed_until) {
    const Motion& m = motions_[next_];
    const std::optional<std::size_t> run =
        m.first == m.end || (!m.checker && !m.measure) ? std::nullopt : timings.keptRun(m.first, m.end - 1);
    if (!run) {
      ++next_;
      continue;
    }
    const std::size_t end = runMotionsEnd(timings, *run, next_, timed_until);
    checkRun(timings, *run, next_, end);
    // The run's own rounds: a corner rounded less changes no other run (each is timed from rest or a tool line).
    for (int round = 0; repair && round < kMaxRepairRounds && roundCollidingCorners(next_, end, *repair); ++round) {
      retime->retimeRun(repair->segments, *run, repair->limits, repair->options);
      run_first_.reset();
      checkRun(timings, *run, next_, end);
    }
    next_ = end;
  }
}

std::size_t RunRecheck::runMotionsEnd(const SpanTimings& timings, std::size_t run, std::size_t begin,
                                      std::size_t timed_until) const {
  std::size_t end = begin + 1;
  for (; end < motions_.size() && motions_[end].end <= timed_until; ++end) {
    const Motion& m = motions_[end];
    // A motion without segments belongs where the segment after it does.
    const std::size_t last = m.first == m.end ? m.first : m.end - 1;
    if (last >= timed_until || timings.keptRun(m.first, last) != run) break;
  }
  return end;
}

void RunRecheck::checkRun(const SpanTimings& timings, std::size_t run, std::size_t begin, std::size_t end) {
  if (run_first_ != run) {
    run_ = timings.runTrajectory(run, dt_);
    run_first_ = run;
  }
  for (std::size_t k = begin; k < end; ++k) {
    const Motion& m = motions_[k];
    if (m.first == m.end) continue;
    if (m.checker) {
      const auto [a, b] = sampleCover(run_, run_.segment_times[m.first - run].t0, run_.segment_times[m.end - 1 - run].t1);
      RecheckResult r = recheckTrajectory(*m.checker, run_, a, b, options_);
      if (results_[k]) {  // an earlier round's checks count too
        r.exact_checks += results_[k]->exact_checks;
        r.bounds += results_[k]->bounds;
      }
      results_[k] = r;
    }
    if (m.measure) measures_[k] = measureOnRun(*m.measure, run_, run, m.first, m.end);
  }
}

bool RunRecheck::roundCollidingCorners(std::size_t begin, std::size_t end, Repair& repair) {
  std::vector<int> rounded;  // each corner once a round
  for (std::size_t k = begin; k < end; ++k) {
    const std::optional<RecheckResult>& r = results_[k];
    if (!r || r->valid) continue;
    const Trajectory::Blend* blend = blendAt(run_, r->t, repair.options.dt);
    if (blend == nullptr || std::find(rounded.begin(), rounded.end(), blend->segment) != rounded.end()) continue;
    roundLess(*blend, repair.segments);
    rounded.push_back(blend->segment);
  }
  repair.reduced += static_cast<int>(rounded.size());
  return !rounded.empty();
}

}  // namespace puma_blocks
