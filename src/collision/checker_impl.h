#pragma once
// The collision checker's insides, shared by its two files: collision_checker.cpp (the scene flattened into
// primitives and pairs; the queries) and distance_bounds.cpp (the conservative distance bounds over the same data).
// Private to src/collision.

#include "puma_blocks/collision/collision_checker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <new>

#include "ball_cover.h"
#include "primitive_collision.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/model/forward_kinematics.h"
#include "robot_shapes.h"

namespace puma_blocks {

using collision_detail::PlacedPrimitive;
using collision_detail::Primitive;

namespace checker_detail {

// Shapes carried by the arm are tracked in a 64-bit mask per query.
constexpr std::size_t kMaxMovingShapes = 64;
constexpr std::size_t kMaxBalls = kMaxMovingShapes * collision_detail::kMaxCoverBalls;
// Taken off every safe displacement: a state at that distance from contact still counts as free for libccd's
// MPR test (its tolerance is 1e-6), and the bound must never claim a state the narrow phase would reject.
constexpr double kDisplacementMargin = 1e-5;

// A primitive moved by the arm (a link's collision shape, or the held block).
struct MovingShape {
  ObjectId id;
  std::string name;
  int link = -1;   // link it belongs to (self-collision matrix, rigid bodies)
  int frame = -1;  // link whose frame carries it: `link` or, across fixed joints, the link a joint moves
  Primitive primitive;
  Primitive padded;                // inflated by the padding: holds it rounded (the narrow phase's form of it as
                                   // the second shape of a self pair); the distance bounds use it
  Pose origin = Pose::Identity();  // in the frame of link `frame`
  bool origin_turned = false;      // origin's rotation is not the identity
  double radius = 0.0;             // bounding radius about its centre
  double padded_radius = 0.0;      // of `padded`
  bool fixed = false;              // on a link no joint moves (the pedestal)
  // Its cover balls are balls[ball_begin .. ball_end); every ball lies within `cover` (padded: `padded_cover`)
  // of the shape's centre.
  std::uint16_t ball_begin = 0, ball_end = 0;
  double cover = 0.0, padded_cover = 0.0;
  unsigned joints = 0;                  // bit j: joint j moves it
  std::array<double, kDof> reach{};    // its own joint reach (robot_shapes.h: reachBounds)
};

// Distance from a point, in a primitive's frame, to the primitive; 0 inside.
inline double primitiveDistance(const Primitive& p, const Eigen::Vector3d& local) {
  switch (p.type) {
    case Geometry::Type::Box: return (local.cwiseAbs() - 0.5 * p.size).cwiseMax(0.0).norm();
    case Geometry::Type::Cylinder: {
      // sqrt, not std::hypot: this runs hundreds of times a query and needs no overflow care.
      const double radial = std::max(0.0, std::sqrt(local.x() * local.x() + local.y() * local.y()) - p.size.x());
      const double axial = std::max(0.0, std::abs(local.z()) - 0.5 * p.size.y());
      return std::sqrt(radial * radial + axial * axial);
    }
    case Geometry::Type::Sphere: return std::max(0.0, local.norm() - p.size.x());
  }
  return 0.0;
}

// A ball of a moving shape's cover (see ball_cover.h), its centre in the frame of the shape's link.
struct MovingBall {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0, padded_radius = 0.0;
};

// A world object, in the base frame.
struct WorldShape {
  ObjectId id;
  std::string name;
  Primitive primitive;              // as the scene has it (distances)
  Primitive padded;                 // inflated by the padding: holds what the narrow phase tests; for the bounds
  double padding = 0.0;             // its own (CollisionOptions::object_padding, else padding)
  Pose pose = Pose::Identity();
  Pose to_local = Pose::Identity();  // pose.inverse()
  PlacedPrimitive placed{};         // `primitive` at `pose`, rounded by `padding`: what the narrow phase tests

  // Distance from a point (base frame) to the padded shape; 0 inside.
  double paddedDistance(const Eigen::Vector3d& point) const { return primitiveDistance(padded, to_local * point); }
};

// Axis-aligned bounds (base frame) of a world object, for the broad phase: kept apart from WorldShape so the
// broad phase reads a dense array.
struct Bounds {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();

