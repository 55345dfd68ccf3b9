#pragma once
// A transfer's vertices moved, joint by joint, to where its blended timing is shortest. The planner and the
// shortcuts shorten the path in joint space; the time the arm takes depends instead on the slowest joint's travel
// and on how fast each corner can be rounded, so the shortest path is not the fastest one.

#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "puma_blocks/common/types.h"
#include "puma_blocks/trajectory/kinematic_limits.h"
#include "puma_blocks/trajectory/path_segment.h"
#include "puma_blocks/trajectory/time_parameterization.h"

namespace puma_blocks {

/// \brief Settings of polishForTime(). Plain values with defaults.
struct TimePolishOptions {
  int evaluations = 400;                              ///< timings of candidate paths, at most (0: none)
  std::vector<double> steps{0.16, 0.08, 0.04, 0.02};  ///< rad: the pattern search's steps, coarse to fine
  double min_gain = 1e-4;                             ///< s: a move must shorten the span by more than this
};

/// \brief What polishForTime() did.
struct TimePolishResult {
  double saved_s = 0.0;  ///< s taken off the span's duration (0: path unchanged)
  int timings = 0;       ///< candidate paths timed
};

/// \brief Shortens the time of a transfer: a pattern search moves `path`'s interior vertices (first and last
/// kept) a step at a time, in one joint or in two of the first three, and keeps each move that shortens the
/// blended duration of the span `before` + path + `after` (timeParameterize with `timing`; at rest at the span's
/// two ends) and whose two edges and the blend arcs it changed are valid motions on `si`. `before` and `after`
/// (linear segments, or empty) are what the transfer is timed with: the tool lines it runs on from and into.
/// Deterministic.
TimePolishResult polishForTime(const ompl::base::SpaceInformation& si, std::vector<JointVector>& path,
                               const std::vector<PathSegment>& before, const std::vector<PathSegment>& after,
                               const KinematicLimits& limits, const TimingOptions& timing,
                               const TimePolishOptions& options = TimePolishOptions{});

}  // namespace puma_blocks
