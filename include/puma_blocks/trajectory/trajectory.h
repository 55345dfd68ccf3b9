#pragma once
// A timed joint trajectory: fixed-period samples for a controller or viewer, the spans (one per
// rest-to-rest motion) that map it back to the task, and the continuous path behind the samples.

#include <memory>
#include <string>
#include <vector>

#include "puma_blocks/trajectory/timed_path.h"
#include "puma_blocks/trajectory/trajectory_point.h"

namespace puma_blocks {

/// \brief The output of timeParameterize().
struct Trajectory {
  /// \brief One rest-to-rest motion: the arm is at rest at t0 and t1 (both are samples).
  ///
  /// Without blending there is one span per input segment; with blending a run of segments whose
  /// corners were blended becomes one span (label and move taken from its first segment).
  struct Span {
    double t0 = 0.0, t1 = 0.0;  ///< s
    std::string label;
    int move = -1;
    int first_segment = -1;  ///< index of its first input segment
    int last_segment = -1;   ///< index of its last input segment
  };

  /// Samples at t = k dt plus the exact start and end of every span, strictly increasing in t (a grid
  /// instant closer than dt/1000 to a span boundary is dropped in favour of the boundary).
  std::vector<TrajectoryPoint> points;
  std::vector<Span> spans;
  /// \brief When one input segment of timeParameterize() is traversed, s. With blending the interval includes
  /// the arcs that round its ends, so the intervals of two blended neighbours overlap over their arc.
  struct SegmentTime {
    double t0 = 0.0;  ///< s, start
    double t1 = 0.0;  ///< s, end
  };
  /// One per input segment, in order (empty for a trajectory not made by timeParameterize()).
  std::vector<SegmentTime> segment_times;
  /// \brief A blend arc: it rounds the corner at the end of input segment `segment` over [t0, t1], and stays
  /// within `deviation` (rad, Euclidean) of the polyline.
  struct Blend {
    int segment = -1;        ///< input segment whose end it rounds
    double t0 = 0.0;         ///< s, start of the arc
    double t1 = 0.0;         ///< s, end of the arc
    double deviation = 0.0;  ///< rad, the deviation it was built with
  };
  /// Every blend arc, in time order (empty without blending).
  std::vector<Blend> blends;
  /// The continuous trajectory the samples come from (null for a default-constructed Trajectory).
  std::shared_ptr<const TimedPath> path;

  /// Time of the last sample, s (0 if empty).
  double duration() const { return points.empty() ? 0.0 : points.back().t; }
  /// \brief State at any time t, from `path`. \throws InputError if there is no path.
  TrajectoryPoint at(double t) const;
};

/// \brief Samples `path` at t = k dt plus the span boundaries (see Trajectory::points), into `storage` (its
/// contents dropped, its memory reused: a caller sampling again and again saves the page faults of fresh memory).
/// \throws InputError if dt is not a finite number > 0 or path is null.
Trajectory sampleTrajectory(std::shared_ptr<const TimedPath> path, std::vector<Trajectory::Span> spans, double dt,
                            std::vector<TrajectoryPoint> storage = {});

/// \brief `trajectory`, timed but not sampled (timeParameterize() with `sample` false), sampled whole every `dt` as
/// timeParameterize() samples, into `storage`'s memory. \throws InputError as sampleTrajectory() does.
void sampleWhole(Trajectory& trajectory, double dt, std::vector<TrajectoryPoint> storage = {});

/// \brief Of the samples sampleWhole() would make of `trajectory` every `dt`, those from the last at or before t0
/// to the first at or after t1 (all of them where [t0, t1] spans it), with the trajectory's path, spans, segment
/// times and blends: a part of a trajectory checked without sampling the whole of it. \throws InputError as
/// sampleTrajectory() does.
Trajectory sampleWindow(const Trajectory& trajectory, double dt, double t0, double t1);

/// \brief The same trajectory sampled with another period (e.g. finer, for checks or display).
Trajectory resample(const Trajectory& trajectory, double dt);

/// \brief The geometric path of the trajectory (timing ignored), sampled so that consecutive
/// configurations are at most `max_step` rad apart (Euclidean joint-space distance), including the start
/// and end of every piece: for collision re-checking of a blended path.
/// \throws InputError if max_step is not a finite number > 0 or there is no path.
std::vector<JointVector> samplePath(const Trajectory& trajectory, double max_step);

}  // namespace puma_blocks