  // Squared distance from a point to the bounds (0 inside).
  double squaredDistance(const Eigen::Vector3d& p) const {
    return ((p - centre).cwiseAbs() - half).cwiseMax(0.0).squaredNorm();
  }
};

struct JointAngleTable;  // joint_angle_table.h

// A self pair that one joint alone turns: its table over that joint's angle (null for the other pairs).
struct SelfPairTable {
  std::shared_ptr<const JointAngleTable> table;
  int joint = -1;
};

struct ShapePair {
  std::uint16_t a = 0, b = 0;  // world pairs: moving a, world b; self pairs: moving a, moving b
};

// What a query reads of a moving shape before the narrow phase, kept dense (MovingShape is large): where its
// centre is (prepare) and, for the shapes with world pairs, their range and the squared bounding radius.
struct ShapeCentre {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // the centre in its frame
  std::size_t frame = 0;
};
struct WorldTest {
  std::size_t shape = 0;
  std::size_t begin = 0, end = 0;  // its world pairs
  std::size_t blocks = 0;          // its first pair with a block: the blocks come last (end when none)
  double radius2 = 0.0;
  Eigen::Vector3d half = Eigen::Vector3d::Zero();  // of the box holding the shape, in its own frame
};

// The largest gap between a turned box (centre, rotation: its axes' columns, half edges) and an axis-aligned
// one along the six face normals: a lower bound on their distance where positive (the boxes' projections on a
// line are that far apart), and never positive for boxes that touch.
inline double boxGap(const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& half,
                     const Bounds& other) {
  const Eigen::Vector3d d = centre - other.centre;
  const Eigen::Matrix3d spread = rotation.cwiseAbs();
  const double world_axes = (d.cwiseAbs() - spread * half - other.half).maxCoeff();
  const Eigen::Vector3d local = rotation.transpose() * d;
  return std::max(world_axes, (local.cwiseAbs() - half - spread.transpose() * other.half).maxCoeff());
}

// Whether the two boxes are farther than kDisplacementMargin apart along one of those normals: a cheap
// separating-axis test, exact where it answers. The wall's bounding sphere test passes the forearm and the upper
// arm whenever they are near it, and the pedestal's the tool's shapes; this rejects most of those pairs without
// libccd.
inline bool boxesApart(const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& half,
                       const Bounds& other) {
  return boxGap(centre, rotation, half, other) > kDisplacementMargin;
}

// The same for two turned boxes (the six face normals; the nine edge-pair axes are left to libccd).
inline bool boxesApart(const Eigen::Vector3d& centre_a, const Eigen::Matrix3d& rotation_a, const Eigen::Vector3d& half_a,
                       const Eigen::Vector3d& centre_b, const Eigen::Matrix3d& rotation_b, const Eigen::Vector3d& half_b) {
  const Eigen::Matrix3d relative = rotation_a.transpose() * rotation_b;  // b's axes in a's frame
  const Eigen::Matrix3d spread = relative.cwiseAbs();
  const Eigen::Vector3d d = rotation_a.transpose() * (centre_b - centre_a);
  if (((d.cwiseAbs() - half_a - spread * half_b).array() > kDisplacementMargin).any()) return true;
  return (((relative.transpose() * d).cwiseAbs() - half_b - spread.transpose() * half_a).array() > kDisplacementMargin)
      .any();
}

// What the distance bounds need of a self pair: the joints moving one shape but not the other and their reach
// over the two shapes; only they change the pair's relative pose.
struct SelfPairMotion {
  std::array<double, kDof> reach{};  // 0 for joints moving both or neither
};

// What a checker holds of the arm alone: its shapes (with the held block), their cover balls and reach, the self
// pairs and their tables. It depends on the arm, the held block and where it is held, the self padding, the
// self-collision matrix and the contacts allowed between the arm's own shapes, and is the same for most of the
// checkers a task builds (a hundred for seed-5, a dozen of them different): it is built once for each and shared
// (arm_side.cpp).
struct ArmSide {
  std::vector<MovingShape> moving;
  std::vector<MovingBall> balls;  // every moving shape's cover, by shape
  std::vector<ShapePair> self_pairs;        // moving x moving
  std::vector<SelfPairMotion> self_motion;  // indexed like self_pairs
  std::vector<SelfPairTable> self_tables;   // indexed like self_pairs
  // By self pair, the squared sum of the bounding radii (the second shape's padded): the broad phase's input.
  std::vector<double> self_reach2;
  std::array<double, kDof> reach{};
  std::size_t frame_count = 0;  // forward kinematics need links 0 .. frame_count - 1: every shape's frame
};

// Everything an ArmSide depends on. The robot is held weakly: a robot freed and another made at its address
// must not match.
struct ArmKey {
  std::weak_ptr<const RobotModel> robot;
  const RobotModel* robot_address = nullptr;
  double self_padding = 0.0;
  int held_block = -1;
  std::string held_name;
  double block_radius = 0.0, block_height = 0.0;
  Pose held_in_tool = Pose::Identity();
  std::vector<std::pair<std::string, std::string>> disabled;  // the matrix's, and the robot it names
  std::string matrix_robot;
  std::vector<std::pair<ObjectId, ObjectId>> arm_contacts;  // allowed contacts between the arm's own shapes

