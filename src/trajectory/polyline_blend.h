#pragma once
// Private: a joint-space polyline with its interior corners rounded by circular arcs of bounded
// deviation (Kunz & Stilman 2012), as geometry only; the timing is done by the caller.

#include <memory>
#include <vector>

#include "puma_blocks/common/types.h"
#include "puma_blocks/trajectory/arc_curve.h"
#include "puma_blocks/trajectory/line_curve.h"

namespace puma_blocks::detail {

/// \brief n lines between n + 1 nodes (the waypoints). Node k (0 < k < n) is either rounded by an arc, passed
/// straight (collinear lines), or a stop (a reversal, or a corner too tight to round). Nodes 0 and n are stops.
struct BlendedPolyline {
  /// The full segment between waypoints j and j + 1 (its direction gives the line's rate limits).
  std::vector<std::shared_ptr<const LineCurve>> full_lines;
  /// The part of segment j left between the arcs at its two ends (may have zero length).
  std::vector<std::shared_ptr<const LineCurve>> trimmed_lines;
  /// Per node: the arc rounding it, or null.
  std::vector<std::shared_ptr<const ArcCurve>> arcs;
  /// Per node: the arm must be at rest there.
  std::vector<bool> stops;
};

/// \brief Rounds the corners of `waypoints` (at least two, consecutive ones distinct) so that no point of
/// the path near node k is farther than `deviation[k]` (rad, Euclidean) from the polyline; a deviation <= 0
/// makes node k a stop. `deviation` has one entry per waypoint (the ends' are ignored). Each corner first takes
/// the blend length its deviation allows, up to the whole of both adjacent segments; where two corners want
/// more of a segment than it has, both are scaled down in proportion, so arcs never overlap and a corner with
/// a small deviation leaves its neighbour the rest of the segment.
BlendedPolyline blendPolyline(const std::vector<JointVector>& waypoints, const std::vector<double>& deviation);

}  // namespace puma_blocks::detail
