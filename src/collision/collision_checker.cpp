// The collision checker: the scene flattened at construction into primitives and a list of pairs to test;
// each query runs forward kinematics, a bounding-sphere broad phase and FCL's narrow phase on what survives.
// Everything is expressed in the arm's base frame (world objects are moved there once), so a query never
// touches the base pose.

#include "puma_blocks/collision/collision_checker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>

#include "ball_cover.h"
#include "primitive_collision.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/model/forward_kinematics.h"
#include "robot_shapes.h"

namespace puma_blocks {

using collision_detail::PlacedPrimitive;
using collision_detail::Primitive;

namespace {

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
double primitiveDistance(const Primitive& p, const Eigen::Vector3d& local) {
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
  double radius2 = 0.0;
};

// What the distance bounds need of a self pair: the joints moving one shape but not the other and their reach
// over the two shapes; only they change the pair's relative pose.
struct SelfPairMotion {
  std::array<double, kDof> reach{};  // 0 for joints moving both or neither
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
bool sameObject(const ObjectId& x, const ObjectId& y) {
  if (x.kind != y.kind) return false;
  return x.kind == ObjectId::Kind::Table || x.kind == ObjectId::Kind::HeldBlock || x.index == y.index;
}

Eigen::Vector3d halfExtent(const Primitive& p) {
  switch (p.type) {
    case Geometry::Type::Box: return 0.5 * p.size;
    case Geometry::Type::Cylinder: return Eigen::Vector3d(p.size.x(), p.size.x(), 0.5 * p.size.y());
    case Geometry::Type::Sphere: return Eigen::Vector3d::Constant(p.size.x());
  }
  return Eigen::Vector3d::Zero();
}

Pose translation(const Eigen::Vector3d& t) {
  Pose p = Pose::Identity();
  p.translation() = t;
  return p;
}

// Puts a shape of `link`, at `origin` in that link's frame, into the frame of the nearest link at or above it
// that a joint moves (or the root): the fixed links below it then need no forward kinematics of their own.
void setFrame(const RobotModel& robot, int link, const Pose& origin, MovingShape& m) {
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

Geometry toGeometry(const Primitive& p, const Pose& pose) {
  Geometry g;
  g.type = p.type;
  g.size = p.size;
  g.origin = pose;
  return g;
}

}  // namespace

struct CollisionChecker::Impl {
  std::shared_ptr<const RobotModel> robot;
  SceneGeometry scene;
  WorldState world;
  Pose base = Pose::Identity();
  double padding = 0.0;       // world objects
  double self_padding = 0.0;  // self pairs
  std::vector<std::pair<ObjectId, double>> object_padding;
  std::vector<MovingShape> moving;
  std::vector<MovingBall> balls;  // every moving shape's cover, by shape
  std::vector<WorldShape> fixed_world;
  std::vector<Bounds> world_bounds;  // indexed like fixed_world
  std::vector<ShapePair> world_pairs;  // moving (not fixed) shape x world shape, grouped by moving shape
  // world_pairs[world_range[i] .. world_range[i + 1]) are moving shape i's.
  std::vector<std::size_t> world_range;
  Bounds world_union;  // around every world object: one test rules a shape out of all of them
  std::vector<ShapePair> self_pairs;   // moving x moving
  std::vector<SelfPairMotion> self_motion;  // indexed like self_pairs
  // The broad phase's inputs, dense: by moving shape; the shapes with world pairs; by self pair, the squared
  // sum of the bounding radii (the second shape's padded).
  std::vector<ShapeCentre> centres;
  std::vector<WorldTest> world_tests;
  std::vector<double> self_reach2;
  // Pairs of fixed shapes with the world never change: tested once here.
  std::vector<CollisionPair> static_collisions;
  std::array<double, kDof> reach{};
  std::size_t frame_count = 0;  // forward kinematics need links 0 .. frame_count - 1: every shape's frame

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
  void addPairs(const SelfCollisionMatrix& matrix);
  void addCoverBalls();
  void testFixedPairs();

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
      for (std::size_t k = t.begin; k < t.end; ++k) {
        const ShapePair& p = world_pairs[k];
        if (world_bounds[p.b].squaredDistance(c) > t.radius2) continue;
        const bool hit = collision_detail::intersect(placed(s, p.a), fixed_world[p.b].placed);
        if (visit(true, p, hit)) return;
      }
    }
    for (std::size_t k = 0; k < self_pairs.size(); ++k) {
      const ShapePair& p = self_pairs[k];
      if ((s.centre[p.a] - s.centre[p.b]).squaredNorm() > self_reach2[k]) continue;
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
  // shared core of safeDisplacement and safeMotionFraction. `worldRate(i)` bounds how fast moving shape i
  // approaches a fixed object, `selfRate(k)` how fast self pair k closes, per unit of the returned measure.
  // `cap`: a result this large is as good as any larger one (pairs that cannot lower it are not refined).
  template <typename WorldRate, typename SelfRate>
  double safeBound(const Scratch& s, WorldRate&& worldRate, SelfRate&& selfRate, double cap) const;
  // Lower bound on self pair k's gap (padding included), from its cover balls and exact shapes.
  // `enough`: a gap at least this large is as good as any larger one to the caller, who gets at least
  // `enough` back then (pairs that cannot come below it, and the exact part, are skipped).
  double selfGap(const Scratch& s, const Eigen::Vector3d* centre, std::size_t k, double enough) const;
};

void CollisionChecker::Impl::build(const SelfCollisionMatrix& matrix) {
  matrix.validate(*robot);
  const std::size_t blocks = scene.block_names.size();
  if (world.block_positions.size() != blocks)
    throw InputError("WorldState", "block_positions",
                     "has " + std::to_string(world.block_positions.size()) + " entries; the scenario has " +
                         std::to_string(blocks) + " blocks");
  if (world.held_block < -1 || world.held_block >= static_cast<int>(blocks))
    throw InputError("WorldState", "held_block",
                     "is " + std::to_string(world.held_block) + "; expected -1 or a block index below " +
                         std::to_string(blocks));
  base = scene.base;
  addMovingShapes();
  for (const MovingShape& m : moving) frame_count = std::max(frame_count, static_cast<std::size_t>(m.frame) + 1);
  addWorldShapes();
  addPairs(matrix);
  testFixedPairs();
  addCoverBalls();
  std::vector<collision_detail::RobotShape> swept;
  for (const MovingShape& m : moving) swept.push_back({m.frame, m.primitive, m.origin, m.radius});
  reach = collision_detail::reachBounds(*robot, swept);
}

void CollisionChecker::Impl::addMovingShapes() {
  for (const collision_detail::RobotShape& r : collision_detail::robotShapes(*robot)) {
    MovingShape m;
    m.id = ObjectId{ObjectId::Kind::Link, r.link};
    m.name = robot->links()[static_cast<std::size_t>(r.link)].name;
    m.link = r.link;
    m.primitive = r.primitive;
    setFrame(*robot, r.link, r.origin, m);
    m.radius = r.radius;
    m.padded = collision_detail::inflated(m.primitive, self_padding);
    m.padded_radius = collision_detail::boundingRadius(m.padded);
    m.fixed = robot->drivingJoint(r.link) < 0;
    moving.push_back(m);
  }
  if (world.held_block >= 0) {
    MovingShape m;
    m.id = ObjectId{ObjectId::Kind::HeldBlock, world.held_block};
    m.name = "held:" + scene.block_names[static_cast<std::size_t>(world.held_block)];
    m.link = robot->toolLink();
    m.primitive = Primitive{Geometry::Type::Cylinder, Eigen::Vector3d(scene.block_radius, scene.block_height, 0)};
    setFrame(*robot, m.link, world.held_in_tool, m);
    m.radius = collision_detail::boundingRadius(m.primitive);
    m.padded = collision_detail::inflated(m.primitive, self_padding);
    m.padded_radius = collision_detail::boundingRadius(m.padded);
    moving.push_back(m);
  }
  if (moving.size() > kMaxMovingShapes)
    throw InputError(robot->source(), "robot",
                     "has " + std::to_string(moving.size()) + " collision primitives (with the held block); at most " +
                         std::to_string(kMaxMovingShapes) + " are supported");
}

void CollisionChecker::Impl::addWorldShapes() {
  const Pose to_base = base.inverse();
  const auto add = [&](ObjectId id, std::string name, Primitive primitive, const Pose& world_pose) {
    WorldShape w;
    w.id = id;
    w.name = std::move(name);
    w.primitive = primitive;
    w.padding = padding;
    for (const auto& [object, own] : object_padding)
      if (object == id) w.padding = own;
    w.padded = collision_detail::inflated(primitive, w.padding);
    w.pose = to_base * world_pose;
    w.to_local = w.pose.inverse();
    collision_detail::place(w.primitive, w.pose, w.placed, w.padding);  // exact: rounded by the padding
    fixed_world.push_back(w);
    // The box around the padded object's own bounding box, turned into the base frame.
    world_bounds.push_back({w.pose.translation(), w.pose.linear().cwiseAbs() * halfExtent(w.padded)});
  };
  // A scenario built without a table leaves its box empty.
  if ((scene.table.size.array() > 0.0).all())
    add(ObjectId{ObjectId::Kind::Table, 0}, "table", Primitive{Geometry::Type::Box, scene.table.size},
        translation(scene.table.center));
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    const Obstacle& o = scene.obstacles[i];
    const Primitive p = o.shape == Obstacle::Shape::Box
                            ? Primitive{Geometry::Type::Box, o.size}
                            : Primitive{Geometry::Type::Cylinder, Eigen::Vector3d(o.radius, o.height, 0.0)};
    add(ObjectId{ObjectId::Kind::Obstacle, static_cast<int>(i)}, o.name, p, translation(o.center));
  }
  const Primitive block{Geometry::Type::Cylinder, Eigen::Vector3d(scene.block_radius, scene.block_height, 0.0)};
  for (std::size_t i = 0; i < scene.block_names.size(); ++i) {
    if (static_cast<int>(i) == world.held_block) continue;
    add(ObjectId{ObjectId::Kind::Block, static_cast<int>(i)}, "block:" + scene.block_names[i], block,
        translation(world.block_positions[i]));
  }
}

void CollisionChecker::Impl::addPairs(const SelfCollisionMatrix& matrix) {
  const auto& links = robot->links();
  const std::size_t n_links = links.size();
  std::vector<bool> disabled(n_links * n_links, false);
  for (const auto& d : matrix.disabled) {
    const auto a = static_cast<std::size_t>(robot->linkIndex(d.first));
    const auto b = static_cast<std::size_t>(robot->linkIndex(d.second));
    disabled[a * n_links + b] = disabled[b * n_links + a] = true;
  }
  // The held block sits in the end effector: the links fixed at or below the flange hold it.
  const std::vector<int> bodies = collision_detail::rigidBodies(*robot);
  const auto holdsBlock = [&](int link) {
    for (int l = link; l >= 0 && bodies[static_cast<std::size_t>(l)] == bodies[static_cast<std::size_t>(link)];
         l = links[static_cast<std::size_t>(l)].parent)
      if (l == robot->flangeLink()) return true;
    return false;
  };

  for (std::size_t i = 0; i < moving.size(); ++i) {
    world_range.push_back(world_pairs.size());
    for (std::size_t j = i + 1; j < moving.size(); ++j) {
      const MovingShape& a = moving[i];
      const MovingShape& b = moving[j];
      if (a.fixed && b.fixed) continue;  // never move relative to each other
      if (allowed(a.id, b.id)) continue;
      const bool a_link = a.id.kind == ObjectId::Kind::Link, b_link = b.id.kind == ObjectId::Kind::Link;
      if (a_link && b_link) {
        if (a.link == b.link || disabled[static_cast<std::size_t>(a.link) * n_links + static_cast<std::size_t>(b.link)])
          continue;
      } else if (holdsBlock(a_link ? a.link : b.link)) {
        continue;
      }
      self_pairs.push_back({static_cast<std::uint16_t>(i), static_cast<std::uint16_t>(j)});
    }
    for (std::size_t k = 0; k < fixed_world.size(); ++k) {
      if (moving[i].fixed || allowed(moving[i].id, fixed_world[k].id)) continue;
      world_pairs.push_back({static_cast<std::uint16_t>(i), static_cast<std::uint16_t>(k)});
    }
  }
  world_range.push_back(world_pairs.size());
  for (std::size_t i = 0; i < moving.size(); ++i) {
    centres.push_back({moving[i].origin.translation(), static_cast<std::size_t>(moving[i].frame)});
    if (world_range[i] < world_range[i + 1])
      world_tests.push_back({i, world_range[i], world_range[i + 1], moving[i].radius * moving[i].radius});
  }
  for (const ShapePair& p : self_pairs) {
    const double r = moving[p.a].radius + moving[p.b].padded_radius;
    self_reach2.push_back(r * r);
  }
  if (!world_bounds.empty()) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const Bounds& b : world_bounds) {
      lo = lo.cwiseMin(b.centre - b.half);
      hi = hi.cwiseMax(b.centre + b.half);
    }
    world_union = Bounds{0.5 * (lo + hi), 0.5 * (hi - lo)};
  }
}

