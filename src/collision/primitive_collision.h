#pragma once
// The narrow phase: FCL's tests on single primitives (box, cylinder, sphere), behind an FCL-free interface so
// that FCL is compiled in exactly one translation unit (primitive_collision.cpp).
//
// Intersection runs libccd's MPR test (fcl::detail::GJKCollide without contact output), the routine
// GJKSolver_libccd::shapeIntersect runs for every pair it has no specialised routine for. It is used for all
// pairs, box-box included, because shapeIntersect heap-allocates on every call (the libccd objects are
// `new`ed) and FCL's box-box routine fills a std::vector of contacts when the boxes touch; here the libccd
// objects live in caller-owned storage, so a test allocates nothing.
// Distance runs fcl::distance with the GST_INDEP solver (libccd's distance is off by millimetres).

#include <cstddef>

#include <Eigen/Core>

#include "puma_blocks/common/types.h"
#include "puma_blocks/model/robot_model.h"

namespace puma_blocks::collision_detail {

/// A primitive's shape, sized as in Geometry: box (edge lengths), cylinder (radius, length; axis = local z),
/// sphere (radius). Centred on its frame's origin.
struct Primitive {
  Geometry::Type type = Geometry::Type::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};

/// Radius of the smallest sphere about the primitive's centre that holds it, metres.
double boundingRadius(const Primitive& primitive);

/// The primitive grown by `margin` on every side (a superset of all points within `margin` of it).
Primitive inflated(const Primitive& primitive, double margin);

/// A primitive placed in a frame, in the form FCL's libccd test reads (pose as quaternion + translation),
/// optionally rounded: grown by `rounding` metres the exact way, as the set of points within that distance of it
/// (its Minkowski sum with a ball: a box's edges and corners become cylinders and spheres). A padding tested
/// this way is exact, where inflated() over-covers a box's corners by up to (sqrt(3) - 1) times the padding.
/// Plain storage: fill it with place(); copyable, lives on the stack.
struct PlacedPrimitive {
  /// Bytes of the libccd object (ccd_box_t, ccd_cyl_t or ccd_sphere_t: at most 14 doubles). The first member:
  /// the support functions find `rounding` from the object's address.
  static constexpr std::size_t kStorage = 14 * sizeof(double);
  alignas(double) unsigned char storage[kStorage];
  Geometry::Type type;
  double rounding = 0.0;
};

/// Places `primitive` at `pose`, rounded by `rounding` (>= 0). Allocation-free.
void place(const Primitive& primitive, const Pose& pose, PlacedPrimitive& out, double rounding = 0.0);

/// Places `primitive` with its centre at `centre`, turned by `rotation` (a rotation matrix), rounded by
/// `rounding` (>= 0). Allocation-free.
void place(const Primitive& primitive, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& centre,
           PlacedPrimitive& out, double rounding = 0.0);

/// True when the two placed primitives intersect (FCL libccd MPR, FCL's default tolerance and iterations).
/// Allocation-free; thread safe.
bool intersect(const PlacedPrimitive& a, const PlacedPrimitive& b);

/// Distance between two primitives with fcl::distance (GST_INDEP), metres; negative when they intersect.
/// `near_a`, `near_b` (optional) receive the nearest points, in the frame of the poses. Thread safe.
double distance(const Primitive& a, const Pose& pose_a, const Primitive& b, const Pose& pose_b,
                Eigen::Vector3d* near_a = nullptr, Eigen::Vector3d* near_b = nullptr);

/// fcl::collide of the two primitives (LIBCCD solver, one contact requested): the library's public entry point,
/// kept as a reference for tests. Allocates.
bool collideReference(const Primitive& a, const Pose& pose_a, const Primitive& b, const Pose& pose_b);

}  // namespace puma_blocks::collision_detail
