#include "puma_blocks/trajectory/trajectory.h"

#include <algorithm>
#include <cmath>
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
std::vector<double> sampleTimes(double duration, const std::vector<Trajectory::Span>& spans, double dt) {
  std::vector<double> boundaries{0.0, duration};
  for (const Trajectory::Span& span : spans) {
    boundaries.push_back(span.t0);
    boundaries.push_back(span.t1);
  }
  std::sort(boundaries.begin(), boundaries.end());
  boundaries.erase(std::unique(boundaries.begin(), boundaries.end()), boundaries.end());

  const double gap = 1e-3 * dt;
  std::vector<double> times;
  std::size_t b = 0;
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (t > duration) break;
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