void CollisionChecker::Impl::testFixedPairs() {
  LinkPoses poses;
  computeLinkPoses(*robot, JointVector{}, poses);
  for (const MovingShape& m : moving) {
    if (!m.fixed) continue;
    PlacedPrimitive placed;
    collision_detail::place(m.primitive, poses.pose[static_cast<std::size_t>(m.frame)] * m.origin, placed);
    for (const WorldShape& w : fixed_world) {
      if (!allowed(m.id, w.id) && collision_detail::intersect(placed, w.placed))
        static_collisions.push_back({m.name, w.name});
    }
  }
}

void CollisionChecker::Impl::addCoverBalls() {
  for (MovingShape& m : moving) {
    m.ball_begin = static_cast<std::uint16_t>(balls.size());
    for (const collision_detail::CoverBall& b : collision_detail::ballCover(m.primitive, self_padding)) {
      const double offset = b.centre.norm();  // from the shape's centre
      m.cover = std::max(m.cover, offset + b.radius);
      m.padded_cover = std::max(m.padded_cover, offset + b.padded_radius);
      balls.push_back(MovingBall{m.origin * b.centre, b.radius, b.padded_radius});
    }
    m.ball_end = static_cast<std::uint16_t>(balls.size());
    m.joints = collision_detail::movingJoints(*robot, m.frame);
    m.reach = collision_detail::reachBounds(*robot, {collision_detail::RobotShape{m.frame, m.primitive, m.origin, m.radius}});
  }
  for (const ShapePair& p : self_pairs) {
    const MovingShape& a = moving[p.a];
    const MovingShape& b = moving[p.b];
    SelfPairMotion motion;
    const std::array<double, kDof> both = collision_detail::reachBounds(
        *robot, {collision_detail::RobotShape{a.frame, a.primitive, a.origin, a.radius},
                 collision_detail::RobotShape{b.frame, b.primitive, b.origin, b.radius}});
    const unsigned relative = a.joints ^ b.joints;
    for (std::size_t j = 0; j < kDof; ++j)
      if (relative & (1u << j)) motion.reach[j] = both[j];
    self_motion.push_back(motion);
  }
  if (balls.size() > kMaxBalls)
    throw InputError(robot->source(), "robot", "needs more than " + std::to_string(kMaxBalls) + " cover balls");
}

