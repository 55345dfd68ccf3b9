#include "puma_blocks/trajectory/time_parameterization.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "joint_vector_math.h"
#include "polyline_blend.h"
#include "puma_blocks/common/input_error.h"
#include "phase_plane.h"
#include "rate_limits.h"

namespace puma_blocks {
namespace {

constexpr const char* kSource = "timeParameterize";
/// Consecutive waypoints closer than this (rad) are one waypoint: a zero-length segment takes no time.
constexpr double kDuplicateWaypoint = 1e-12;

struct JointLimits {
  JointVector velocity{};
  JointVector acceleration{};
};

std::string segmentName(const std::vector<PathSegment>& segments, std::size_t k) {
  std::string name = "segments[" + std::to_string(k) + "]";
  if (!segments[k].label.empty()) name += " ('" + segments[k].label + "')";
  return name;
}

void validateOptions(const TimingOptions& options) {
  if (!(std::isfinite(options.dt) && options.dt > 0.0))
    throw InputError(kSource, "options.dt", "expected a finite number > 0 (s)");
  if (!(std::isfinite(options.max_deviation) && options.max_deviation > 0.0))
    throw InputError(kSource, "options.max_deviation", "expected a finite number > 0 (rad)");
  if (!(options.max_interval_turn > 0.0 && options.max_interval_turn <= 0.16))
    throw InputError(kSource, "options.max_interval_turn", "expected a number in (0, 0.16] (rad)");
  if (!(std::isfinite(options.continuity_tolerance) && options.continuity_tolerance >= 0.0))
    throw InputError(kSource, "options.continuity_tolerance", "expected a finite number >= 0 (rad)");
}

// Throws unless `start` (of segment k) is within tolerance of `previous_end` (of segment k - 1).
void requireContinuity(const std::vector<PathSegment>& segments, std::size_t k, const JointVector& previous_end,
                       const JointVector& start, double tolerance) {
  double gap = 0.0;
  for (std::size_t i = 0; i < kDof; ++i) gap = std::max(gap, std::abs(start[i] - previous_end[i]));
  if (gap <= tolerance) return;
  std::ostringstream problem;
  problem << "starts " << gap << " rad (largest joint difference) from the end of segments[" << k - 1
          << "]; consecutive segments must meet (tolerance " << tolerance << " rad)";
  throw InputError(kSource, segmentName(segments, k), problem.str());
}

void appendLine(TimedPath& path, const std::shared_ptr<const LineCurve>& line, const JointLimits& limits) {
  const detail::RateLimits r = detail::lineRateLimits(line->bounds(), limits.velocity, limits.acceleration);
  const double length = r.moves() ? line->length() : 0.0;
  path.append(line, MotionProfile::transition(length, 0.0, 0.0, r.rate, r.accel));
}

// Rest-to-rest over s in [0, 1], each sampling interval timed with its own derivative bounds (constant
// bounds over the whole segment were measured 35-50 % slower on curved paths).
void appendFunction(TimedPath& path, const std::shared_ptr<const FunctionCurve>& curve, const JointLimits& limits) {
  if (!detail::moves(curve->bounds())) {
    path.append(curve, MotionProfile::cruise(0.0, 0.0));
    return;
  }
  const std::vector<DerivativeBounds>& intervals = curve->intervalBounds();
  const std::vector<double> rates = detail::restToRestNodeRates(
      intervals, curve->length() / static_cast<double>(intervals.size()), curve->bounds(), limits.velocity,
      limits.acceleration);
  path.append(curve, MotionProfile::fromNodeRates(curve->length(), rates));
}

// Where the pieces of a run went in time: per waypoint, the instant it is passed (no arc) or its arc's interval.
struct NodeTimes {
  std::vector<double> t0, t1;  // equal where the node has no arc
  std::vector<double> deviation;  // per node: of its arc, 0 if none
};

// Rounds the corners of the polyline (per-node deviations) and times it as one motion along the phase plane.
NodeTimes appendBlended(TimedPath& path, const std::vector<JointVector>& waypoints,
                        const std::vector<double>& deviation, const JointLimits& limits, double max_turn) {
  const detail::BlendedPolyline polyline = detail::blendPolyline(waypoints, deviation);
  const std::size_t n = polyline.full_lines.size();
  // The chain: line 0, arc 1, line 1, ..., line n - 1; lines squeezed to nothing between two arcs are left out.
  std::vector<std::shared_ptr<const PathCurve>> curves;
  std::vector<bool> stops;
  std::vector<std::size_t> arc_curve(n + 1, 0), line_curve(n, 0);
  for (std::size_t j = 0; j < n; ++j) {
    if (j > 0 && polyline.arcs[j]) {
      arc_curve[j] = curves.size();
      curves.push_back(polyline.arcs[j]);
      stops.push_back(false);
    }
    const auto& line = polyline.trimmed_lines[j];
    line_curve[j] = curves.size();
    if (line->length() <= kDuplicateWaypoint && polyline.arcs[j] && polyline.arcs[j + 1]) continue;
    curves.push_back(line);
    stops.push_back(polyline.stops[j] && !polyline.arcs[j]);
  }
  stops.push_back(true);
  const std::vector<MotionProfile> profiles =
      detail::timeCurveChain(curves, stops, limits.velocity, limits.acceleration, max_turn);
  std::vector<double> start(curves.size() + 1);
  for (std::size_t c = 0; c < curves.size(); ++c) {
    start[c] = path.duration();
    path.append(curves[c], profiles[c]);
  }
  start[curves.size()] = path.duration();

  NodeTimes times;
  times.t0.assign(n + 1, 0.0);
  times.t1.assign(n + 1, 0.0);
  times.deviation.assign(n + 1, 0.0);
  for (std::size_t k = 0; k <= n; ++k) {
    if (k > 0 && k < n && polyline.arcs[k]) {
      times.t0[k] = start[arc_curve[k]];
      times.t1[k] = start[arc_curve[k] + 1];
      times.deviation[k] = deviation[k];
    } else {
      // The node is passed where the line leaving it starts (or, for the last, where the path ends).
      times.t0[k] = times.t1[k] = k < n ? start[line_curve[k]] : start[curves.size()];
    }
  }
  return times;
}

// Times the linear segments [first, last] as one run: rest-to-rest per segment, or blended. Fills the times of
// each segment (arcs at its ends included) and the blends.
void appendLinearRun(TimedPath& path, const std::vector<PathSegment>& segments, std::size_t first, std::size_t last,
                     bool blend, const TimingOptions& options, const JointLimits& limits, Trajectory& out) {
  std::vector<JointVector> waypoints{segments[first].linear->from};
  std::vector<double> deviation{0.0};
  std::vector<std::size_t> end_node;  // per segment of the run: the waypoint it ends at
  for (std::size_t k = first; k <= last; ++k) {
    if (k > first)
      requireContinuity(segments, k, segments[k - 1].linear->to, segments[k].linear->from,
                        options.continuity_tolerance);
    const JointVector& to = segments[k].linear->to;
    const double wanted = segments[k].blend_deviation < 0.0 ? options.max_deviation : segments[k].blend_deviation;
    if ((detail::toEigen(to) - detail::toEigen(waypoints.back())).norm() > kDuplicateWaypoint) {
      waypoints.push_back(to);
      deviation.push_back(wanted);
    } else {
      deviation.back() = std::min(deviation.back(), wanted);
    }
    end_node.push_back(waypoints.size() - 1);
  }
  auto record = [&](const std::vector<double>& t0, const std::vector<double>& t1) {
    std::size_t from = 0;
    for (std::size_t k = first; k <= last; ++k) {
      const std::size_t to = end_node[k - first];
      out.segment_times[k] = {t0[from], t1[to]};
      from = to;
    }
  };
  if (waypoints.size() < 2) {
    // Nothing moves: keep a zero-duration piece so the span still has a configuration.
    path.append(std::make_shared<LineCurve>(waypoints.front(), waypoints.front()), MotionProfile::cruise(0.0, 0.0));
    const std::vector<double> t(1, path.duration());
    record(t, t);
    return;
  }
  if (blend && waypoints.size() > 2) {
    const NodeTimes times = appendBlended(path, waypoints, deviation, limits, options.max_interval_turn);
    record(times.t0, times.t1);
    for (std::size_t k = first; k < last; ++k) {
      const std::size_t node = end_node[k - first];
      if (times.deviation[node] > 0.0 && (k + 1 > last || end_node[k + 1 - first] != node))
        out.blends.push_back({static_cast<int>(k), times.t0[node], times.t1[node], times.deviation[node]});
    }
    return;
  }
  std::vector<double> t{path.duration()};
  for (std::size_t j = 0; j + 1 < waypoints.size(); ++j) {
    appendLine(path, std::make_shared<LineCurve>(waypoints[j], waypoints[j + 1]), limits);
    t.push_back(path.duration());
  }
  record(t, t);
}

// The last segment of the run starting at `first`: with blending, linear segments chained by
// rest_at_end = false; otherwise just `first`.
std::size_t runEnd(const std::vector<PathSegment>& segments, std::size_t first, bool blend) {
  std::size_t last = first;
  if (!blend || !segments[first].linear) return last;
  while (last + 1 < segments.size() && !segments[last].rest_at_end && segments[last + 1].linear) ++last;
  return last;
}

// Whether the run kept in `run` was made from segments[first .. last] as they are now.
bool sameRun(const std::vector<PathSegment>& segments, std::size_t first, std::size_t last,
             const std::vector<PathSegment::Line>& lines, const std::vector<double>& deviations,
             const std::vector<bool>& rests) {
  if (lines.size() != last - first + 1) return false;
  for (std::size_t k = first; k <= last; ++k) {
    const PathSegment& x = segments[k];
    const std::size_t i = k - first;
    if (!x.linear || x.linear->from != lines[i].from || x.linear->to != lines[i].to ||
        x.blend_deviation != deviations[i] || x.rest_at_end != rests[i])
      return false;
  }
  return true;
}

}  // namespace

struct SpanTimings::Run {
  bool kept = false;
  // What it was made from: segments[first .. first + lines.size() - 1].
  std::vector<PathSegment::Line> lines;
  std::vector<double> deviations;
  std::vector<bool> rests;
  // What it made, in times from the run's start.
  std::vector<TimedPath::Piece> pieces;
  std::vector<Trajectory::SegmentTime> times;
  std::vector<Trajectory::Blend> blends;
};

SpanTimings::SpanTimings() = default;
SpanTimings::~SpanTimings() = default;

void SpanTimings::timeRun(const std::vector<PathSegment>& segments, std::size_t first, std::size_t last,
                          const TimingOptions& options, const JointVector& velocity, const JointVector& acceleration) {
  const JointLimits limits{velocity, acceleration};
  // Timed on a path of its own from t = 0, so that a run taken from here later is the same to the bit.
  TimedPath own;
  Trajectory timing;  // the run's segment times and blends
  timing.segment_times.assign(last + 1, {});
  appendLinearRun(own, segments, first, last, options.blend, options, limits, timing);
  Run& run = runs_[first];
  run = Run{};
  run.kept = true;
  for (std::size_t k = first; k <= last; ++k) {
    run.lines.push_back(*segments[k].linear);
    run.deviations.push_back(segments[k].blend_deviation);
    run.rests.push_back(segments[k].rest_at_end);
    run.times.push_back(timing.segment_times[k]);
  }
  run.pieces = own.pieces();
  run.blends = std::move(timing.blends);
}

std::size_t SpanTimings::prepare(const std::vector<PathSegment>& segments, std::size_t from,
                                 const KinematicLimits& limits, const TimingOptions& options) {
  validateOptions(options);
  limits.validate("KinematicLimits");
  const JointVector velocity = limits.velocityLimits(), acceleration = limits.accelerationLimits();
  if (runs_.size() < segments.size()) runs_.resize(segments.size());
  while (from < segments.size()) {
    const std::size_t last = runEnd(segments, from, options.blend);
    // A run that reaches the end of what is known may go on in the segments still to come.
    if (last + 1 == segments.size() && !segments[last].rest_at_end) break;
    if (segments[from].linear) timeRun(segments, from, last, options, velocity, acceleration);
    from = last + 1;
  }
  return from;
}

void SpanTimings::retimeRun(const std::vector<PathSegment>& segments, std::size_t first, const KinematicLimits& limits,
                            const TimingOptions& options) {
  if (first >= runs_.size() || !runs_[first].kept)
    throw InputError(kSource, "retimeRun", "no run is kept at segment " + std::to_string(first));
  const std::size_t last = first + runs_[first].lines.size() - 1;
  timeRun(segments, first, last, options, limits.velocityLimits(), limits.accelerationLimits());
}

std::optional<std::size_t> SpanTimings::keptRun(std::size_t first, std::size_t last) const {
  // Runs are kept by their first segment; the one holding `first` starts there or before it.
  for (std::size_t f = std::min(first + 1, runs_.size()); f-- > 0;) {
    const Run& run = runs_[f];
    if (!run.kept) continue;
    if (f + run.lines.size() <= first) return std::nullopt;  // the run before `first` ends before it
    if (f + run.lines.size() > last) return f;
    return std::nullopt;  // it holds `first` but ends before `last`
  }
  return std::nullopt;
}

Trajectory SpanTimings::runTrajectory(std::size_t first, double dt) const {
  if (first >= runs_.size() || !runs_[first].kept)
    throw InputError(kSource, "runTrajectory", "no run is kept at segment " + std::to_string(first));
  const Run& run = runs_[first];
  auto path = std::make_shared<TimedPath>();
  for (const TimedPath::Piece& piece : run.pieces) path->append(piece.curve, piece.profile);
  Trajectory::Span span;
  span.t0 = 0.0;
  span.t1 = path->duration();
  span.first_segment = 0;
  span.last_segment = static_cast<int>(run.lines.size()) - 1;
  Trajectory out = sampleTrajectory(path, {span}, dt);
  out.segment_times = run.times;
  out.blends = run.blends;
  return out;
}

Trajectory timeParameterize(const std::vector<PathSegment>& segments, const KinematicLimits& limits,
                            const TimingOptions& options) {
  SpanTimings fresh;
  return timeParameterize(segments, limits, options, fresh);
}

std::vector<TrajectoryPoint> recycledStorage(SpanTimings& reuse) {
  std::vector<TrajectoryPoint> storage = std::move(reuse.storage_);
  reuse.storage_.clear();  // moved from: valid but unspecified
  return storage;
}

Trajectory timeParameterize(const std::vector<PathSegment>& segments, const KinematicLimits& limits,
                            const TimingOptions& options, SpanTimings& reuse, bool sample) {
  validateOptions(options);
  limits.validate("KinematicLimits");
  const JointLimits joint_limits{limits.velocityLimits(), limits.accelerationLimits()};
  reuse.reused_ = reuse.timed_ = 0;
  reuse.runs_.resize(segments.size());

  auto path = std::make_shared<TimedPath>();
  if (segments.empty()) {
    Trajectory empty;
    empty.path = path;
    return empty;
  }
  std::vector<Trajectory::Span> spans;
  Trajectory timing;  // collects the segment times and blends
  timing.segment_times.assign(segments.size(), {});
  JointVector previous_end{};
  for (std::size_t first = 0; first < segments.size();) {
    const std::size_t last = runEnd(segments, first, options.blend);
    Trajectory::Span span;
    span.t0 = path->duration();
    span.label = segments[first].label;
    span.move = segments[first].move;
    span.first_segment = static_cast<int>(first);
    span.last_segment = static_cast<int>(last);
    JointVector start{}, end{};
    if (segments[first].linear) {
      start = segments[first].linear->from;
      end = segments[last].linear->to;
      if (first > 0) requireContinuity(segments, first, previous_end, start, options.continuity_tolerance);
      SpanTimings::Run& run = reuse.runs_[first];
      if (run.kept && sameRun(segments, first, last, run.lines, run.deviations, run.rests)) {
        ++reuse.reused_;
      } else {
        ++reuse.timed_;
        reuse.timeRun(segments, first, last, options, joint_limits.velocity, joint_limits.acceleration);
      }
      for (const TimedPath::Piece& piece : run.pieces) path->append(piece.curve, piece.profile);
      for (std::size_t k = first; k <= last; ++k)
        timing.segment_times[k] = {span.t0 + run.times[k - first].t0, span.t0 + run.times[k - first].t1};
      for (Trajectory::Blend b : run.blends) {
        b.t0 += span.t0;
        b.t1 += span.t0;
        timing.blends.push_back(b);
      }
    } else {
      auto curve = std::make_shared<FunctionCurve>(segments[first].q, std::string(kSource) + ": " +
                                                                          segmentName(segments, first),
                                                   options.function_sampling);
      start = curve->at(0.0).q;
      end = curve->at(1.0).q;
      if (first > 0) requireContinuity(segments, first, previous_end, start, options.continuity_tolerance);
      const double t0 = path->duration();
      appendFunction(*path, curve, joint_limits);
      timing.segment_times[first] = {t0, path->duration()};
      reuse.runs_[first].kept = false;
    }
    span.t1 = path->duration();
    spans.push_back(span);
    previous_end = end;
    first = last + 1;
  }
  Trajectory out;
  if (sample) {
    out = sampleTrajectory(path, std::move(spans), options.dt, recycledStorage(reuse));
  } else {
    out.path = std::move(path);
    out.spans = std::move(spans);
  }
  out.segment_times = std::move(timing.segment_times);
  out.blends = std::move(timing.blends);
  return out;
}

}  // namespace puma_blocks
