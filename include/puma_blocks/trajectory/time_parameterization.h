#pragma once
// Time parameterisation of a task's joint path under per-joint velocity and acceleration limits.

#include <memory>
#include <optional>
#include <vector>

#include "puma_blocks/trajectory/function_curve.h"
#include "puma_blocks/trajectory/kinematic_limits.h"
#include "puma_blocks/trajectory/path_segment.h"
#include "puma_blocks/trajectory/trajectory.h"

namespace puma_blocks {

/// \brief Settings of timeParameterize(). Plain values with defaults.
struct TimingOptions {
  /// Sample period of Trajectory::points, s (> 0).
  double dt = 0.02;
  /// Round the interior corners of polyline runs (segments with rest_at_end = false followed by a linear
  /// segment) with circular arcs instead of stopping at them. Off by default: the blended path leaves the
  /// (collision-checked) polyline, so the caller must re-check it (samplePath()).
  bool blend = false;
  /// Largest Euclidean joint-space distance of a blended path from its polyline, rad (> 0).
  double max_deviation = 0.05;
  /// How derivative bounds of function segments are estimated.
  FunctionSampling function_sampling{};
  /// Largest allowed gap between the end of a segment and the start of the next, rad (per joint).
  double continuity_tolerance = 1e-6;
  /// With blending: the largest turn of one phase-plane interval on an arc, rad, in (0, 0.16] (a grid four times
  /// coarser than the default already loses a corner's rate on some paths of seed-5). The limits are kept at
  /// the intervals' ends and may be passed in between by about turn^2 / 8 of their value, which the 0.2 % the arcs
  /// are timed below them absorbs up to the default 0.04. A coarser grid times faster, a little slower and not
  /// within the limits: for estimates only (polishForTime screens its candidates so).
  double max_interval_turn = 0.04;
};

/// \brief Times `segments` so that no joint exceeds its velocity or acceleration limit, velocities are
/// continuous, and the arm is at rest at the start and end of every span.
///
/// Without blending every segment is traversed rest-to-rest along its own parameter. A linear segment gets
/// the time-optimal trapezoidal (or, for a short move, triangular) profile, its rate and acceleration limits
/// exact from its direction u: |qd_i| = |u_i| sigma_dot <= v_i, |qdd_i| = |u_i| |sigma_ddot| <= a_i.
/// A function segment is split into FunctionSampling::samples equal intervals of s with estimated
/// derivative bounds each (see FunctionSampling); within an interval |q_i'| sdot <= v_i and
/// |q_i'| |sddot| + |q_i''| sdot^2 <= a_i are kept with a constant sddot, and the largest such rates are
/// found by a forward and a backward pass (a trapezoid built on one set of bounds for the whole segment
/// would be the special case with a single interval, and slower).
///
/// With `options.blend`, each run of linear segments joined with rest_at_end = false becomes one span: its
/// corners are rounded by arcs (at most max_deviation from the polyline) traversed at a constant speed
/// within the limits, the lines between them accelerate and decelerate at the limit, and the speeds at the
/// corners are the largest reachable (forward and backward passes). Reversals and corners too tight to
/// round are passed at rest.
///
/// The effective limits are limits.velocityLimits() and accelerationLimits(). Deterministic. Thread safe if
/// the function segments' callables are.
/// \throws InputError for invalid options or limits, an empty callable, a non-finite q(s), or segments that
/// do not meet (naming `segments[k]` and its label).
Trajectory timeParameterize(const std::vector<PathSegment>& segments, const KinematicLimits& limits,
                            const TimingOptions& options = TimingOptions{});

/// \brief What timeParameterize() made of each blended run of linear segments, kept for the next call. Blend
/// repair times the same segments again and again with a few corners rounded less; the runs whose segments are
/// unchanged (end points, rests and blend deviations) are taken from here instead of timed again. The answer is
/// the same to the bit with or without it. One SpanTimings serves one `limits` and `options`.
class SpanTimings {
 public:
  SpanTimings();
  ~SpanTimings();
  SpanTimings(const SpanTimings&) = delete;
  SpanTimings& operator=(const SpanTimings&) = delete;

  /// Runs the last call took from here.
  int reused() const { return reused_; }
  /// Runs the last call timed (and kept here); function segments are timed every time and counted in neither.
  int timed() const { return timed_; }
  /// Hands back a trajectory the caller is done with: the next call samples into its memory.
  void recycle(Trajectory&& old) { storage_ = std::move(old.points); }

  /// \brief Times ahead, for a later timeParameterize() of segments that begin with these, the runs that start at
  /// segment `from` or after and end within them: those ending at a rest or before a segment that is not
  /// linear (a run that reaches the last segment without a rest may go on in segments still to come). A task can
  /// so time its motions while it plans the next ones. Returns where the first run not yet timed starts: the
  /// `from` of the next call. The runs are those timeParameterize() would make, to the bit.
  /// \throws InputError as timeParameterize() does, for the segments it times.
  std::size_t prepare(const std::vector<PathSegment>& segments, std::size_t from, const KinematicLimits& limits,
                      const TimingOptions& options);

  /// Times again, from `segments`, the run prepare() timed from segment `first` (blend repair ahead: its corners
  /// were rounded less). \throws InputError if no run is kept there.
  void retimeRun(const std::vector<PathSegment>& segments, std::size_t first, const KinematicLimits& limits,
                 const TimingOptions& options);

  /// The first segment of the run kept here that holds segments `first` .. `last`, if one does.
  std::optional<std::size_t> keptRun(std::size_t first, std::size_t last) const;
  /// The run kept here that starts at segment `first`, alone from t = 0, sampled every `dt` as timeParameterize()
  /// samples (one span): its segment_times are its own segments', from 0. What a later timeParameterize() that
  /// takes the run from here makes of it is the same path, shifted in time. 	hrows InputError if none is kept.
  Trajectory runTrajectory(std::size_t first, double dt) const;

 private:
  struct Run;
  void timeRun(const std::vector<PathSegment>& segments, std::size_t first, std::size_t last,
               const TimingOptions& options, const JointVector& velocity, const JointVector& acceleration);
  std::vector<Run> runs_;  // by the index of the run's first segment; empty where none is kept
  int reused_ = 0, timed_ = 0;
  std::vector<TrajectoryPoint> storage_;
  friend Trajectory timeParameterize(const std::vector<PathSegment>&, const KinematicLimits&, const TimingOptions&,
                                     SpanTimings&, bool);
  friend std::vector<TrajectoryPoint> recycledStorage(SpanTimings&);
};

/// \brief timeParameterize() reusing the runs `reuse` kept from the last call (see SpanTimings), which it updates.
/// Without `sample` the trajectory has no points (its path, spans, segment times and blends are there), for a
/// caller that samples what it needs (sampleWindow, sampleWhole; `reuse`'s recycled memory is then left there).
Trajectory timeParameterize(const std::vector<PathSegment>& segments, const KinematicLimits& limits,
                            const TimingOptions& options, SpanTimings& reuse, bool sample = true);

/// \brief Hands the memory SpanTimings::recycle() was given to sampleWhole().
std::vector<TrajectoryPoint> recycledStorage(SpanTimings& reuse);

}  // namespace puma_blocks