double CollisionChecker::Impl::selfGap(const Scratch& s, const Eigen::Vector3d* centre, std::size_t k,
                                       double enough) const {
  const ShapePair& p = self_pairs[k];
  const MovingShape& a = moving[p.a];
  const MovingShape& b = moving[p.b];
  // The narrow phase tests a against b inflated. Two lower bounds of that gap, the larger kept: a's balls to
  // b's padded balls, and b's padded balls to a's exact shape (points of a and ball centres, which are points
  // of b, are all the bound's reasoning moves).
  // Ball pairs that cannot come below both the gap found so far and `enough` are skipped on their squared
  // centre distance (no sqrt), and so is a ball of a whose distance from b's centre shows that none of b's
  // balls (all within padded_cover of it) can.
  double ball_gap = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d& b_centre = s.centre[p.b];
  for (std::size_t i = a.ball_begin; i < a.ball_end; ++i) {
    const double row_reach = std::min(ball_gap, enough) + balls[i].radius + b.padded_cover;
    if (row_reach >= 0.0 && (centre[i] - b_centre).squaredNorm() >= row_reach * row_reach) continue;
    for (std::size_t j = b.ball_begin; j < b.ball_end; ++j) {
      const double radii = balls[i].radius + balls[j].padded_radius;
      const double reach = std::min(ball_gap, enough) + radii;
      const double d2 = (centre[i] - centre[j]).squaredNorm();
      if (reach >= 0.0 && d2 >= reach * reach) continue;
      ball_gap = std::min(ball_gap, std::sqrt(d2) - radii);
    }
  }
  if (ball_gap >= enough) return enough;  // every pair skipped: the gap is at least `enough`
  const Pose to_a = shapePose(s, p.a).inverse();
  double b_to_a = std::numeric_limits<double>::infinity();
  for (std::size_t j = b.ball_begin; j < b.ball_end; ++j)
    b_to_a = std::min(b_to_a, primitiveDistance(a.primitive, to_a * centre[j]) - balls[j].padded_radius);
  return std::max(ball_gap, b_to_a);
}

