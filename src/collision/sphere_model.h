#pragma once
// A conservative sphere model of the arm, for the vectorised SphereChecker: each collision primitive (links,
// gripper, fingers, the held block) is covered by a few spheres whose union holds every point of it, so a
// configuration whose spheres touch nothing is free for the exact (FCL) checker too.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "primitive_collision.h"

namespace puma_blocks::collision_detail {

/// One sphere of a cover, its centre in the primitive's own frame.
struct CoverSphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// Most spheres one primitive is covered by.
constexpr std::size_t kMaxSpheresPerShape = 32;

/// Spheres whose union holds all of `primitive` (every point, inside and on it); grown by a margin m
/// (radius + m), they hold every point within m of it (the primitive rounded by m, as the checker pads).
/// The primitive is cut into a grid of cells and each cell gets the sphere about its centre through its
/// farthest corner: boxes whole across their thinnest edge and cut along the other two (cells 0.6 times as
/// long as the box is thin, longer if that would pass the cap), cylinders at least as long as their radius
/// along their axis (slices 0.35 radii thick, each slice's sphere through its rims), flat cylinders (discs)
/// in a grid across the disc (cells 0.6 times as wide as the disc is thick; cells missing the disc
/// dropped), spheres by themselves. At most kMaxSpheresPerShape spheres, in grid order (neighbours adjacent).
std::vector<CoverSphere> sphereCover(const Primitive& primitive);

/// Radius of the sphere about the primitive's centre holding all of `cover`.
double coverBound(const std::vector<CoverSphere>& cover);

}  // namespace puma_blocks::collision_detail
