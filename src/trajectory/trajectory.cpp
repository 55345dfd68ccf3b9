#include "puma_blocks/trajectory/trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "joint_vector_math.h"
#include "puma_blocks/common/input_error.h"

namespace puma_blocks {
namespace {

void requirePositive(double value, const char* function, const char* name) {
  if (!(std::isfinite(value) && value > 0.0)) throw InputError(function, name, "expected a finite number > 0");
}

// Grid instants k dt, minus those too close to a boundary, merged with the boundaries. A near-duplicate
// instant would make finite differences of the samples meaningless (and a controller see a jitter).
// Only the instants near [from, to] are made (at least three grid periods either side, or to the trajectory's
// ends): each is decided by the boundaries within a period of it, so they are those of the whole list.
std::vector<double> sampleTimes(double duration, const std::vector<Trajectory::Span>& spans, double dt,
                                double from = 0.0, double to = std::numeric_limits<double>::infinity()) {
  std::vector<double> boundaries{0.0, duration};
  for (const Trajectory::Span& span : spans) {
    boundaries.push_back(span.t0);
    boundaries.push_back(span.t1);
  }
  std::sort(boundaries.begin(), boundaries.end());
  boundaries.erase(std::unique(boundaries.begin(), boundaries.end()), boundaries.end());

  const double gap = 1e-3 * dt;
  const long k0 = std::max(0L, static_cast<long>(std::floor(from / dt)) - 3);
  const double stop = to + 3.0 * dt;
  std::vector<double> times;
  // Where the whole list's merge stands at k0: the boundaries before the previous instant (less the gap) are in.
  std::size_t b = 0;
  if (k0 > 0) {
    const double previous = static_cast<double>(k0 - 1) * dt - gap;
    b = static_cast<std::size_t>(std::lower_bound(boundaries.begin(), boundaries.end(), previous) - boundaries.begin());
  }
  for (long k = k0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (t > duration) break;
    if (t > stop) return times;
    while (b < boundaries.size() && boundaries[b] < t - gap) times.push_back(boundaries[b++]);
    if (b < boundaries.size() && std::abs(boundaries[b] - t) <= gap) continue;
    times.push_back(t);
  }
  while (b < boundaries.size()) times.push_back(boundaries[b++]);
  return times;
}

}  // namespace

TrajectoryPoint Trajectory::at(double t) const {
  if (!path) throw InputError("Trajectory::at", "path", "this trajectory holds no continuous path");
  return path->at(t);
}

Trajectory sampleTrajectory(std::shared_ptr<const TimedPath> path, std::vector<Trajectory::Span> spans, double dt,
                            std::vector<TrajectoryPoint> storage) {
  requirePositive(dt, "sampleTrajectory", "dt");
  if (!path) throw InputError("sampleTrajectory", "path", "expected a timed path");
  Trajectory trajectory;
  trajectory.points = std::move(storage);
  trajectory.points.clear();
  trajectory.spans = std::move(spans);
  const std::vector<double> times = sampleTimes(path->duration(), trajectory.spans, dt);
  // Blend repair samples again trajectories a little longer each round: some room spares it a fresh buffer.
  if (trajectory.points.capacity() < times.size()) trajectory.points.reserve(times.size() + times.size() / 16);
  for (double t : times) trajectory.points.push_back(path->at(t));
  trajectory.path = std::move(path);
  return trajectory;
}

void sampleWhole(Trajectory& trajectory, double dt, std::vector<TrajectoryPoint> storage) {
  Trajectory sampled = sampleTrajectory(trajectory.path, std::move(trajectory.spans), dt, std::move(storage));
  trajectory.points = std::move(sampled.points);
  trajectory.spans = std::move(sampled.spans);
}

Trajectory sampleWindow(const Trajectory& trajectory, double dt, double t0, double t1) {
  requirePositive(dt, "sampleWindow", "dt");
  if (!trajectory.path) throw InputError("sampleWindow", "path", "expected a timed path");
  Trajectory window;
  window.spans = trajectory.spans;
  window.segment_times = trajectory.segment_times;
  window.blends = trajectory.blends;
  window.path = trajectory.path;
  const std::vector<double> times = sampleTimes(trajectory.path->duration(), trajectory.spans, dt, t0, t1);
  // The tolerance sampleCover() allows, and a sample more on either side: the window's cover of [t0, t1] is
  // then the whole trajectory's.
  auto first = std::lower_bound(times.begin(), times.end(), t0 - 1e-9);
  auto last = std::lower_bound(first, times.end(), t1 + 1e-9);
  first -= std::min<std::ptrdiff_t>(2, first - times.begin());
  last += std::min<std::ptrdiff_t>(2, times.end() - last);
  window.points.reserve(static_cast<std::size_t>(last - first));
  for (auto t = first; t != last; ++t) window.points.push_back(trajectory.path->at(*t));
  return window;
}

Trajectory resample(const Trajectory& trajectory, double dt) {
  Trajectory out = sampleTrajectory(trajectory.path, trajectory.spans, dt);
  out.segment_times = trajectory.segment_times;
  out.blends = trajectory.blends;
  return out;
}

std::vector<JointVector> samplePath(const Trajectory& trajectory, double max_step) {
  requirePositive(max_step, "samplePath", "max_step");
  if (!trajectory.path) throw InputError("samplePath", "path", "this trajectory holds no continuous path");
  std::vector<JointVector> out;
  for (const TimedPath::Piece& piece : trajectory.path->pieces()) {
    const PathCurve& curve = *piece.curve;
    if (out.empty()) out.push_back(curve.at(0.0).q);
    if (curve.length() <= 0.0) continue;
    // |dq/dsigma| <= |bounds.first| (Euclidean), so a sigma step of max_step / that moves at most max_step.
    const double speed = std::max(detail::toEigen(curve.bounds().first).norm(), 1e-12);
    const long steps = std::max(1L, static_cast<long>(std::ceil(curve.length() * speed / max_step)));
    for (long k = 1; k <= steps; ++k)
      out.push_back(curve.at(curve.length() * static_cast<double>(k) / static_cast<double>(steps)).q);
  }
  return out;
}

}  // namespace puma_blocks