template <typename WorldRate, typename SelfRate>
double CollisionChecker::Impl::safeBound(const Scratch& s, WorldRate&& worldRate, SelfRate&& selfRate,
                                         double cap) const {
  // Ball centres are points of their shapes: they move no faster than the shapes, and a ball keeps holding its
  // piece about its moved centre. A gap g closing at rate r stays open for g / r.
  // Ball centres are placed per shape on first need: most shapes are cleared by their box tests alone.
  std::array<Eigen::Vector3d, kMaxBalls> centre;
  std::uint64_t has_centres = 0;
  const auto placeBalls = [&](std::size_t i) {
    if (has_centres & (std::uint64_t{1} << i)) return;
    has_centres |= std::uint64_t{1} << i;
    const MovingShape& m = moving[i];
    const Pose& link = s.frames[static_cast<std::size_t>(m.frame)];
    for (std::size_t k = m.ball_begin; k < m.ball_end; ++k) centre[k] = link * balls[k].centre;
  };
  double best = cap;
  const auto consider = [&](double gap, double rate) {
    if (gap <= kDisplacementMargin) return false;  // touching, or the bound cannot tell
    if (rate > 0.0) best = std::min(best, (gap - kDisplacementMargin) / rate);
    return true;
  };
  // A lower bound of a gap that cannot lower `best` need not be refined. The bound is sqrt(d2) - offset: it is
  // compared squared (a sqrt saved per test; the margin covers the rounding).
  const auto settled = [&](double d2, double offset, double rate) {
    const double need = kDisplacementMargin + (rate > 0.0 ? best * rate : 0.0);
    const double reach = need + offset;
    return reach < 0.0 || (rate > 0.0 ? d2 >= reach * reach : d2 > reach * reach);
  };
  for (std::size_t i = 0; i < moving.size(); ++i) {
    if (world_range[i] == world_range[i + 1]) continue;
    const MovingShape& m = moving[i];
    const double rate = worldRate(i);
    // The union box and each object's box are no farther than the object, and the balls lie within `cover`
    // of the shape's centre: cheap ways to skip a shape, an object, a ball.
    if (settled(world_union.squaredDistance(s.centre[i]), m.cover, rate)) continue;
    for (std::size_t w = world_range[i]; w < world_range[i + 1]; ++w) {
      const std::size_t b = world_pairs[w].b;
      if (settled(world_bounds[b].squaredDistance(s.centre[i]), m.cover, rate)) continue;
      placeBalls(i);
      for (std::size_t k = m.ball_begin; k < m.ball_end; ++k) {
        const double r = balls[k].radius;
        if (settled(world_bounds[b].squaredDistance(centre[k]), r, rate)) continue;
        if (!consider(fixed_world[b].paddedDistance(centre[k]) - r, rate)) return 0.0;
      }
    }
  }
  for (std::size_t k = 0; k < self_pairs.size(); ++k) {
    const ShapePair& p = self_pairs[k];
    const double rate = selfRate(k);
    if (settled((s.centre[p.a] - s.centre[p.b]).squaredNorm(), moving[p.a].cover + moving[p.b].padded_cover, rate))
      continue;
    const double enough = rate > 0.0 ? best * rate + kDisplacementMargin : std::numeric_limits<double>::infinity();
    placeBalls(p.a);
    placeBalls(p.b);
    const double need = std::max(enough, 2.0 * kDisplacementMargin);
    const double gap = selfGap(s, centre.data(), k, need);
    if (gap >= need) continue;  // cannot lower `best` (and dividing it back could round it down)
    if (!consider(gap, rate)) return 0.0;
  }
  return best;
}