  bool matches(const ArmKey& other) const;
};

// Per-query scratch, on the caller's stack.
struct Scratch {
  // The poses of the first links (the shapes' frames), constructed by prepare() in raw storage: a LinkPoses
  // would construct all kMaxLinks of its poses on every query, a tenth of a free check's overhead.
  alignas(Pose) unsigned char frame_storage[sizeof(Pose) * RobotModel::kMaxLinks];
  Pose* frames = nullptr;
  std::array<Eigen::Vector3d, kMaxMovingShapes> centre;
  std::array<PlacedPrimitive, kMaxMovingShapes> placed;
  std::array<PlacedPrimitive, kMaxMovingShapes> placed_padded;  // unused without padding
  std::uint64_t is_placed = 0, is_placed_padded = 0;
};

// Table and held block are unique, so their index carries no meaning when matching allowed contacts.
inline bool sameObject(const ObjectId& x, const ObjectId& y) {
  if (x.kind != y.kind) return false;
  return x.kind == ObjectId::Kind::Table || x.kind == ObjectId::Kind::HeldBlock || x.index == y.index;
}

inline Eigen::Vector3d halfExtent(const Primitive& p) {
  switch (p.type) {
    case Geometry::Type::Box: return 0.5 * p.size;
    case Geometry::Type::Cylinder: return Eigen::Vector3d(p.size.x(), p.size.x(), 0.5 * p.size.y());
    case Geometry::Type::Sphere: return Eigen::Vector3d::Constant(p.size.x());
  }
  return Eigen::Vector3d::Zero();
}

inline Pose translation(const Eigen::Vector3d& t) {
  Pose p = Pose::Identity();
  p.translation() = t;
  return p;
}

// Puts a shape of `link`, at `origin` in that link's frame, into the frame of the nearest link at or above it
// that a joint moves (or the root): the fixed links below it then need no forward kinematics of their own.
inline void setFrame(const RobotModel& robot, int link, const Pose& origin, MovingShape& m) {
  Pose o = origin;
  int l = link;
  for (const Link* k = &robot.links()[static_cast<std::size_t>(l)]; k->joint < 0 && k->parent >= 0;
       k = &robot.links()[static_cast<std::size_t>(l)]) {
    o = k->joint_origin * o;
    l = k->parent;
  }
  m.frame = l;
  m.origin = o;
  m.origin_turned = !o.linear().isIdentity(0.0);
}

inline Geometry toGeometry(const Primitive& p, const Pose& pose) {
  Geometry g;
  g.type = p.type;
  g.size = p.size;
  g.origin = pose;
  return g;
}

}  // namespace checker_detail

using namespace checker_detail;

// The arm side's members (moving, balls, self_pairs, ...) are its own, copied from the checker that built them.
struct CollisionChecker::Impl : ArmSide {
  std::shared_ptr<const RobotModel> robot;
  SceneGeometry scene;
  WorldState world;
  Pose base = Pose::Identity();
  double padding = 0.0;       // world objects
  double self_padding = 0.0;  // self pairs
  std::vector<std::pair<ObjectId, double>> object_padding;
  std::vector<WorldShape> fixed_world;
  std::vector<Bounds> world_bounds;  // indexed like fixed_world
  std::vector<ShapePair> world_pairs;  // moving (not fixed) shape x world shape, grouped by moving shape
  // world_pairs[world_range[i] .. world_range[i + 1]) are moving shape i's; those from block_start[i] on are
  // with the blocks (the last world objects).
  std::vector<std::size_t> world_range;
  std::vector<std::size_t> block_start;
  Bounds world_union;  // around every world object: one test rules a shape out of all of them
  Bounds block_union;  // around every block (they stand together on the table): the same for the blocks
  // The broad phase's inputs, dense: by moving shape; the shapes with world pairs (and ArmSide::self_reach2).
  std::vector<ShapeCentre> centres;
  std::vector<WorldTest> world_tests;
  // Pairs of fixed shapes with the world never change: tested once here.
  std::vector<CollisionPair> static_collisions;

