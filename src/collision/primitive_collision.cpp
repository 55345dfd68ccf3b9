// The one translation unit that compiles FCL for the library (see primitive_collision.h for why these calls).

#include "primitive_collision.h"

#include <cmath>
#include <cstddef>
#include <new>
#include <type_traits>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/detail/convexity_based_algorithm/gjk_libccd.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>
#include <fcl/narrowphase/distance.h>

namespace puma_blocks::collision_detail {

namespace {

using fcl::detail::ccd_box_t;
using fcl::detail::ccd_cyl_t;
using fcl::detail::ccd_sphere_t;

static_assert(sizeof(ccd_box_t) <= PlacedPrimitive::kStorage, "PlacedPrimitive::kStorage too small for ccd_box_t");
static_assert(sizeof(ccd_cyl_t) <= PlacedPrimitive::kStorage, "PlacedPrimitive::kStorage too small for ccd_cyl_t");
static_assert(sizeof(ccd_sphere_t) <= PlacedPrimitive::kStorage,
              "PlacedPrimitive::kStorage too small for ccd_sphere_t");
static_assert(std::is_standard_layout_v<PlacedPrimitive> && offsetof(PlacedPrimitive, storage) == 0,
              "the rounded support functions read PlacedPrimitive::rounding from the libccd object's address");
static_assert(alignof(ccd_box_t) <= alignof(double) && alignof(ccd_cyl_t) <= alignof(double),
              "libccd objects need more than double alignment");

// FCL's default libccd settings (max_collision_iterations, collision_tolerance), read once.
const fcl::detail::GJKSolver_libccd<double>& libccdDefaults() {
  static const fcl::detail::GJKSolver_libccd<double> solver;
  return solver;
}

template <typename Shape>
using Init = fcl::detail::GJKInitializer<double, Shape>;

fcl::detail::GJKSupportFunction supportOf(Geometry::Type type) {
  switch (type) {
    case Geometry::Type::Box: return Init<fcl::Boxd>::getSupportFunction();
    case Geometry::Type::Cylinder: return Init<fcl::Cylinderd>::getSupportFunction();
    case Geometry::Type::Sphere: return Init<fcl::Sphered>::getSupportFunction();
  }
  return nullptr;
}

// The support point of a rounded primitive: the primitive's own, moved `rounding` along the direction (the
// support of a Minkowski sum is the sum of the supports; a ball's is its radius along the direction).
template <Geometry::Type T>
void roundedSupport(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* v) {
  static const fcl::detail::GJKSupportFunction base = supportOf(T);
  base(obj, dir, v);
  // obj is the storage, the first member of its standard-layout PlacedPrimitive.
  const double rounding = static_cast<const PlacedPrimitive*>(obj)->rounding;
  const double n = std::sqrt(dir->v[0] * dir->v[0] + dir->v[1] * dir->v[1] + dir->v[2] * dir->v[2]);
  if (n <= 0.0) return;
  for (int k = 0; k < 3; ++k) v->v[k] += rounding * dir->v[k] / n;
}

fcl::detail::GJKSupportFunction supportOf(const PlacedPrimitive& p) {
  if (p.rounding <= 0.0) return supportOf(p.type);
  switch (p.type) {
    case Geometry::Type::Box: return &roundedSupport<Geometry::Type::Box>;
    case Geometry::Type::Cylinder: return &roundedSupport<Geometry::Type::Cylinder>;
    case Geometry::Type::Sphere: return &roundedSupport<Geometry::Type::Sphere>;
  }
  return nullptr;
}

fcl::detail::GJKCenterFunction centerOf(Geometry::Type type) {
  switch (type) {
    case Geometry::Type::Box: return Init<fcl::Boxd>::getCenterFunction();
    case Geometry::Type::Cylinder: return Init<fcl::Cylinderd>::getCenterFunction();
    case Geometry::Type::Sphere: return Init<fcl::Sphered>::getCenterFunction();
  }
  return nullptr;
}

// The FCL shape for a primitive, built on the caller's stack (FCL shapes allocate nothing on construction).
struct ShapeHolder {
  explicit ShapeHolder(const Primitive& p)
      : box(p.size.x(), p.size.y(), p.size.z()), cylinder(std::max(p.size.x(), 1e-12), p.size.y()),
        sphere(std::max(p.size.x(), 1e-12)), type(p.type) {}
  const fcl::CollisionGeometryd* get() const {
    switch (type) {
      case Geometry::Type::Box: return &box;
      case Geometry::Type::Cylinder: return &cylinder;
      case Geometry::Type::Sphere: return &sphere;
    }
    return nullptr;
  }
  fcl::Boxd box;
  fcl::Cylinderd cylinder;
  fcl::Sphered sphere;
  Geometry::Type type;
};

// The unit quaternion of a rotation matrix by Shepperd's method: from the largest of the four squared
// components, for accuracy, as Eigen's conversion (which FCL's shapeToGJK runs) does. The largest is picked
// with selects rather than branches: the orientations a planner asks about are random, so a branch on it was
// mispredicted about every other call, and that made the conversion cost a third of a free state's overhead.
// Returns (x, y, z, w); q and -q are the same rotation, so w may come out negative.
void shepperdQuaternion(const Eigen::Matrix3d& r, double out[4]) {
  const double tw = 1.0 + r(0, 0) + r(1, 1) + r(2, 2);  // 4 w^2
  const double tx = 1.0 + r(0, 0) - r(1, 1) - r(2, 2);  // 4 x^2
  const double ty = 1.0 - r(0, 0) + r(1, 1) - r(2, 2);  // 4 y^2
  const double tz = 1.0 - r(0, 0) - r(1, 1) + r(2, 2);  // 4 z^2
  // Row k: (x, y, z, w) times 4 q_k, where q_k is the component t_k gives.
  const double a = r(2, 1) - r(1, 2), b = r(0, 2) - r(2, 0), c = r(1, 0) - r(0, 1);
  const double d = r(0, 1) + r(1, 0), e = r(0, 2) + r(2, 0), f = r(1, 2) + r(2, 1);
  const double rows[4][4] = {{a, b, c, tw}, {tx, d, e, a}, {d, ty, f, b}, {e, f, tz, c}};
  int k = 0;
  double t = tw;
  k = tx > t ? 1 : k;
  t = tx > t ? tx : t;
  k = ty > t ? 2 : k;
  t = ty > t ? ty : t;
  k = tz > t ? 3 : k;
  t = tz > t ? tz : t;
  const double s = 0.5 / std::sqrt(t);
  for (int i = 0; i < 4; ++i) out[i] = rows[k][i] * s;
}

// The pose part of a libccd object: position, rotation and its inverse (the conjugate: the quaternion is
// unit to rounding, where libccd's ccdQuatInvert would divide by its squared norm).
void setPose(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& centre, fcl::detail::ccd_obj_t& o) {
  double q[4];
  shepperdQuaternion(rotation, q);
  ccdVec3Set(&o.pos, centre.x(), centre.y(), centre.z());
  ccdQuatSet(&o.rot, q[0], q[1], q[2], q[3]);
  ccdQuatSet(&o.rot_inv, -q[0], -q[1], -q[2], q[3]);
}

fcl::Transform3d toFcl(const Pose& pose) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = pose.linear();
  t.translation() = pose.translation();
  return t;
}

}  // namespace

