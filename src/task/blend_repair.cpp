#include "puma_blocks/task/blend_repair.h"

#include <algorithm>

namespace puma_blocks {
namespace {

/// Below this (rad) a blend is not worth its arc: stop at the corner instead.
constexpr double kSmallestDeviation = 1e-3;

}  // namespace

const Trajectory::Blend* blendAt(const Trajectory& trajectory, double t, double slack) {
  const Trajectory::Blend* best = nullptr;
  double best_gap = 0.0;
  for (const Trajectory::Blend& b : trajectory.blends) {
    const double gap = t < b.t0 ? b.t0 - t : t > b.t1 ? t - b.t1 : 0.0;
    if (gap <= slack && (best == nullptr || gap < best_gap)) {
      best = &b;
      best_gap = gap;
    }
  }
  return best;
}

void roundLess(const Trajectory::Blend& blend, std::vector<PathSegment>& segments) {
  double& deviation = segments[static_cast<std::size_t>(blend.segment)].blend_deviation;
  deviation = 0.25 * blend.deviation;
  if (deviation < kSmallestDeviation) deviation = 0.0;
}

BlendRepair timeWithBlendRepair(std::vector<PathSegment>& segments, const KinematicLimits& limits,
                                const TimingOptions& options,
                                const std::function<std::vector<double>(const Trajectory&, const std::vector<int>&)>& check,
                                int max_rounds, SpanTimings* prepared, bool check_unsampled) {
  BlendRepair out;
  std::vector<int> changed(segments.size());
  for (std::size_t k = 0; k < segments.size(); ++k) changed[k] = static_cast<int>(k);
  SpanTimings own;
  SpanTimings& reuse = prepared != nullptr ? *prepared : own;  // each round re-times only the runs it changed
  // The last round's trajectory, sampled whole where the check was given it unsampled.
  const auto finish = [&] {
    if (check_unsampled) sampleWhole(out.trajectory, options.dt, recycledStorage(reuse));
  };
  for (;;) {
    reuse.recycle(std::move(out.trajectory));  // the last round's samples: their memory is faulted in already
    out.trajectory = timeParameterize(segments, limits, options, reuse, !check_unsampled);
    ++out.rounds;
    out.collisions = check(out.trajectory, changed);
    if (out.collisions.empty() || !options.blend || out.rounds > max_rounds) {
      finish();
      return out;
    }
    std::vector<int> reduced;  // each corner once a round
    for (double t : out.collisions) {
      const Trajectory::Blend* blend = blendAt(out.trajectory, t, options.dt);
      if (blend == nullptr || std::find(reduced.begin(), reduced.end(), blend->segment) != reduced.end()) continue;
      roundLess(*blend, segments);
      reduced.push_back(blend->segment);
    }
    if (reduced.empty()) {
      finish();
      return out;
    }
    out.reduced += static_cast<int>(reduced.size());
    changed = reduced;
  }
}

}  // namespace puma_blocks