  bool allowed(const ObjectId& x, const ObjectId& y) const {
    for (const auto& c : world.allowed_contacts) {
      if ((sameObject(c.first, x) && sameObject(c.second, y)) || (sameObject(c.first, y) && sameObject(c.second, x)))
        return true;
    }
    return false;
  }

  void build(const SelfCollisionMatrix& matrix);
  void addMovingShapes();
  void addWorldShapes();
  void addSelfPairs(const SelfCollisionMatrix& matrix);
  void addWorldPairs();
  void addCoverBalls();
  void testFixedPairs();
  // The arm side (arm_side.cpp): its key for this checker, the one built for an equal key (null if none), this
  // checker's copied in, and this checker's stored for the next.
  ArmKey armKey(const SelfCollisionMatrix& matrix) const;
  static std::shared_ptr<const ArmSide> findArmSide(const ArmKey& key);
  void adopt(const ArmSide& arm);
  void storeArmSide(ArmKey key) const;

  // Forward kinematics and the shapes' centres; nothing is placed for the narrow phase yet.
  void prepare(const JointVector& q, Scratch& s) const {
    Pose* frames = reinterpret_cast<Pose*>(s.frame_storage);
    for (std::size_t i = 0; i < frame_count; ++i) ::new (static_cast<void*>(frames + i)) Pose;
    s.frames = std::launder(frames);
    computeLinkPoses(*robot, q, s.frames, frame_count);
    for (std::size_t i = 0; i < centres.size(); ++i) s.centre[i] = s.frames[centres[i].frame] * centres[i].offset;
    s.is_placed = s.is_placed_padded = 0;
  }

  Pose shapePose(const Scratch& s, std::size_t i) const {
    return s.frames[static_cast<std::size_t>(moving[i].frame)] * moving[i].origin;
  }

  Eigen::Matrix3d shapeRotation(const Scratch& s, std::size_t i) const {
    const MovingShape& m = moving[i];
    const auto& rotation = s.frames[static_cast<std::size_t>(m.frame)].linear();
    if (m.origin_turned) return rotation * m.origin.linear();
    return rotation;
  }

  // The shape's placement from its frame's rotation and its centre (prepare() has it), no pose product.
  void place(const Scratch& s, std::size_t i, PlacedPrimitive& out, double rounding = 0.0) const {
    const MovingShape& m = moving[i];
    const auto& rotation = s.frames[static_cast<std::size_t>(m.frame)].linear();
    if (m.origin_turned)
      collision_detail::place(m.primitive, rotation * m.origin.linear(), s.centre[i], out, rounding);
    else
      collision_detail::place(m.primitive, rotation, s.centre[i], out, rounding);
  }

  const PlacedPrimitive& placed(Scratch& s, std::size_t i) const {
    const std::uint64_t bit = std::uint64_t{1} << i;
    if (!(s.is_placed & bit)) {
      place(s, i, s.placed[i]);
      s.is_placed |= bit;
    }
    return s.placed[i];
  }

