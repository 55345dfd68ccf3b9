#include "joint_angle_table.h"

#include <cmath>
#include <limits>
#include <mutex>
#include <utility>

#include "puma_blocks/model/forward_kinematics.h"

namespace puma_blocks::checker_detail {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kCellWidth = kTwoPi / JointAngleTable::kCells;
// Cells per interval of the first, coarse pass.
constexpr std::uint32_t kCoarseCells = JointAngleTable::kCells / 32;
// Tables kept for the process; beyond that, tables are computed and not kept (a process planning for many
// arms or paddings is not expected, and the cache must not grow without bound).
constexpr std::size_t kMaxCachedTables = 256;

// Whether the joint of the shape's frame only spins the shape about its own axis of symmetry.
bool spinsInPlace(const RobotModel& robot, const MovingShape& shape) {
  const Link& link = robot.links()[static_cast<std::size_t>(shape.frame)];
  const Eigen::Vector3d& axis = link.axis;
  constexpr double kTolerance = 1e-12;
  if (shape.origin.translation().cross(axis).norm() > kTolerance) return false;
  switch (shape.primitive.type) {
    case Geometry::Type::Sphere: return true;
    case Geometry::Type::Cylinder: return shape.origin.linear().col(2).cross(axis).norm() <= kTolerance;
    case Geometry::Type::Box: return false;
  }
  return false;
}

// The shapes' poses (base frame) with every joint at 0 but `joint` at `angle`.
std::pair<Pose, Pose> shapePoses(const RobotModel& robot, const MovingShape& a, const MovingShape& b, int joint,
                                 double angle) {
  JointVector q{};
  if (joint >= 0) q[static_cast<std::size_t>(joint)] = angle;
  LinkPoses poses;
  computeLinkPoses(robot, q, poses);
  return {Pose(poses.pose[static_cast<std::size_t>(a.frame)] * a.origin),
          Pose(poses.pose[static_cast<std::size_t>(b.frame)] * b.origin)};
}

double distanceAt(const RobotModel& robot, const MovingShape& a, const MovingShape& b, int joint, double angle) {
  const auto [pa, pb] = shapePoses(robot, a, b, joint, angle);
  return std::max(0.0, collision_detail::distance(a.primitive, pa, b.primitive, pb));
}

// How fast (metres a radian) a point of the shape that `joint` moves can run: its farthest reach from the
// joint's axis.
double pointSpeed(const RobotModel& robot, const MovingShape& moved, int joint) {
  JointVector q{};
  LinkPoses poses;
  computeLinkPoses(robot, q, poses);
  const int link = robot.joints()[static_cast<std::size_t>(joint)].link;
  const Pose& frame = poses.pose[static_cast<std::size_t>(link)];
  const Eigen::Vector3d direction = frame.linear() * robot.links()[static_cast<std::size_t>(link)].axis;
  const Eigen::Vector3d centre = (poses.pose[static_cast<std::size_t>(moved.frame)] * moved.origin).translation();
  return (centre - frame.translation()).cross(direction).norm() / direction.norm() +
         collision_detail::boundingRadius(moved.primitive) + 1e-9;
}

void appendPose(const Pose& p, std::vector<double>& key) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) key.push_back(p.matrix()(r, c));
}

// What the distances at the cells' ends depend on: the shapes and the relative motion, which the relative poses
// at two angles (0 and 1 rad) fix: the second is the first turned about the joint's axis by 1 rad. A table
// depends on these, the joint's limits and its clearance (tableKey).
std::vector<double> motionKey(const RobotModel& robot, const MovingShape& a, const MovingShape& b, int joint) {
  std::vector<double> key;
  for (const MovingShape* s : {&a, &b}) {
    key.push_back(static_cast<double>(s->primitive.type));
    for (int k = 0; k < 3; ++k) key.push_back(s->primitive.size[k]);
  }
  for (const double angle : {0.0, 1.0}) {
    const auto [pa, pb] = shapePoses(robot, a, b, joint, angle);
    appendPose(Pose(pa.inverse() * pb), key);
  }
  return key;
}