double CollisionChecker::Impl::nearestWorld(Scratch& s, std::string* robot_name, std::string* world_name,
                                            double at_most) const {
  // Lower bound of a pair's distance: its bounding sphere to the world box.
  const auto lowerBound = [&](const ShapePair& p) {
    return std::max(0.0, std::sqrt(world_bounds[p.b].squaredDistance(s.centre[p.a])) - moving[p.a].radius);
  };
  double best = at_most;
  const ShapePair* best_pair = nullptr;
  const auto consider = [&](const ShapePair& p) {
    if (lowerBound(p) >= best) return;
    const double d = std::max(0.0, collision_detail::distance(moving[p.a].primitive, shapePose(s, p.a),
                                                              fixed_world[p.b].primitive, fixed_world[p.b].pose) -
                                       fixed_world[p.b].padding);
    if (d < best) {
      best = d;
      best_pair = &p;
    }
  };
  // The pair with the smallest bound first, so that the bound prunes most of the others.
  const auto first = std::min_element(world_pairs.begin(), world_pairs.end(),
                                      [&](const ShapePair& x, const ShapePair& y) { return lowerBound(x) < lowerBound(y); });
  if (first != world_pairs.end()) consider(*first);
  for (const ShapePair& p : world_pairs) consider(p);
  if (robot_name && world_name && best_pair) {
    *robot_name = moving[best_pair->a].name;
    *world_name = fixed_world[best_pair->b].name;
  }
  return best;
}

