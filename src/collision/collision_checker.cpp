// The collision checker: the scene flattened at construction into primitives and a list of pairs to test;
// each query runs forward kinematics, a bounding-sphere broad phase and FCL's narrow phase on what survives.
// Everything is expressed in the arm's base frame (world objects are moved there once), so a query never
// touches the base pose.

#include "checker_impl.h"
#include "joint_angle_table.h"

#include <limits>
#include <stdexcept>

namespace puma_blocks {

void CollisionChecker::Impl::build(const SelfCollisionMatrix& matrix) {
  const std::size_t blocks = scene.block_names.size();
  const auto checkWorld = [&]() {
    if (world.block_positions.size() != blocks)
      throw InputError("WorldState", "block_positions",
                       "has " + std::to_string(world.block_positions.size()) + " entries; the scenario has " +
                           std::to_string(blocks) + " blocks");
    if (world.held_block < -1 || world.held_block >= static_cast<int>(blocks))
      throw InputError("WorldState", "held_block",
                       "is " + std::to_string(world.held_block) + "; expected -1 or a block index below " +
                           std::to_string(blocks));
  };
  base = scene.base;
  ArmKey key;
  std::shared_ptr<const ArmSide> arm;
  // A held block out of range has no name to key by: the error comes first.
  if (world.held_block < static_cast<int>(blocks)) {
    key = armKey(matrix);
    arm = findArmSide(key);
  }
  if (arm) {
    checkWorld();
    adopt(*arm);
  } else {
    matrix.validate(*robot);
    checkWorld();
    addMovingShapes();
    for (const MovingShape& m : moving) frame_count = std::max(frame_count, static_cast<std::size_t>(m.frame) + 1);
    addSelfPairs(matrix);
    addCoverBalls();
    std::vector<collision_detail::RobotShape> swept;
    for (const MovingShape& m : moving) swept.push_back({m.frame, m.primitive, m.origin, m.radius});
    reach = collision_detail::reachBounds(*robot, swept);
    storeArmSide(std::move(key));
  }
  addWorldShapes();
  addWorldPairs();
  testFixedPairs();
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
    m.joints = collision_detail::movingJoints(*robot, m.frame);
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
    m.joints = collision_detail::movingJoints(*robot, m.frame);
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

void CollisionChecker::Impl::addSelfPairs(const SelfCollisionMatrix& matrix) {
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
      // A pair that no joint, or one joint alone, turns against each other is left out where it provably
      // never comes within the padding (the wrist cylinder and the forearm stay 6.8 mm apart whatever joint 4
      // does): it would cost a narrow phase on most queries and cap every distance bound at its small gap.
      const double clearance = self_padding + kTableMargin;
      const PairMotion motion = pairMotion(*robot, a, b);
      if (motion.kind == PairMotion::Kind::Fixed && fixedPairApart(*robot, a, b, clearance)) continue;
      SelfPairTable table;
      if (motion.kind == PairMotion::Kind::OneJoint) {
        table.table = jointAngleTable(*robot, a, b, motion.joint, clearance);
        table.joint = motion.joint;
        if (table.table->always_apart) continue;
      }
      self_pairs.push_back({static_cast<std::uint16_t>(i), static_cast<std::uint16_t>(j)});
      self_tables.push_back(std::move(table));
    }
  }
  for (const ShapePair& p : self_pairs) {
    const double r = moving[p.a].radius + moving[p.b].padded_radius;
    self_reach2.push_back(r * r);
  }
}

