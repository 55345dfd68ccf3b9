#pragma once
// Shared by the re-check tests: the continuous timed trajectory checked state by state, far finer than the
// re-check itself.

#include <algorithm>
#include <cmath>
#include <limits>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/trajectory/trajectory.h"

namespace puma_blocks::test {

/// The continuous trajectory evaluated so finely that no point moves more than about 0.5 mm between states (5x
/// finer than the re-check's fallback): between the trajectory's own samples in [t0, t1], time steps chosen from
/// the chord's sweep bound. Returns the first colliding time, or a negative number.
inline double firstCollisionByBruteForce(const CollisionChecker& c, const Trajectory& t, double t0 = 0.0,
                                         double t1 = std::numeric_limits<double>::infinity()) {
  for (std::size_t i = 1; i < t.points.size(); ++i) {
    const TrajectoryPoint &p = t.points[i - 1], &q = t.points[i];
    if (q.t < t0 || p.t > t1) continue;
    double sweep = 0.0;
    for (std::size_t j = 0; j < kDof; ++j) sweep += std::abs(q.q[j] - p.q[j]) * c.jointReach()[j];
    const int n = std::max(1, static_cast<int>(std::ceil(sweep / 0.0005)));
    for (int k = 1; k <= n; ++k) {
      const double time = p.t + (q.t - p.t) * k / n;
      if (time < t0 || time > t1) continue;
      if (!c.isValid(t.at(time).q)) return time;
    }
  }
  return -1.0;
}

}  // namespace puma_blocks::test
