#pragma once
// What a ball turned a whole turn about a vertical axis can reach: the test that tells the sphere model a world
// object the trunk (the link only joint 1 turns) can never come near, so that its tests of that pair are left out.

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace puma_blocks::collision_detail {

/// A ball of radius `radius` whose centre turns about a vertical axis through (axis_x, axis_y), on a circle of
/// radius `rho` at height `z`: over a whole turn it stays within the ring of radial distances
/// [rho - radius, rho + radius] from the axis and heights [z - radius, z + radius].
struct RevolutionSweep {
  double axis_x = 0.0, axis_y = 0.0;
  double z = 0.0;
  double rho = 0.0;
  double radius = 0.0;
};

/// Whether every point the sweep reaches is farther than `padding` from the object: an axis-aligned box (`half`
/// its half edges) or an upright cylinder (`half` = radius, radius, half length) centred on `centre`. The gap in
/// height alone, or in distance from the axis alone, bounds the distance below, so either proves it.
inline bool sweepApart(const RevolutionSweep& s, bool cylinder, const Eigen::Vector3d& centre,
                       const Eigen::Vector3d& half, double padding) {
  const double gap_z = std::max(centre.z() - half.z() - (s.z + s.radius), (s.z - s.radius) - (centre.z() + half.z()));
  if (gap_z > padding) return true;
  const double dx = std::abs(centre.x() - s.axis_x), dy = std::abs(centre.y() - s.axis_y);
  double nearest = 0.0, farthest = 0.0;  // of the object's points, from the axis
  if (cylinder) {
    const double d = std::hypot(dx, dy);
    nearest = std::max(d - half.x(), 0.0);
    farthest = d + half.x();
  } else {
    nearest = std::hypot(std::max(dx - half.x(), 0.0), std::max(dy - half.y(), 0.0));
    farthest = std::hypot(dx + half.x(), dy + half.y());
  }
  return nearest - (s.rho + s.radius) > padding || (s.rho - s.radius) - farthest > padding;
}

}  // namespace puma_blocks::collision_detail