SceneGeometry SceneGeometry::of(const Scenario& scenario) {
  SceneGeometry g;
  g.base = scenario.basePose();
  g.table = scenario.table;
  g.obstacles = scenario.obstacles;
  g.block_radius = scenario.block_radius;
  g.block_height = scenario.block_height;
  for (const Block& b : scenario.blocks) g.block_names.push_back(b.name);
  return g;
}

CollisionChecker::CollisionChecker(std::shared_ptr<const RobotModel> robot, const Scenario& scenario,
                                   const WorldState& world, const SelfCollisionMatrix& self_collision)
    : CollisionChecker(std::move(robot), SceneGeometry::of(scenario), world, self_collision, CollisionOptions{}) {}

CollisionChecker::CollisionChecker(std::shared_ptr<const RobotModel> robot, const Scenario& scenario,
                                   const WorldState& world, const SelfCollisionMatrix& self_collision,
                                   const CollisionOptions& options)
    : CollisionChecker(std::move(robot), SceneGeometry::of(scenario), world, self_collision, options) {}

CollisionChecker::CollisionChecker(std::shared_ptr<const RobotModel> robot, SceneGeometry scene,
                                   const WorldState& world, const SelfCollisionMatrix& self_collision,
                                   const CollisionOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (!robot) throw InputError("CollisionChecker", "robot", "is null");
  if (!(std::isfinite(options.padding) && options.padding >= 0.0))
    throw InputError("CollisionOptions", "padding",
                     "is " + std::to_string(options.padding) + "; expected a finite distance >= 0 (metres)");
  impl_->padding = options.padding;
  for (const auto& [object, own] : options.object_padding)
    if (!(std::isfinite(own) && own >= 0.0))
      throw InputError("CollisionOptions", "object_padding",
                       "has " + std::to_string(own) + "; expected a finite distance >= 0 (metres)");
  impl_->object_padding = options.object_padding;
  impl_->self_padding = options.self_padding < 0.0 ? options.padding : options.self_padding;
  if (!std::isfinite(impl_->self_padding))
    throw InputError("CollisionOptions", "self_padding", "expected a finite distance (metres; negative: padding)");
  impl_->robot = std::move(robot);
  impl_->scene = std::move(scene);
  impl_->world = world;
  impl_->build(self_collision);
}