  // The shape as the second of a self pair tests it: rounded by the padding (exact; `padded`, its inflated
  // box or cylinder, a superset, serves the distance bounds).
  const PlacedPrimitive& placedPadded(Scratch& s, std::size_t i) const {
    if (self_padding == 0.0) return placed(s, i);
    const std::uint64_t bit = std::uint64_t{1} << i;
    if (!(s.is_placed_padded & bit)) {
      place(s, i, s.placed_padded[i], self_padding);
      s.is_placed_padded |= bit;
    }
    return s.placed_padded[i];
  }

  // Runs broad and narrow phase over the world pairs, then the self pairs; `visit(is_world, pair, hit)` is
  // called for every pair reaching the narrow phase and returns true to stop.
  template <typename Visit>
  void forEachNarrowPhase(Scratch& s, Visit&& visit) const {
    for (const WorldTest& t : world_tests) {
      const Eigen::Vector3d& c = s.centre[t.shape];
      if (world_union.squaredDistance(c) > t.radius2) continue;
      Eigen::Matrix3d rotation;
      bool turned = false;  // rotation computed
      for (std::size_t k = t.begin; k < t.end; ++k) {
        if (k == t.blocks && block_union.squaredDistance(c) > t.radius2) break;
        const ShapePair& p = world_pairs[k];
        if (world_bounds[p.b].squaredDistance(c) > t.radius2) continue;
        if (!turned) {
          rotation = shapeRotation(s, t.shape);
          turned = true;
        }
        if (boxesApart(c, rotation, t.half, world_bounds[p.b])) continue;
        const bool hit = collision_detail::intersect(placed(s, p.a), fixed_world[p.b].placed);
        if (visit(true, p, hit)) return;
      }
    }
    for (std::size_t k = 0; k < self_pairs.size(); ++k) {
      const ShapePair& p = self_pairs[k];
      if ((s.centre[p.a] - s.centre[p.b]).squaredNorm() > self_reach2[k]) continue;
      // The second shape as tested, rounded by the self padding, lies in its box grown by the padding.
      if (boxesApart(s.centre[p.a], shapeRotation(s, p.a), halfExtent(moving[p.a].primitive), s.centre[p.b],
                     shapeRotation(s, p.b), halfExtent(moving[p.b].primitive) + Eigen::Vector3d::Constant(self_padding)))
        continue;
      const bool hit = collision_detail::intersect(placed(s, p.a), placedPadded(s, p.b));
      if (visit(false, p, hit)) return;
    }
  }

  // Smallest distance from the shapes the joints move to the world, with the pair realising it. Fixed links
  // (the pedestal) are left out: their distance is a constant no motion changes.
  // `at_most`: the result is min(distance, at_most); pairs that cannot come below it are skipped.
  double nearestWorld(Scratch& s, std::string* robot_name, std::string* world_name,
                      double at_most = std::numeric_limits<double>::infinity()) const;

  // The smallest of gap / rate over the checked pairs (less a margin), 0 if any gap is not positive: the
  // shared core of safeDisplacement and safeMotionFraction. `speeds.world(i)` bounds how fast moving shape i
  // approaches a fixed object, `speeds.self(k)` how fast self pair k closes, per unit of the returned measure;
  // `speeds.sharperWorld(i, rate)` may lower shape i's, at a higher cost, where the plain one settles nothing.
  // `cap`: a result this large is as good as any larger one (pairs that cannot lower it are not refined).
  template <typename Speeds>
  double safeBound(const Scratch& s, Speeds& speeds, double cap) const;
  // Lower bound on self pair k's gap (padding included), from its cover balls and exact shapes.
  // `enough`: a gap at least this large is as good as any larger one to the caller, who gets at least
  // `enough` back then (pairs that cannot come below it, and the exact part, are skipped).
  double selfGap(const Scratch& s, const Eigen::Vector3d* centre, std::size_t k, double enough) const;
};

namespace checker_detail {
// A plain loop: std::all_of over the array was an out-of-line call on every query.
inline bool finite(const JointVector& q) {
  bool all = true;
  for (const double v : q) all &= std::isfinite(v);
  return all;
}
}  // namespace checker_detail

}  // namespace puma_blocks
