#include "puma_blocks/trajectory/rest_to_rest_bound.h"

#include <algorithm>
#include <cmath>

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

double restToRestBound(const std::vector<JointVector>& rests, const KinematicLimits& limits) {
  double t = 0.0;
  for (std::size_t k = 1; k < rests.size(); ++k) t += restToRestBound(rests[k - 1], rests[k], limits);
  return t;
}

}  // namespace puma_blocks