std::vector<double> tableKey(const std::vector<double>& motion, const RobotModel& robot, int joint, double clearance) {
  std::vector<double> key = motion;
  key.push_back(clearance);
  const Joint& limits = robot.joints()[static_cast<std::size_t>(joint)];
  key.push_back(limits.lower);
  key.push_back(limits.upper);
  return key;
}

// The distances at the cells' ends of one relative motion, NaN where not yet computed.
using CellDistances = std::vector<double>;

// Marks cells [begin, end) apart where the distances at the ends bound the distance above the clearance, and
// splits the interval where they cannot decide. Between two angles w apart with distances d0 and d1, the
// distance is at least (d0 + d1 - speed w) / 2 and at most (d0 + d1 + speed w) / 2.
class TableBuilder {
 public:
  // `known`: distances at the cells' ends already computed for this motion (another clearance's table), or
  // empty; distances() gives them back with this table's.
  TableBuilder(const RobotModel& robot, const MovingShape& a, const MovingShape& b, int joint, double clearance,
               CellDistances known)
      : robot_(robot), a_(a), b_(b), joint_(joint), clearance_(clearance),
        speed_(pointSpeed(robot, (a.joints >> joint) & 1u ? a : b, joint)),
        lower_(robot.joints()[static_cast<std::size_t>(joint)].lower),
        upper_(robot.joints()[static_cast<std::size_t>(joint)].upper),
        distance_(known.size() == JointAngleTable::kCells + 1
                      ? std::move(known)
                      : CellDistances(JointAngleTable::kCells + 1, std::numeric_limits<double>::quiet_NaN())) {}

  const CellDistances& distances() const { return distance_; }

  JointAngleTable build() {
    table_.apart.assign(JointAngleTable::kCells, 0);
    for (std::uint32_t begin = 0; begin < JointAngleTable::kCells; begin += kCoarseCells)
      decide(begin, begin + kCoarseCells);
    table_.always_apart = true;
    for (const std::uint8_t a : table_.apart) table_.always_apart &= a != 0;
    countRuns();
    return std::move(table_);
  }

 private:
  double distance(std::uint32_t end) {
    double& d = distance_[end];
    if (std::isnan(d)) {
      d = distanceAt(robot_, a_, b_, joint_, angle(end));
      ++table_.evaluations;
    }
    return d;
  }

  static double angle(std::uint32_t end) { return -kPi + end * kCellWidth; }

  // run[c] (JointAngleTable::run): counted down from each run's far end, twice round from a cell that is not
  // apart, so that the runs across the wrap are counted too.
  void countRuns() {
    constexpr std::uint32_t n = JointAngleTable::kCells;
    table_.run.assign(n, static_cast<std::uint16_t>(table_.always_apart ? n : 0));
    if (table_.always_apart) return;
    std::uint32_t start = 0;
    while (table_.apart[start]) ++start;
    std::uint16_t count = 0;
    for (std::uint32_t k = 2 * n; k-- > 0;) {
      const std::uint32_t c = (start + k) % n;
      count = table_.apart[c] ? static_cast<std::uint16_t>(count + 1) : 0;
      if (k < n) table_.run[c] = count;
    }
  }

  // Whether some angle of [from, to], turned by whole turns, lies within the joint's limits.
  bool withinLimits(double from, double to) const {
    for (int turns = -3; turns <= 3; ++turns)
      if (from + turns * kTwoPi <= upper_ && to + turns * kTwoPi >= lower_) return true;
    return false;
  }

  void decide(std::uint32_t begin, std::uint32_t end) {
    const double d0 = distance(begin), d1 = distance(end);
    const double sweep = speed_ * (end - begin) * kCellWidth;
    if (0.5 * (d0 + d1 - sweep) > clearance_) {
      for (std::uint32_t c = begin; c < end; ++c) table_.apart[c] = 1;
      return;
    }
    if (end - begin == 1 || 0.5 * (d0 + d1 + sweep) <= clearance_) return;  // nothing in it can be apart
    // Beyond the limits only a pair that may never come near is worth the refining (it is left out then); where
    // an end is in contact, the interval cannot be all apart.
    if ((d0 <= clearance_ || d1 <= clearance_) && !withinLimits(angle(begin), angle(end))) return;
    const std::uint32_t middle = begin + (end - begin) / 2;
    decide(begin, middle);
    decide(middle, end);
  }

