#include "polyline_blend.h"

#include <algorithm>
#include <cmath>

#include "joint_vector_math.h"

namespace puma_blocks::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// Turn angles below this are treated as straight (no arc, no stop).
constexpr double kStraightAngle = 1e-9;
/// Turn angles above pi minus this are reversals: the arc would have zero radius, so the arm stops.
constexpr double kReversalMargin = 1e-6;
/// Blend lengths below this (rad) are not worth an arc: stop instead.
constexpr double kMinBlendLength = 1e-9;

// Largest blend length (distance from the corner to the arc's tangent points) whose arc stays within
// `deviation` of the corner: l (1 - cos(a/2)) / sin(a/2) <= deviation, with 1 - cos x = 2 sin^2(x/2) for
// accuracy at small angles.
double blendLengthForDeviation(double angle, double deviation) {
  const double s = std::sin(0.25 * angle);
  return deviation * std::sin(0.5 * angle) / (2.0 * s * s);
}

}  // namespace

BlendedPolyline blendPolyline(const std::vector<JointVector>& waypoints, const std::vector<double>& deviation) {
  const std::size_t n = waypoints.size() - 1;
  BlendedPolyline out;
  out.arcs.assign(n + 1, nullptr);
  out.stops.assign(n + 1, false);
  out.stops.front() = out.stops.back() = true;
  for (std::size_t j = 0; j < n; ++j)
    out.full_lines.push_back(std::make_shared<LineCurve>(waypoints[j], waypoints[j + 1]));

  // The blend length each corner wants, then each segment shared between its two corners.
  std::vector<double> blend(n + 1, 0.0);
  for (std::size_t k = 1; k < n; ++k) {
    const LineCurve& in = *out.full_lines[k - 1];
    const LineCurve& next = *out.full_lines[k];
    const double cosine = toEigen(in.direction()).dot(toEigen(next.direction()));
    const double angle = std::acos(std::clamp(cosine, -1.0, 1.0));
    if (angle < kStraightAngle) continue;
    if (angle > kPi - kReversalMargin || !(deviation[k] > 0.0)) {
      out.stops[k] = true;
      continue;
    }
    blend[k] = std::min({in.length(), next.length(), blendLengthForDeviation(angle, deviation[k])});
  }
  std::vector<double> share(n, 1.0);
  for (std::size_t j = 0; j < n; ++j) {
    const double wanted = blend[j] + blend[j + 1];
    if (wanted > out.full_lines[j]->length()) share[j] = out.full_lines[j]->length() / wanted;
  }
  for (std::size_t k = 1; k < n; ++k) {
    if (blend[k] == 0.0) continue;
    blend[k] *= std::min(share[k - 1], share[k]);
    if (blend[k] < kMinBlendLength) {
      blend[k] = 0.0;
      out.stops[k] = true;
      continue;
    }
    out.arcs[k] = std::make_shared<ArcCurve>(ArcCurve::cornerBlend(waypoints[k], out.full_lines[k - 1]->direction(),
                                                                   out.full_lines[k]->direction(), blend[k]));
  }

  for (std::size_t j = 0; j < n; ++j) {
    const LineCurve& full = *out.full_lines[j];
    const Vector6 u = toEigen(full.direction());
    const Vector6 from = toEigen(waypoints[j]) + blend[j] * u;
    const Vector6 to = toEigen(waypoints[j + 1]) - blend[j + 1] * u;
    // Keep the exact waypoints where there is no arc, so stops and ends are reached exactly.
    out.trimmed_lines.push_back(std::make_shared<LineCurve>(blend[j] > 0.0 ? toJoints(from) : waypoints[j],
                                                            blend[j + 1] > 0.0 ? toJoints(to) : waypoints[j + 1]));
  }
  return out;
}

}  // namespace puma_blocks::detail