CollisionChecker::~CollisionChecker() = default;
CollisionChecker::CollisionChecker(CollisionChecker&&) noexcept = default;
CollisionChecker& CollisionChecker::operator=(CollisionChecker&&) noexcept = default;

namespace {
// A plain loop: std::all_of over the array was an out-of-line call on every query.
bool finite(const JointVector& q) {
  bool all = true;
  for (const double v : q) all &= std::isfinite(v);
  return all;
}
}  // namespace

bool CollisionChecker::isValid(const JointVector& q) const {
  const Impl& m = *impl_;
  if (!m.static_collisions.empty() || !finite(q)) return false;
  Scratch s;
  m.prepare(q, s);
  bool hit = false;
  m.forEachNarrowPhase(s, [&hit](bool, const ShapePair&, bool h) { return hit = h; });
  return !hit;
}

double CollisionChecker::clearance(const JointVector& q) const {
  return clearance(q, std::numeric_limits<double>::infinity());
}

double CollisionChecker::clearance(const JointVector& q, double at_most) const {
  if (!finite(q)) return 0.0;
  Scratch s;
  impl_->prepare(q, s);
  bool hit = !impl_->static_collisions.empty();
  if (!hit) impl_->forEachNarrowPhase(s, [&hit](bool, const ShapePair&, bool h) { return hit = h; });
  return hit ? 0.0 : impl_->nearestWorld(s, nullptr, nullptr, at_most);
}

double CollisionChecker::safeDisplacement(const JointVector& q) const {
  if (!impl_->static_collisions.empty() || !finite(q)) return 0.0;
  Scratch s;
  impl_->prepare(q, s);
  // Any point moves at most D: a shape approaches the world by D, a self pair closes by 2 D.
  return impl_->safeBound(
      s, [](std::size_t) { return 1.0; }, [](std::size_t) { return 2.0; }, std::numeric_limits<double>::infinity());
}

double CollisionChecker::safeMotionFraction(const JointVector& q, const JointVector& dq, double enough) const {
  const Impl& m = *impl_;
  if (!m.static_collisions.empty() || !finite(q) || !finite(dq) || !(enough > 0.0)) return 0.0;
  Scratch s;
  m.prepare(q, s);
  const auto rate = [&](const std::array<double, kDof>& reach) {
    double r = 0.0;
    for (std::size_t j = 0; j < kDof; ++j) r += std::abs(dq[j]) * reach[j];
    return r;
  };
  return m.safeBound(
      s, [&](std::size_t i) { return rate(m.moving[i].reach); },
      [&](std::size_t k) { return rate(m.self_motion[k].reach); }, enough);
}