  const RobotModel& robot_;
  const MovingShape& a_;
  const MovingShape& b_;
  int joint_;
  double clearance_;
  double speed_;
  double lower_, upper_;  // the joint's limits
  CellDistances distance_;  // at the cells' ends, NaN until computed
  JointAngleTable table_;
};

struct TableCache {
  std::mutex mutex;
  std::vector<std::pair<std::vector<double>, std::shared_ptr<const JointAngleTable>>> tables;
  // By motionKey: a solve builds each pair's table at two clearances (the self padding of the tool lines and of
  // the transfers), and the second finds most of its distances computed (seed-5: 284 FCL distances, not 460).
  std::vector<std::pair<std::vector<double>, CellDistances>> distances;
};

TableCache& tableCache() {
  static TableCache cache;
  return cache;
}

// Adds what `computed` knows to the cache's distances of `motion` (the caller holds the lock).
void rememberDistances(TableCache& cache, const std::vector<double>& motion, const CellDistances& computed) {
  for (auto& [key, distances] : cache.distances) {
    if (key != motion) continue;
    for (std::size_t i = 0; i < distances.size(); ++i)
      if (std::isnan(distances[i])) distances[i] = computed[i];
    return;
  }
  if (cache.distances.size() < kMaxCachedTables) cache.distances.emplace_back(motion, computed);
}

}  // namespace

unsigned turningJoints(const RobotModel& robot, const MovingShape& a, const MovingShape& b) {
  unsigned relative = a.joints ^ b.joints;
  if ((a.joints & ~b.joints) && (b.joints & ~a.joints)) return relative;  // different branches
  const MovingShape& distal = (b.joints & ~a.joints) ? b : a;
  const int own = robot.links()[static_cast<std::size_t>(distal.frame)].joint;
  if (own >= 0 && (relative >> own) & 1u && spinsInPlace(robot, distal)) relative &= ~(1u << own);
  return relative;
}

PairMotion pairMotion(const RobotModel& robot, const MovingShape& a, const MovingShape& b) {
  PairMotion motion;
  if ((a.joints & ~b.joints) && (b.joints & ~a.joints)) return motion;  // different branches
  const unsigned relative = turningJoints(robot, a, b);
  if (relative == 0) {
    motion.kind = PairMotion::Kind::Fixed;
  } else if ((relative & (relative - 1)) == 0) {
    motion.kind = PairMotion::Kind::OneJoint;
    motion.joint = __builtin_ctz(relative);
  }
  return motion;
}

std::shared_ptr<const JointAngleTable> jointAngleTable(const RobotModel& robot, const MovingShape& a,
                                                       const MovingShape& b, int joint, double clearance) {
  const std::vector<double> motion = motionKey(robot, a, b, joint);
  const std::vector<double> key = tableKey(motion, robot, joint, clearance);
  TableCache& cache = tableCache();
  CellDistances known;
  {
    std::lock_guard<std::mutex> lock(cache.mutex);
    for (const auto& entry : cache.tables)
      if (entry.first == key) return entry.second;
    for (const auto& entry : cache.distances)
      if (entry.first == motion) {
        known = entry.second;
        break;
      }
  }
  // Computed outside the lock: two threads may both compute one table, and get equal ones (a distance is the same
  // whoever computes it, so the tables do not depend on which was cached first).
  TableBuilder builder(robot, a, b, joint, clearance, std::move(known));
  auto table = std::make_shared<const JointAngleTable>(builder.build());
  std::lock_guard<std::mutex> lock(cache.mutex);
  rememberDistances(cache, motion, builder.distances());
  for (const auto& entry : cache.tables)
    if (entry.first == key) return entry.second;
  if (cache.tables.size() < kMaxCachedTables) cache.tables.emplace_back(key, table);
  return table;
}

bool fixedPairApart(const RobotModel& robot, const MovingShape& a, const MovingShape& b, double clearance) {
  return distanceAt(robot, a, b, -1, 0.0) > clearance;
}

}  // namespace puma_blocks::checker_detail