void CollisionChecker::Impl::addWorldPairs() {
  for (std::size_t i = 0; i < moving.size(); ++i) {
    world_range.push_back(world_pairs.size());
    for (std::size_t k = 0; k < fixed_world.size(); ++k) {
      if (moving[i].fixed || allowed(moving[i].id, fixed_world[k].id)) continue;
      world_pairs.push_back({static_cast<std::uint16_t>(i), static_cast<std::uint16_t>(k)});
    }
  }
  world_range.push_back(world_pairs.size());
  for (std::size_t i = 0; i < moving.size(); ++i) {
    centres.push_back({moving[i].origin.translation(), static_cast<std::size_t>(moving[i].frame)});
    std::size_t blocks = world_range[i];
    while (blocks < world_range[i + 1] && fixed_world[world_pairs[blocks].b].id.kind != ObjectId::Kind::Block) ++blocks;
    for (std::size_t k = blocks; k < world_range[i + 1]; ++k)
      if (fixed_world[world_pairs[k].b].id.kind != ObjectId::Kind::Block)
        throw std::logic_error("CollisionChecker: the blocks must be the last world objects");
    block_start.push_back(blocks);
    if (world_range[i] == world_range[i + 1]) continue;
    world_tests.push_back({i, world_range[i], world_range[i + 1], blocks, moving[i].radius * moving[i].radius,
                           halfExtent(moving[i].primitive)});
  }
  if (!world_bounds.empty()) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const Bounds& b : world_bounds) {
      lo = lo.cwiseMin(b.centre - b.half);
      hi = hi.cwiseMax(b.centre + b.half);
    }
    world_union = Bounds{0.5 * (lo + hi), 0.5 * (hi - lo)};
  }
  {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (std::size_t k = 0; k < fixed_world.size(); ++k) {
      if (fixed_world[k].id.kind != ObjectId::Kind::Block) continue;
      lo = lo.cwiseMin(world_bounds[k].centre - world_bounds[k].half);
      hi = hi.cwiseMax(world_bounds[k].centre + world_bounds[k].half);
    }
    // No blocks: no pair reaches the test (blocks == end). Grown by a nanometre, so that rounding never leaves a
    // block's box poking out of it (a test of the union must never skip a block its own test would keep).
    if ((lo.array() <= hi.array()).all())
      block_union = Bounds{0.5 * (lo + hi), 0.5 * (hi - lo) + Eigen::Vector3d::Constant(1e-9)};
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

double CollisionChecker::Impl::nearestWorld(Scratch& s, std::string* robot_name, std::string* world_name,
                                            double at_most) const {
  // Lower bound of a pair's distance: its bounding sphere to the world box.
  const auto lowerBound = [&](const ShapePair& p) {
    return std::max(0.0, std::sqrt(world_bounds[p.b].squaredDistance(s.centre[p.a])) - moving[p.a].radius);
  };
  // A second one where the first cannot rule the pair out: the shape's box on the six face normals against the
  // object's padded box, much tighter for the long links beside the wall (it halves the distance computations).
  std::array<Eigen::Matrix3d, kMaxMovingShapes> rotation;
  std::uint64_t has_rotation = 0;
  const auto boxBound = [&](const ShapePair& p) {
    if (!(has_rotation & (std::uint64_t{1} << p.a))) {
      rotation[p.a] = shapeRotation(s, p.a);
      has_rotation |= std::uint64_t{1} << p.a;
    }
    return boxGap(s.centre[p.a], rotation[p.a], halfExtent(moving[p.a].primitive), world_bounds[p.b]);
  };
  double best = at_most;
  const ShapePair* best_pair = nullptr;
  const auto consider = [&](const ShapePair& p) {
    if (lowerBound(p) >= best || boxBound(p) >= best) return;
    const double d = std::max(0.0, collision_detail::distance(moving[p.a].primitive, shapePose(s, p.a),
                                                              fixed_world[p.b].primitive, fixed_world[p.b].pose) -
                                       fixed_world[p.b].padding);
    if (d < best) {
      best = d;
      best_pair = &p;
    }
  };
  // The pair with the smallest bound first (the first such), so that the bound prunes most of the others.
  const ShapePair* first = nullptr;
  double first_bound = std::numeric_limits<double>::infinity();
  for (const ShapePair& p : world_pairs) {
    const double b = lowerBound(p);
    if (b < first_bound) {
      first_bound = b;
      first = &p;
    }
  }
  if (first) consider(*first);
  for (std::size_t i = 0; i < moving.size(); ++i)
    for (std::size_t w = world_range[i]; w < world_range[i + 1]; ++w) {
      // No block is nearer than the blocks' box: where it cannot lower `best`, none of them can.
      if (w == block_start[i] &&
          std::max(0.0, std::sqrt(block_union.squaredDistance(s.centre[i])) - moving[i].radius) >= best)
        break;
      consider(world_pairs[w]);
    }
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
