#pragma once
// The geometric input of time parameterisation: a sequence of joint-space path segments, each a
// curve q(s), s in [0, 1], produced by the task layer (planned transfers and straight tool moves).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "puma_blocks/common/types.h"

namespace puma_blocks {

/// \brief One segment of a joint path: q(s) for s in [0, 1], rad.
///
/// Two kinds: a straight joint-space line (set `linear`, made by linearSegment(); timed exactly from its
/// end points) or any callable (functionSegment(), e.g. inverse kinematics of a straight tool line on one
/// branch; its derivative bounds are estimated by sampling, see TimingOptions). q must be continuous and,
/// for good timing, twice differentiable; consecutive segments must meet (end of one = start of next).
/// A plain value; a callable with shared state must be safe to call from the thread that times it.
struct PathSegment {
  /// End points of a straight joint-space segment.
  struct Line {
    JointVector from{};
    JointVector to{};
  };

  /// q(s), s in [0, 1]. For a linear segment it interpolates `linear` (and is not called by the timing).
  std::function<JointVector(double)> q;
  /// Free text carried into Trajectory::Span (e.g. "transfer", "descend").
  std::string label;
  /// Index of the task move this segment belongs to, carried into Trajectory::Span; -1 if none.
  int move = -1;
  /// Set for a straight joint-space segment.
  std::optional<Line> linear;
  /// If false and TimingOptions::blend is on, the arm need not stop at the end of this segment: the corner
  /// with the next (linear) segment may be blended. Ignored without blending (every segment is then
  /// rest-to-rest). polylineSegments() clears it on every segment but the last.
  bool rest_at_end = true;
  /// With blending: the largest deviation (rad, Euclidean joint-space distance from the polyline) of the arc
  /// that rounds the corner at this segment's end; negative: TimingOptions::max_deviation; 0: stop there.
  double blend_deviation = -1.0;
};

/// \brief A straight joint-space segment from `from` to `to`.
PathSegment linearSegment(const JointVector& from, const JointVector& to, const std::string& label = "",
                          int move = -1);

/// \brief A segment given by a callable q(s), s in [0, 1].
PathSegment functionSegment(std::function<JointVector(double)> q, const std::string& label = "", int move = -1);

/// \brief The straight segments between consecutive waypoints (waypoints.size() - 1 of them, none for
/// fewer than two waypoints), all with `label` and `move`; every segment but the last has
/// rest_at_end = false, so that a blending time parameterisation may round the interior corners.
std::vector<PathSegment> polylineSegments(const std::vector<JointVector>& waypoints, const std::string& label = "",
                                          int move = -1);

}  // namespace puma_blocks
