#pragma once
// Blended timing that never hands back a colliding trajectory: blends leave the checked polyline, so every
// corner whose arc a check finds colliding is rounded less (down to a stop) and the path timed again.

#include <functional>
#include <vector>

#include "puma_blocks/trajectory/kinematic_limits.h"
#include "puma_blocks/trajectory/path_segment.h"
#include "puma_blocks/trajectory/time_parameterization.h"
#include "puma_blocks/trajectory/trajectory.h"

namespace puma_blocks {

/// \brief What timeWithBlendRepair() did.
struct BlendRepair {
  Trajectory trajectory;       ///< the last timing
  std::vector<double> collisions;  ///< times of the colliding states the last check found (empty: free)
  int reduced = 0;             ///< corners made smaller (a corner reduced twice counts twice)
  int rounds = 0;              ///< timings made
};

/// \brief The blend whose arc holds `t`, or the nearest one within `slack` of it (a colliding state found between
/// two samples may lie just outside the arc's interval); null where none is that near.
const Trajectory::Blend* blendAt(const Trajectory& trajectory, double t, double slack);

/// \brief Rounds the corner of `blend` less, as each round of timeWithBlendRepair() does: a quarter of the deviation
/// it was built with, and a stop (0) below 1e-3 rad. `blend.segment` indexes `segments`.
void roundLess(const Trajectory::Blend& blend, std::vector<PathSegment>& segments);

/// \brief Times `segments` with `options`, checks the result with `check` (the times of colliding states it
/// finds, empty when free; its second argument lists the segments whose corner changed since the last check, all
/// of them the first time, so that a caller may skip the spans whose geometry is the same), and while a collision lies on a blend arc (within one sample period of it) sets that
/// corner's PathSegment::blend_deviation to a quarter of what it was (0, a stop, below 1e-3 rad) and times again,
/// at most `max_rounds` times. A collision off every arc (the polyline itself) ends the loop: the caller reports
/// it. `segments` is left with the deviations used last. Without blending it times and checks once.
/// `prepared`, if given, holds runs of `segments` timed ahead (SpanTimings::prepare, BackgroundTiming) and is
/// used for the rounds' reuse; the answer is the same with or without it.
/// With `check_unsampled`, `check` is given each round's trajectory without its samples (path, spans, segment
/// times and blends) and samples what it checks itself (sampleWindow): only the last round's trajectory is
/// sampled whole, for the result. The answer is the same either way.
BlendRepair timeWithBlendRepair(std::vector<PathSegment>& segments, const KinematicLimits& limits,
                                const TimingOptions& options,
                                const std::function<std::vector<double>(const Trajectory&, const std::vector<int>&)>& check,
                                int max_rounds = 64, SpanTimings* prepared = nullptr, bool check_unsampled = false);

}  // namespace puma_blocks
