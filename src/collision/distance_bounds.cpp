// The checker's conservative distance bounds: how far the arm may move, from a configuration, before any of its
// shapes (or the held block) could touch the scene or each other. The cover balls they read are built here too.

#include "checker_impl.h"
#include "joint_angle_table.h"

#include <limits>

namespace puma_blocks {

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
    m.reach = collision_detail::reachBounds(*robot, {collision_detail::RobotShape{m.frame, m.primitive, m.origin, m.radius}});
  }
  for (const ShapePair& p : self_pairs) {
    const MovingShape& a = moving[p.a];
    const MovingShape& b = moving[p.b];
    SelfPairMotion motion;
    const std::array<double, kDof> both = collision_detail::reachBounds(
        *robot, {collision_detail::RobotShape{a.frame, a.primitive, a.origin, a.radius},
                 collision_detail::RobotShape{b.frame, b.primitive, b.origin, b.radius}});
    // A joint that only spins a shape about its axis of symmetry does not bring the pair closer (the disc
    // against the wrist housing under joint 6).
    const unsigned relative = checker_detail::turningJoints(*robot, a, b);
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

template <typename Speeds>
double CollisionChecker::Impl::safeBound(const Scratch& s, Speeds& speeds, double cap) const {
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
    double rate = speeds.world(i);
    // The union box and each object's box are no farther than the object, and the balls lie within `cover`
    // of the shape's centre: cheap ways to skip a shape, an object, a ball.
    if (settled(world_union.squaredDistance(s.centre[i]), m.cover, rate)) continue;
    // A shape near an object's box is given the sharper speed, which costs more to find. Settling is monotone
    // in the rate: what the plain speed settled, the sharper one would.
    bool sharp = false;
    const auto settledNear = [&](double d2) {
      if (settled(d2, m.cover, rate)) return true;
      if (sharp) return false;
      sharp = true;
      rate = speeds.sharperWorld(i, rate);
      return settled(d2, m.cover, rate);
    };
    Eigen::Matrix3d rotation;
    bool turned = false;  // rotation computed
    for (std::size_t w = world_range[i]; w < world_range[i + 1]; ++w) {
      // Settled for the blocks' box, settled for each block (and `best` only falls).
      if (w == block_start[i] && settledNear(block_union.squaredDistance(s.centre[i]))) break;
      const std::size_t b = world_pairs[w].b;
      if (settledNear(world_bounds[b].squaredDistance(s.centre[i]))) continue;
      // The shape's box against the padded object's on the six face normals: a second lower bound of the gap,
      // near the true one for a long link beside the wall, where its balls stick out by centimetres.
      if (!turned) {
        rotation = shapeRotation(s, i);
        turned = true;
      }
      const double box = boxGap(s.centre[i], rotation, halfExtent(m.primitive), world_bounds[b]);
      if (box > 0.0 && settled(box * box, 0.0, rate)) continue;
      placeBalls(i);
      double ball_gap = std::numeric_limits<double>::infinity();
      for (std::size_t k = m.ball_begin; k < m.ball_end; ++k) {
        const double r = balls[k].radius;
        if (settled(world_bounds[b].squaredDistance(centre[k]), r, rate)) continue;
        ball_gap = std::min(ball_gap, fixed_world[b].paddedDistance(centre[k]) - r);
      }
      // Both bound the same gap: the larger holds.
      if (ball_gap < std::numeric_limits<double>::infinity() && !consider(std::max(ball_gap, box), rate)) return 0.0;
    }
  }
  for (std::size_t k = 0; k < self_pairs.size(); ++k) {
    const ShapePair& p = self_pairs[k];
    const double rate = speeds.self(k);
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

namespace {

// Any point moves at most D: a shape approaches the world by D, a self pair closes by 2 D.
struct DisplacementSpeeds {
  double world(std::size_t) const { return 1.0; }
  double self(std::size_t) const { return 2.0; }
  double sharperWorld(std::size_t, double rate) const { return rate; }
};

// How fast the shapes move along q + t dq, per unit of t, for |t| up to `scale` (at most 1) of it. A point turns
// about joint j's axis at its distance from that axis; the plain speed takes the largest such distance over every
// configuration (the shape's reach). The sharper one reads it at q (the shape's centre's distance from the axis
// plus its bounding radius) and adds what the motion can change it by: joint j itself and the joints before it
// move the point and the axis together, so only the later joints k can, by at most |t dq_k| times the point's
// distance from axis k (bounded the same way, the joints taken from the tool down). Self pairs keep the plain
// speed: sharpened, they saved no bound on seed-5's re-check for the work.
// (A template only because the checker's Impl, which it reads, is private to the checker.)
template <typename Impl>
class MotionSpeeds {
  // The wrist's joints reach little of the arm (a tenth of a metre or two): sharpening the first three is enough.
  static constexpr std::size_t kSharpJoints = 3;

 public:
  MotionSpeeds(const Impl& impl, const Scratch& s, const JointVector& dq, double scale)
      : impl_(impl), s_(s), dq_(dq), scale_(scale) {}

  double world(std::size_t i) const { return speed(impl_.moving[i].reach); }
  double self(std::size_t k) const { return speed(impl_.self_motion[k].reach); }
  double sharperWorld(std::size_t i, double rate) {
    if (scale_ <= 0.0) return rate;
    placeAxes();
    const MovingShape& m = impl_.moving[i];
    double speed = 0.0;
    double later = 0.0;  // how far the later joints can move the shape's points, relative to joint j's link
    for (std::size_t j = kDof; j-- > 0;) {
      if (!(m.joints & (1u << j))) continue;
      double reach = m.reach[j];
      if (j < kSharpJoints) {
        const Eigen::Vector3d off = s_.centre[i] - axis_point_[j];
        reach = std::min(reach, (off - off.dot(axis_[j]) * axis_[j]).norm() + m.radius + later);
      }
      const double step = std::abs(dq_[j]) * reach;
      speed += step;
      later += scale_ * step;
    }
    return std::min(rate, speed);
  }

 private:
  double speed(const std::array<double, kDof>& reach) const {
    double r = 0.0;
    for (std::size_t j = 0; j < kDof; ++j) r += std::abs(dq_[j]) * reach[j];
    return r;
  }

  void placeAxes() {
    if (axes_placed_) return;
    axes_placed_ = true;
    const RobotModel& robot = *impl_.robot;
    for (std::size_t j = 0; j < kSharpJoints; ++j) {
      const auto link = static_cast<std::size_t>(robot.joints()[j].link);
      if (link >= impl_.frame_count) continue;  // moves no shape
      const Pose& frame = s_.frames[link];
      axis_point_[j] = frame.translation();
      axis_[j] = frame.linear() * robot.links()[link].axis;
    }
  }

  const Impl& impl_;
  const Scratch& s_;
  const JointVector& dq_;
  double scale_;
  bool axes_placed_ = false;
  std::array<Eigen::Vector3d, kSharpJoints> axis_point_, axis_;
};

}  // namespace

double CollisionChecker::safeDisplacement(const JointVector& q) const {
  if (!impl_->static_collisions.empty() || !finite(q)) return 0.0;
  Scratch s;
  impl_->prepare(q, s);
  DisplacementSpeeds speeds;
  return impl_->safeBound(s, speeds, std::numeric_limits<double>::infinity());
}

double CollisionChecker::safeMotionFraction(const JointVector& q, const JointVector& dq, double enough) const {
  const Impl& m = *impl_;
  if (!m.static_collisions.empty() || !finite(q) || !finite(dq) || !(enough > 0.0)) return 0.0;
  Scratch s;
  m.prepare(q, s);
  // The sharper speeds hold for the fractions up to `enough`; uncapped, only the plain ones.
  MotionSpeeds<Impl> speeds(m, s, dq, enough <= 1.0 ? enough : 0.0);
  return m.safeBound(s, speeds, enough);
}

}  // namespace puma_blocks