CollisionReport CollisionChecker::report(const JointVector& q) const {
  const Impl& m = *impl_;
  CollisionReport r;
  r.within_limits = m.robot->withinLimits(q);
  if (!finite(q)) {
    r.valid = false;
    return r;
  }
  Scratch s;
  m.prepare(q, s);
  r.pairs = m.static_collisions;
  // The nearest pair of a colliding configuration is its first world collision.
  if (!r.pairs.empty()) {
    r.nearest_robot = r.pairs.front().first;
    r.nearest_world = r.pairs.front().second;
  }
  bool world_hit = !r.pairs.empty();
  m.forEachNarrowPhase(s, [&](bool is_world, const ShapePair& p, bool hit) {
    if (!hit) return false;
    CollisionPair c{m.moving[p.a].name, is_world ? m.fixed_world[p.b].name : m.moving[p.b].name};
    const bool seen = std::any_of(r.pairs.begin(), r.pairs.end(), [&](const CollisionPair& o) {
      return o.first == c.first && o.second == c.second;
    });
    if (is_world && !world_hit) {
      r.nearest_robot = c.first;
      r.nearest_world = c.second;
      world_hit = true;
    }
    if (!seen) r.pairs.push_back(std::move(c));
    return false;
  });
  if (world_hit) {
    r.clearance = 0.0;
  } else {
    const double d = m.nearestWorld(s, &r.nearest_robot, &r.nearest_world);
    r.clearance = r.pairs.empty() ? d : 0.0;
  }
  r.valid = r.within_limits && r.pairs.empty();
  return r;
}

std::vector<PrimitivePair> CollisionChecker::narrowPhasePairs(const JointVector& q, PairSelection selection) const {
  const Impl& m = *impl_;
  std::vector<PrimitivePair> out;
  if (!finite(q)) return out;
  Scratch s;
  m.prepare(q, s);
  const Pose& base = m.base;
  const auto record = [&](bool is_world, const ShapePair& p, bool hit) {
    PrimitivePair pp;
    pp.first = toGeometry(m.moving[p.a].primitive, base * m.shapePose(s, p.a));
    pp.first_name = m.moving[p.a].name;
    if (is_world) {
      pp.second = toGeometry(m.fixed_world[p.b].padded, base * m.fixed_world[p.b].pose);
      pp.second_name = m.fixed_world[p.b].name;
    } else {
      pp.second = toGeometry(m.moving[p.b].padded, base * m.shapePose(s, p.b));
      pp.second_name = m.moving[p.b].name;
    }
    pp.intersecting = hit;
    out.push_back(pp);
  };
  if (selection == PairSelection::AsIsValid) {
    if (!m.static_collisions.empty()) return out;
    m.forEachNarrowPhase(s, [&](bool is_world, const ShapePair& p, bool hit) {
      record(is_world, p, hit);
      return hit;
    });
    return out;
  }
  for (const ShapePair& p : m.world_pairs)
    record(true, p, collision_detail::intersect(m.placed(s, p.a), m.fixed_world[p.b].placed));
  for (const ShapePair& p : m.self_pairs)
    record(false, p, collision_detail::intersect(m.placed(s, p.a), m.placedPadded(s, p.b)));
  return out;
}

const std::array<double, kDof>& CollisionChecker::jointReach() const { return impl_->reach; }
const RobotModel& CollisionChecker::robot() const { return *impl_->robot; }
const SceneGeometry& CollisionChecker::scene() const { return impl_->scene; }
const WorldState& CollisionChecker::world() const { return impl_->world; }
double CollisionChecker::padding() const { return impl_->padding; }
const Pose& CollisionChecker::basePose() const { return impl_->base; }

}  // namespace puma_blocks
