#pragma once
// Shared by the collision tests: the seed's 5-block scene built in code, and an independent geometric check
// (points sampled on the robot's surfaces, tested analytically against boxes and cylinders) that does not
// use FCL.

#include <cmath>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/model/forward_kinematics.h"
#include "puma_blocks/model/robot_model.h"
#include "random_configuration.h"
#include "seed_scene.h"

namespace puma_blocks::test {

/// The Puma 560 shipped with the project, loaded once.
inline std::shared_ptr<const RobotModel> puma() {
  static const auto robot = std::make_shared<const RobotModel>(RobotModel::fromUrdfFile(defaultUrdfPath()));
  return robot;
}

inline const SelfCollisionMatrix& shippedMatrix() {
  static const SelfCollisionMatrix m = SelfCollisionMatrix::load(SelfCollisionMatrix::defaultPath(), *puma());
  return m;
}

/// The seed's five-block scene with the shipped matrix; `holding`: the white block in the gripper.
inline CollisionChecker seedSceneChecker(double padding, bool holding) {
  const Scenario s = seedFiveBlockScene();
  WorldState w = WorldState::initial(s);
  if (holding) w.held_block = s.blockIndex("white");
  CollisionOptions options;
  options.padding = padding;
  return CollisionChecker(puma(), s, w, shippedMatrix(), options);
}

/// A report's colliding pairs, as a set (order-free comparison).
using PairSet = std::set<std::pair<std::string, std::string>>;

inline PairSet pairsOf(const CollisionReport& r) {
  PairSet s;
  for (const CollisionPair& p : r.pairs) s.insert({p.first, p.second});
  return s;
}

inline JointVector degrees(double a, double b, double c, double d, double e, double f) {
  const double k = M_PI / 180.0;
  return {a * k, b * k, c * k, d * k, e * k, f * k};
}

/// A primitive placed in the world, for the analytic checks.
struct Solid {
  std::string name;
  Geometry::Type type = Geometry::Type::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Pose pose = Pose::Identity();  // world
};

/// The world objects of a scene (table, obstacles, blocks other than `held`), as solids.
inline std::vector<Solid> worldSolids(const Scenario& s, const WorldState& w) {
  std::vector<Solid> out;
  const auto at = [](const Eigen::Vector3d& c) {
    Pose p = Pose::Identity();
    p.translation() = c;
    return p;
  };
  out.push_back({"table", Geometry::Type::Box, s.table.size, at(s.table.center)});
  for (const Obstacle& o : s.obstacles) {
    if (o.shape == Obstacle::Shape::Box) out.push_back({o.name, Geometry::Type::Box, o.size, at(o.center)});
    else out.push_back({o.name, Geometry::Type::Cylinder, Eigen::Vector3d(o.radius, o.height, 0), at(o.center)});
  }
  for (std::size_t i = 0; i < s.blocks.size(); ++i) {
    if (static_cast<int>(i) == w.held_block) continue;
    out.push_back({"block:" + s.blocks[i].name, Geometry::Type::Cylinder,
                   Eigen::Vector3d(s.block_radius, s.block_height, 0), at(w.block_positions[i])});
  }
  return out;
}

/// The robot's collision primitives at q (world frame), named by link, plus the held block if any.
inline std::vector<Solid> robotSolids(const RobotModel& robot, const Scenario& s, const WorldState& w,
                                      const JointVector& q, std::vector<int>* links = nullptr) {
  LinkPoses poses;
  computeLinkPoses(robot, q, poses);
  const Pose base = s.basePose();
  std::vector<Solid> out;
  for (std::size_t l = 0; l < robot.links().size(); ++l) {
    for (const Geometry& g : robot.links()[l].collisions) {
      out.push_back({robot.links()[l].name, g.type, g.size, base * poses.pose[l] * g.origin});
      if (links) links->push_back(static_cast<int>(l));
    }
  }
  if (w.held_block >= 0) {
    out.push_back({"held:" + s.blocks[static_cast<std::size_t>(w.held_block)].name, Geometry::Type::Cylinder,
                   Eigen::Vector3d(s.block_radius, s.block_height, 0),
                   base * poses.pose[static_cast<std::size_t>(robot.toolLink())] * w.held_in_tool});
    if (links) links->push_back(robot.toolLink());
  }
  return out;
}

/// Points on the surface of a solid, about `spacing` apart (world frame).
inline std::vector<Eigen::Vector3d> surfacePoints(const Solid& s, double spacing) {
  std::vector<Eigen::Vector3d> local;
  const auto steps = [&](double length) { return std::max(1, static_cast<int>(std::ceil(length / spacing))); };
  if (s.type == Geometry::Type::Box) {
    const Eigen::Vector3d h = 0.5 * s.size;
    for (int axis = 0; axis < 3; ++axis) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const int nu = steps(s.size[u]), nv = steps(s.size[v]);
      for (int side = -1; side <= 1; side += 2)
        for (int i = 0; i <= nu; ++i)
          for (int k = 0; k <= nv; ++k) {
            Eigen::Vector3d p;
            p[axis] = side * h[axis];
            p[u] = -h[u] + s.size[u] * i / nu;
            p[v] = -h[v] + s.size[v] * k / nv;
            local.push_back(p);
          }
    }
  } else if (s.type == Geometry::Type::Cylinder) {
    const double r = s.size.x(), half = 0.5 * s.size.y();
    const int na = steps(2 * M_PI * r), nz = steps(s.size.y()), nr = steps(r);
    for (int i = 0; i < na; ++i) {
      const double a = 2 * M_PI * i / na;
      for (int k = 0; k <= nz; ++k) local.emplace_back(r * std::cos(a), r * std::sin(a), -half + s.size.y() * k / nz);
    }
    for (int side = -1; side <= 1; side += 2)
      for (int ir = 0; ir <= nr; ++ir) {
        const double rr = r * ir / nr;
        const int nring = std::max(1, steps(2 * M_PI * rr));
        for (int i = 0; i < nring; ++i) {
          const double a = 2 * M_PI * i / nring;
          local.emplace_back(rr * std::cos(a), rr * std::sin(a), side * half);
        }
      }
  } else {
    const double r = s.size.x();
    const int n = steps(M_PI * r);
    for (int i = 0; i <= n; ++i) {
      const double th = M_PI * i / n;
      const int nring = std::max(1, steps(2 * M_PI * r * std::sin(th)));
      for (int k = 0; k < nring; ++k) {
        const double ph = 2 * M_PI * k / nring;
        local.emplace_back(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th));
      }
    }
  }
  std::vector<Eigen::Vector3d> out;
  out.reserve(local.size());
  for (const auto& p : local) out.push_back(s.pose * p);
  return out;
}

