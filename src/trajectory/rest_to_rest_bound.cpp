#include "puma_blocks/trajectory/rest_to_rest_bound.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace puma_blocks {

double bangBangTime(double distance, double max_velocity, double max_acceleration) {
  const double d = std::abs(distance);
  if (d < max_velocity * max_velocity / max_acceleration) return 2.0 * std::sqrt(d / max_acceleration);
  return d / max_velocity + max_velocity / max_acceleration;
}

double restToRestBound(const JointVector& from, const JointVector& to, const KinematicLimits& limits) {
  const JointVector v = limits.velocityLimits(), a = limits.accelerationLimits();
  double t = 0.0;
  for (std::size_t j = 0; j < kDof; ++j) t = std::max(t, bangBangTime(to[j] - from[j], v[j], a[j]));
  return t;
}

double fromRestTime(double distance, double max_velocity, double max_acceleration) {
  const double d = std::abs(distance);
  if (d <= 0.5 * max_velocity * max_velocity / max_acceleration) return std::sqrt(2.0 * d / max_acceleration);
  return d / max_velocity + 0.5 * max_velocity / max_acceleration;
}

namespace {

// The time the stretch takes at least, and which joints it holds still.
struct StretchBound {
  double time = 0.0;
  std::array<bool, kDof> still{};
};

StretchBound stretchBound(const std::vector<JointVector>& stretch, const KinematicLimits& limits,
                          double still_tolerance) {
  const JointVector v = limits.velocityLimits(), a = limits.accelerationLimits();
  StretchBound b;
  for (std::size_t j = 0; j < kDof; ++j) {
    double farthest = 0.0;
    for (const JointVector& q : stretch) farthest = std::max(farthest, std::abs(q[j] - stretch.front()[j]));
    b.time = std::max(b.time, fromRestTime(farthest, v[j], a[j]));
    b.still[j] = farthest <= still_tolerance;
  }
  return b;
}

}  // namespace

double zonedRestToRestBound(const std::vector<JointVector>& leave, const std::vector<JointVector>& arrive,
                            const KinematicLimits& limits, double still_tolerance) {
  if (leave.empty() || arrive.empty())
    throw std::invalid_argument("zonedRestToRestBound: a stretch needs at least its rest configuration");
  const JointVector& from = leave.front();
  const JointVector& to = arrive.front();
  const StretchBound out = stretchBound(leave, limits, still_tolerance);
  const StretchBound in = stretchBound(arrive, limits, still_tolerance);
  const JointVector v = limits.velocityLimits(), a = limits.accelerationLimits();
  double between = 0.0;
  for (std::size_t j = 0; j < kDof; ++j)
    if (out.still[j] && in.still[j]) between = std::max(between, bangBangTime(to[j] - from[j], v[j], a[j]));
  return std::max(restToRestBound(from, to, limits), out.time + between + in.time);
}

double restToRestBound(const std::vector<JointVector>& rests, const KinematicLimits& limits) {
  double t = 0.0;
  for (std::size_t k = 1; k < rests.size(); ++k) t += restToRestBound(rests[k - 1], rests[k], limits);
  return t;
}

}  // namespace puma_blocks