double boundingRadius(const Primitive& p) {
  switch (p.type) {
    case Geometry::Type::Box: return 0.5 * p.size.norm();
    case Geometry::Type::Cylinder: return std::hypot(p.size.x(), 0.5 * p.size.y());
    case Geometry::Type::Sphere: return p.size.x();
  }
  return 0.0;
}

Primitive inflated(const Primitive& p, double margin) {
  Primitive out = p;
  switch (p.type) {
    case Geometry::Type::Box: out.size += Eigen::Vector3d::Constant(2.0 * margin); break;
    case Geometry::Type::Cylinder: out.size += Eigen::Vector3d(margin, 2.0 * margin, 0.0); break;
    case Geometry::Type::Sphere: out.size.x() += margin; break;
  }
  return out;
}

void place(const Primitive& p, const Pose& pose, PlacedPrimitive& out, double rounding) {
  place(p, pose.linear(), pose.translation(), out, rounding);
}

void place(const Primitive& p, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& centre, PlacedPrimitive& out,
           double rounding) {
  out.type = p.type;
  out.rounding = rounding;
  // What GJKInitializer<...>::createGJKObject does (the pose as shapeToGJK sets it, then the half sizes as
  // boxToGJK / cylToGJK / sphereToGJK set them), into our storage instead of `new`.
  fcl::detail::ccd_obj_t* o = nullptr;
  switch (p.type) {
    case Geometry::Type::Box: {
      auto* box = ::new (out.storage) ccd_box_t;
      for (int k = 0; k < 3; ++k) box->dim[k] = p.size[k] / 2.0;
      o = box;
      break;
    }
    case Geometry::Type::Cylinder: {
      auto* cyl = ::new (out.storage) ccd_cyl_t;
      cyl->radius = p.size.x();
      cyl->height = p.size.y() / 2.0;
      o = cyl;
      break;
    }
    case Geometry::Type::Sphere: {
      auto* sphere = ::new (out.storage) ccd_sphere_t;
      sphere->radius = p.size.x();
      o = sphere;
      break;
    }
  }
  setPose(rotation, centre, *o);
}

bool intersect(const PlacedPrimitive& a, const PlacedPrimitive& b) {
  const auto& solver = libccdDefaults();
  // GJKCollide takes non-const object pointers but only reads them.
  void* oa = const_cast<unsigned char*>(a.storage);
  void* ob = const_cast<unsigned char*>(b.storage);
  return fcl::detail::GJKCollide<double>(oa, supportOf(a), centerOf(a.type), ob, supportOf(b),
                                         centerOf(b.type), solver.max_collision_iterations,
                                         solver.collision_tolerance, nullptr, nullptr, nullptr);
}

double distance(const Primitive& a, const Pose& pose_a, const Primitive& b, const Pose& pose_b,
                Eigen::Vector3d* near_a, Eigen::Vector3d* near_b) {
  const ShapeHolder sa(a), sb(b);
  fcl::DistanceRequestd request;
  request.gjk_solver_type = fcl::GST_INDEP;
  request.enable_nearest_points = near_a != nullptr || near_b != nullptr;
  fcl::DistanceResultd result;
  const double d = fcl::distance(sa.get(), toFcl(pose_a), sb.get(), toFcl(pose_b), request, result);
  if (near_a) *near_a = result.nearest_points[0];
  if (near_b) *near_b = result.nearest_points[1];
  return d;
}

bool collideReference(const Primitive& a, const Pose& pose_a, const Primitive& b, const Pose& pose_b) {
  const ShapeHolder sa(a), sb(b);
  fcl::CollisionRequestd request;  // one contact, GST_LIBCCD
  fcl::CollisionResultd result;
  return fcl::collide(sa.get(), toFcl(pose_a), sb.get(), toFcl(pose_b), request, result) > 0;
}

}  // namespace puma_blocks::collision_detail