/// How deep a point, given in the solid's own frame, lies inside it (metres; <= 0 when outside).
inline double penetrationLocal(const Solid& s, const Eigen::Vector3d& p) {
  switch (s.type) {
    case Geometry::Type::Box: return (0.5 * s.size - p.cwiseAbs()).minCoeff();
    case Geometry::Type::Cylinder:
      return std::min(s.size.x() - std::hypot(p.x(), p.y()), 0.5 * s.size.y() - std::abs(p.z()));
    case Geometry::Type::Sphere: return s.size.x() - p.norm();
  }
  return 0.0;
}

/// How deep a point lies inside a solid (metres; <= 0 when outside).
inline double penetration(const Solid& s, const Eigen::Vector3d& world_point) {
  return penetrationLocal(s, s.pose.inverse() * world_point);
}

/// Distance from a point to a solid (0 inside).
inline double pointDistance(const Solid& s, const Eigen::Vector3d& world_point) {
  const Eigen::Vector3d p = s.pose.inverse() * world_point;
  switch (s.type) {
    case Geometry::Type::Box: return (p.cwiseAbs() - 0.5 * s.size).cwiseMax(0.0).norm();
    case Geometry::Type::Cylinder:
      return std::hypot(std::max(0.0, std::hypot(p.x(), p.y()) - s.size.x()),
                        std::max(0.0, std::abs(p.z()) - 0.5 * s.size.y()));
    case Geometry::Type::Sphere: return std::max(0.0, p.norm() - s.size.x());
  }
  return 0.0;
}

/// Deepest penetration of `a`'s surface points into `b` and of `b`'s into `a`.
inline double deepestPenetration(const Solid& a, const Solid& b, double spacing) {
  double deepest = -1.0;
  const Pose to_a = a.pose.inverse(), to_b = b.pose.inverse();
  for (const auto& p : surfacePoints(a, spacing)) deepest = std::max(deepest, penetrationLocal(b, to_b * p));
  for (const auto& p : surfacePoints(b, spacing)) deepest = std::max(deepest, penetrationLocal(a, to_a * p));
  return deepest;
}

}  // namespace puma_blocks::test
