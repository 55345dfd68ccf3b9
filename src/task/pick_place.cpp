#include "puma_blocks/task/pick_place.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "puma_blocks/common/parallel_for.h"
#include "puma_blocks/planning/planning_setup.h"
#include "puma_blocks/planning/seed_sequence.h"
#include "puma_blocks/task/grasp_candidates.h"
#include "puma_blocks/task/time_polish.h"
#include "puma_blocks/trajectory/time_parameterization.h"

namespace puma_blocks {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Transfers are planned with this padding (see planTransfer).
double transferPadding(const TaskContext& c) { return c.margin + 0.5 * c.options->plan.max_step; }

/// Partial shortcuts per planned transfer (see PlanOptions): they take the wrist's wandering out of paths round the
/// wall, which full shortcuts cannot.
constexpr int kTransferPartialShortcuts = 20;

/// Via-point candidates per spread for a transfer whose straight motion is blocked (see PlanOptions). More of them
/// find a detour at a smaller spread, hence shorter, and more often spare the planner, whose paths round the wall
/// run longest: seed-5 over seeds 1 to 10 took 71.0 s of motion on average with 120, 67.5 s with 360 (67.3 s with
/// 480), in about the same solve time (benchmarks/README.md, "Via-point candidates").
constexpr int kTransferViaPoints = 360;

/// Largest deviation (rad) of the corners between the chords of a tool line within TaskOptions::straight_height
/// of the grasp: any point of the arm then leaves the chords by less than 0.25 mm (the arm's joint reach is
/// below 1.25 m per rad), and the tool stays on its vertical line.
constexpr double kStraightDeviation = 2e-4;
/// Spacing (m of tool travel) of the inverse-kinematics samples of a tool line within the straight zone.
constexpr double kStraightChord = 0.01;

/// Spacing (m of tool travel) of the samples of the straight zone that the zoned lower bound reads.
constexpr double kZoneSample = 0.005;

// Threads for a transfer's via-point candidates: those a solve has beyond the two that plan and time side by side
// (BackgroundTiming). On two cores the search stays on the planning thread: a helper there only took the timing
// thread's core, and the planning of seed-5 went from 8.9 to 10.0 ms (benchmarks/README.md); alone, two threads
// search 1.5 times as fast.
unsigned viaPointThreads(const TaskOptions& options) {
  const unsigned threads = options.threads == 0 ? defaultThreads() : options.threads;
  return threads > 2 ? threads - 1 : 1;
}

std::shared_ptr<const CollisionChecker> makeChecker(const TaskContext& c, const WorldState& world,
                                                    double padding = 0.0, const std::vector<int>& near_blocks = {},
                                                    double near_padding = 0.0, double self_padding = 0.0) {
  CollisionOptions options;
  options.padding = padding;
  options.self_padding = self_padding;
  for (int b : near_blocks) options.object_padding.push_back({ObjectId{ObjectId::Kind::Block, b}, near_padding});
  return std::make_shared<const CollisionChecker>(c.robot, c.scene, world, *c.self_collision, options);
}

WorldState withFingerContacts(const TaskContext& c, WorldState world, int block) {
  for (int link : c.finger_links)
    world.allowed_contacts.push_back({ObjectId{ObjectId::Kind::Link, link}, ObjectId{ObjectId::Kind::Block, block}});
  return world;
}

WorldState holding(WorldState world, int block, GraspKind kind) {
  world.held_block = block;
  world.held_in_tool = heldInTool(kind);
  return world;
}

WorldState withHeldContact(WorldState world, const ObjectId& support) {
  world.allowed_contacts.push_back({ObjectId{ObjectId::Kind::HeldBlock, 0}, support});
  return world;
}

std::string formatPoint(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

std::string formatMillimetres(double metres) {
  std::ostringstream s;
  s << metres * 1e3 << " mm";
  return s.str();
}

PathSegment lineSegment(const std::shared_ptr<const RobotModel>& robot, const ToolLine& line, const std::string& label,
                        int move) {
  // The callable keeps the robot alive: the line refers to it.
  return functionSegment([robot, line](double s) { return line.at(s); }, label, move);
}

// For blended timing, a tool line as chords through inverse-kinematics samples, kStraightChord apart within the
// `straight` m of it nearest its grasp end (its end when `grasp_at_end`: the part of the straight zone this line
// holds) and one chord beyond. The corners within the line may be rounded by kStraightDeviation only; its end by the
// timing's deviation only where `round_end` (it joins a transfer there), and it rests there where `rest_at_end`
// (the grasp or release).
std::vector<PathSegment> toolChords(const ToolLine& line, bool grasp_at_end, bool rest_at_end, bool round_end,
                                    double straight, const std::string& label, int move) {
  const double length = line.length();
  std::vector<double> heights;  // from the grasp end, m
  for (double h = 0.0; h < std::min(straight, length) - 1e-9; h += kStraightChord) heights.push_back(h);
  if (straight < length) heights.push_back(std::max(straight, 0.0));
  heights.push_back(length);
  std::vector<JointVector> nodes;
  for (std::size_t k = 0; k < heights.size(); ++k) {
    // Ordered along the motion: towards the grasp (descend, lower) or away from it (lift, retreat).
    const double h = grasp_at_end ? heights[heights.size() - 1 - k] : heights[k];
    const double s = grasp_at_end ? 1.0 - h / length : h / length;
    nodes.push_back(k == 0 ? line.qFrom() : k + 1 == heights.size() ? line.qTo() : line.at(s));
  }
  std::vector<PathSegment> chords;
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
    PathSegment segment = linearSegment(nodes[k], nodes[k + 1], label, move);
    const bool last = k + 2 == nodes.size();
    segment.rest_at_end = last && rest_at_end;
    if (!last || !round_end) segment.blend_deviation = kStraightDeviation;
    chords.push_back(std::move(segment));
  }
  return chords;
}

// The configurations of the straight zone (TaskOptions::straight_height of tool travel from the grasp), every
// kZoneSample, from the grasp outward along `lines` (which end at the grasp when `grasp_at_end`, else start there).
std::vector<JointVector> zoneFrom(const std::vector<ToolLine>& lines, bool grasp_at_end, double height) {
  std::vector<JointVector> zone{grasp_at_end ? lines.back().qTo() : lines.front().qFrom()};
  for (std::size_t i = 0; i < lines.size() && height > 0.0; ++i) {
    const ToolLine& line = grasp_at_end ? lines[lines.size() - 1 - i] : lines[i];
    const double length = line.length(), part = std::min(height, length);
    const int samples = std::max(1, static_cast<int>(std::ceil(part / kZoneSample - 1e-9)));
    for (int k = 1; k <= samples; ++k) {
      const double h = part * k / samples;  // from the line's grasp end
      zone.push_back(line.at(grasp_at_end ? 1.0 - h / length : h / length));
    }
    height -= part;
  }
  return zone;
}

// The timed segments of a straight tool motion (toolMotion's).
std::vector<PathSegment> toolSegments(const std::shared_ptr<const RobotModel>& robot, const std::vector<ToolLine>& lines,
                                      MotionKind kind, int move, const TaskOptions& options) {
  const bool grasp_at_end = endsAtGrasp(kind);
  // Tool travel between each line and the grasp: the straight zone is measured from the grasp along all the lines
  // (as zoneFrom reads it), so that a side grasp's long line past its short vertical one is free beyond the zone.
  std::vector<double> before_grasp(lines.size(), 0.0);
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::size_t i = grasp_at_end ? lines.size() - 1 - k : k;
    before_grasp[i] = before_grasp[grasp_at_end ? i + 1 : i - 1] + lines[grasp_at_end ? i + 1 : i - 1].length();
  }
  std::vector<PathSegment> segments;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const ToolLine& line = lines[i];
    const bool last = i + 1 == lines.size();
    std::vector<PathSegment> part;
    if (options.timing.blend)
      part = toolChords(line, grasp_at_end, grasp_at_end && last, last, options.straight_height - before_grasp[i],
                        toString(kind), move);
    else
      part.push_back(lineSegment(robot, line, toString(kind), move));
    for (PathSegment& segment : part) segments.push_back(std::move(segment));
  }
  return segments;
}

// A straight tool motion: one tool line, or for a side grasp a horizontal and a vertical one in turn.
PlannedMotion toolMotion(const std::shared_ptr<const RobotModel>& robot, const std::vector<ToolLine>& lines,
                         std::shared_ptr<const CollisionChecker> checker, MotionKind kind, int move,
                         const TaskOptions& options) {
  PlannedMotion m;
  m.record.kind = kind;
  m.record.method = MotionMethod::ToolLine;
  m.record.status = "valid";
  m.waypoints.push_back(lines.front().qFrom());
  for (const ToolLine& line : lines) {
    m.record.path_length += jointDistance(line.qFrom(), line.qTo());
    m.waypoints.push_back(line.qTo());
  }
  m.segments = toolSegments(robot, lines, kind, move, options);
  m.zone = zoneFrom(lines, endsAtGrasp(kind), options.straight_height);
  m.checker = std::move(checker);
  return m;
}

// A grasp whose straight motions are free, each checked on the scene it is used in (going in and coming out).
struct CheckedGrasp {
  Grasp grasp;
  GraspLines lines;
};

// The grasps of one spot, their straight motions checked on demand, in the candidates' order: most moves use
// the first free one, and checking a line (inverse kinematics and collision checks all along it, on both scenes it
// is used in, going in and coming out) costs more than planning a short transfer.
class GraspSearch {
 public:
  /// Why the candidates checked so far were turned down, for failure reports.
  struct Rejections {
    int approach = 0;       ///< the approach pose (or a side grasp's departure) collides
    int line_reach = 0;     ///< the branch cannot follow a straight line (reach, a singularity, the limits)
    int line_collides = 0;  ///< a straight line collides
  };

  /// `approach_scene`: where the transfer to the grasp ends (padded as transfers are); `in_scene`, `out_scene`: the
  /// straight motions' scenes; `departure_scene`: where the next transfer begins, which side grasps move away from
  /// the approach pose (a top-down grasp comes back to it).
  GraspSearch(const TaskContext& c, GraspKind kind, GraspUse use, const Eigen::Vector3d& centre,
              const JointVector& near, const CollisionChecker& approach_scene, const CollisionChecker& in_scene,
              const CollisionChecker& out_scene, const CollisionChecker& departure_scene, MovePlan& times)
      : c_(c), approach_(approach_scene), in_(in_scene), out_(out_scene), departure_(departure_scene), times_(times) {
    const Clock::time_point t0 = Clock::now();
    const TaskOptions& o = *c.options;
    candidates_ = kind == GraspKind::TopDown
                      ? topDownGrasps(*c.robot, c.base, centre, o.approach_height, o.yaw_count, near, use)
                      : tiltedGrasps(*c.robot, c.base, centre, kind, o.approach_height, o.set_down_height, o.yaw_count, near,
                                     use);
    times_.ik_s += secondsSince(t0);
    times_.grasps_s += secondsSince(t0);
  }

  /// The first free grasp, in the candidates' order, whose arm (shoulder and elbow) differs from `than`'s, or null:
  /// the nearest grasps are all one arm, turned about the block, and another arm may go round the wall faster.
  const CheckedGrasp* otherArm(const CheckedGrasp& than) {
    const int arm = armOf(than.grasp);
    return firstFree([arm](const Grasp& g) { return armOf(g) != arm; });
  }

  /// The first free grasp, in the candidates' order, of arm `arm` (IkBranch::index() & 3), or null.
  const CheckedGrasp* withArm(int arm) {
    return firstFree([arm](const Grasp& g) { return armOf(g) == arm; });
  }

  /// The i-th grasp to try: first the first free grasp of arm `arm` (IkBranch::index() & 3) where it is given (>= 0)
  /// and there is one, then the free grasps in the candidates' order (at()), that one left out.
  const CheckedGrasp* inTurn(std::size_t i, int arm) {
    if (arm >= 0 && !lead_searched_) {
      lead_ = withArm(arm);
      lead_searched_ = true;
    }
    if (!lead_) return at(i);
    if (i == 0) return lead_;
    for (std::size_t j = 0, n = 0; const CheckedGrasp* g = at(j); ++j)
      if (g->grasp.q_above != lead_->grasp.q_above && ++n == i) return g;
    return nullptr;
  }

  static int armOf(const Grasp& g) { return g.branch.index() & 3; }

  /// Whether inverse kinematics found any pose at all: a failure then says the spot is blocked, not out of reach.
  bool reachable() const { return !candidates_.empty(); }

  /// What the candidates run into where they are turned down for a collision, the most often first: "wall in 24
  /// poses, block:red in 6, the arm itself in 2", counting each object once a candidate; "" when none collides at its
  /// approach pose or its contact. For failure reports only: a full collision report a candidate (allocates).
  std::string obstructions() const {
    std::map<std::string, int> hits;
    for (const Grasp& g : candidates_) {
      std::set<std::string> named;
      for (const CollisionPair& p : collisionsOf(g)) named.insert(partOfArm(p.second) ? "the arm itself" : p.second);
      for (const std::string& n : named) ++hits[n];
    }
    std::vector<std::pair<std::string, int>> sorted(hits.begin(), hits.end());
    std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    std::string text;
    for (const auto& [name, n] : sorted) {
      const char* unit = !text.empty() ? "" : n == 1 ? " pose" : " poses";  // "poses" once, after the first count
      text += (text.empty() ? "" : ", ") + name + " in " + std::to_string(n) + unit;
    }
    return text;
  }
  const Rejections& rejections() const { return rejected_; }

  /// The i-th grasp whose straight motions are free (at most max_candidates of them), or null.
  const CheckedGrasp* at(std::size_t i) {
    const Clock::time_point t0 = Clock::now();
    while (found_.size() <= i && next_ < candidates_.size() &&
           static_cast<int>(found_.size()) < c_.options->max_candidates) {
      const Grasp& g = candidates_[next_++];
      if (std::optional<GraspLines> lines = checkedLines(g)) found_.push_back(CheckedGrasp{g, std::move(*lines)});
    }
    times_.tool_lines_s += secondsSince(t0);
    times_.grasps_s += secondsSince(t0);
    return i < found_.size() ? &found_[i] : nullptr;
  }

 private:
  // otherArm's and withArm's search; what it finds is kept apart from at()'s, whose order it must not change.
  template <class Wanted>
  const CheckedGrasp* firstFree(Wanted wanted) {
    const Clock::time_point t0 = Clock::now();
    const CheckedGrasp* found = nullptr;
    for (const Grasp& g : candidates_) {
      if (!wanted(g)) continue;
      if (std::optional<GraspLines> lines = checkedLines(g)) {
        other_.push_back(CheckedGrasp{g, std::move(*lines)});
        found = &other_.back();
        break;
      }
    }
    times_.tool_lines_s += secondsSince(t0);
    times_.grasps_s += secondsSince(t0);
    return found;
  }

  std::optional<GraspLines> checkedLines(const Grasp& g) {
    const double step = c_.options->plan.max_step;
    if (!approach_.isValid(g.q_above)) return rejected(rejected_.approach);
    std::optional<GraspLines> lines = graspLines(*c_.robot, g);
    if (!lines) return rejected(rejected_.line_reach);
    const JointVector& contact = lines->in.back().qTo();
    if (!in_.isValid(contact) || !out_.isValid(contact)) return rejected(rejected_.line_collides);
    const StateChecker screen = c_.options->plan.checker;
    if (g.kind == GraspKind::TopDown && lines->in.size() == 1 && lines->out.size() == 1) {  // in and back out
      if (!lines->in.front().validThereAndBack(in_, out_, step, screen)) return rejected(rejected_.line_collides);
    } else {
      for (const ToolLine& line : lines->in)
        if (!line.valid(in_, step, screen)) return rejected(rejected_.line_collides);
      for (const ToolLine& line : lines->out)
        if (!line.valid(out_, step, screen)) return rejected(rejected_.line_collides);
    }
    if (g.kind != GraspKind::TopDown && !departure_.isValid(lines->departure())) return rejected(rejected_.approach);
    return lines;
  }

  // The pairs colliding at g's approach pose, else at its contact going in or coming out; none when both are free.
  std::vector<CollisionPair> collisionsOf(const Grasp& g) const {
    if (!approach_.isValid(g.q_above)) return approach_.report(g.q_above).pairs;
    const std::optional<GraspLines> lines = graspLines(*c_.robot, g);
    if (!lines) return {};
    const JointVector& contact = lines->in.back().qTo();
    if (!in_.isValid(contact)) return in_.report(contact).pairs;
    if (!out_.isValid(contact)) return out_.report(contact).pairs;
    return {};
  }

  bool partOfArm(const std::string& name) const {
    const std::vector<Link>& links = c_.robot->links();
    return name.compare(0, 5, "held:") == 0 ||
           std::any_of(links.begin(), links.end(), [&](const Link& l) { return l.name == name; });
  }

  static std::optional<GraspLines> rejected(int& count) {
    ++count;
    return std::nullopt;
  }

  const TaskContext& c_;
  const CollisionChecker &approach_, &in_, &out_, &departure_;
  MovePlan& times_;
  std::vector<Grasp> candidates_;
  std::size_t next_ = 0;
  std::deque<CheckedGrasp> found_;  // a deque: at() hands out pointers that later calls must not move
  std::deque<CheckedGrasp> other_;  // otherArm's and withArm's, likewise
  const CheckedGrasp* lead_ = nullptr;  // inTurn's first, of the arm asked for
  bool lead_searched_ = false;
  Rejections rejected_;
};

// Why no candidate served: "every inverse-kinematics solution collides" when all collided, else how many were
// turned down for what (most often, at the edge of the reach, the straight line leaves it).
std::string rejectionText(const GraspSearch::Rejections& r) {
  if (r.line_reach == 0) return "every inverse-kinematics solution collides";
  std::string text = "of " + std::to_string(r.approach + r.line_reach + r.line_collides) +
                     " inverse-kinematics solutions, " + std::to_string(r.line_reach) +
                     " cannot follow the straight tool line (out of reach, a singularity or the joint limits on the way)";
  if (r.approach > 0) text += ", " + std::to_string(r.approach) + " collide at the approach";
  if (r.line_collides > 0) text += ", " + std::to_string(r.line_collides) + " collide on the line";
  return text;
}

// "; what they hit: wall in 24 poses, ..." for a failure report, or "" when nothing was named.
std::string whatTheyHit(const std::string& obstructions) {
  return obstructions.empty() ? "" : "; what they hit: " + obstructions;
}

// How the tool stands at the approach pose, for "out of reach" failures.
std::string toolDescription(GraspKind kind, const std::string& approach) {
  switch (kind) {
    case GraspKind::Side: return "level " + approach + " beside it";
    case GraspKind::Angled: return "pointing down at 45 degrees " + approach + " from it";
    default: return "pointing down " + approach + " above it";
  }
}

// The chord of a tool line that a transfer is timed with: the last of the line it starts from, the first of the
// one it runs into. One chord carries the speed the transfer starts or ends with; the whole line would only make
// every timing of the polish dearer for the same path (seed-5, polished a joint at a time with 400 timings a
// transfer: 64.10 s of motion with one chord, 64.16 s with the whole lines, 64.84 s with neither).
std::vector<PathSegment> firstChord(const PlannedMotion& line) {
  return line.segments.empty() ? std::vector<PathSegment>{} : std::vector<PathSegment>{line.segments.front()};
}

std::vector<PathSegment> lastChord(const PlannedMotion& line) {
  return line.segments.empty() ? std::vector<PathSegment>{} : std::vector<PathSegment>{line.segments.back()};
}

// The chord a transfer's attempts are timed with (planTransfer's `before` and `after`): the first or the last of
// the tool lines it runs into or from; none when no attempts can be compared.
std::vector<PathSegment> attemptChord(const TaskContext& c, const std::vector<ToolLine>& lines, MotionKind kind,
                                      int move, bool first) {
  if (c.options->plan.attempts <= 1 && c.options->fallback_attempts <= 1) return {};
  std::vector<PathSegment> segments = toolSegments(c.robot, lines, kind, move, *c.options);
  if (segments.empty()) return {};
  return {std::move(first ? segments.front() : segments.back())};
}

// A pick and a place with the transfers to them.
struct ArmChoice {
  const CheckedGrasp* pick;
  PlannedMotion to_pick;
  const CheckedGrasp* place;
  PlannedMotion carry;
  double seconds;  // the two transfers timed alone, rest to rest
};

double restToRestSeconds(std::vector<PathSegment> segments, const TaskOptions& o) {
  segments.back().rest_at_end = true;
  TimingOptions timing = o.timing;
  timing.dt = std::max(timing.dt, 0.1);  // only the duration is read
  return timeParameterize(segments, o.limits, timing).duration();
}

double restToRestSeconds(const PlannedMotion& m, const TaskOptions& o) { return restToRestSeconds(m.segments, o); }

// TaskOptions::compare_arms: up to three more transfers a move, the fastest pair kept (the first found wins ties).
ArmChoice fasterArms(TaskContext& c, const WorldState& world, const WorldState& held, const JointVector& q,
                     ArmChoice first, GraspSearch& picks, GraspSearch& places, const MoveSpec& move,
                     const std::vector<int>& pick_zone, MovePlan& plan) {
  const CheckedGrasp* other_pick = picks.otherArm(*first.pick);
  const CheckedGrasp* other_place = places.otherArm(*first.place);
  if (!other_pick && !other_place) return first;
  first.seconds = restToRestSeconds(first.to_pick, *c.options) + restToRestSeconds(first.carry, *c.options);
  ArmChoice best = std::move(first);
  const CheckedGrasp* first_pick = best.pick;
  const CheckedGrasp* first_place = best.place;
  for (const CheckedGrasp* pick : {first_pick, other_pick}) {
    if (!pick) continue;
    bool ok = true;
    PlannedMotion to_pick;
    double to_pick_s = 0.0;
    if (pick != first_pick) {
      to_pick = planTransfer(c, world, q, pick->grasp.q_above, MotionKind::TransferToPick, move.index, ok, pick_zone, {},
                             attemptChord(c, pick->lines.in, MotionKind::Descend, move.index, true));
      plan.planning_s += to_pick.record.planning_time_s;
      if (!ok) continue;
      to_pick_s = restToRestSeconds(to_pick, *c.options);
    }
    for (const CheckedGrasp* place : {first_place, other_place}) {
      if (!place || (pick == first_pick && place == first_place)) continue;
      PlannedMotion carry =
          planTransfer(c, held, pick->lines.departure(), place->grasp.q_above, MotionKind::TransferToPlace, move.index, ok, {},
                       attemptChord(c, pick->lines.out, MotionKind::Lift, move.index, false),
                       attemptChord(c, place->lines.in, MotionKind::Lower, move.index, true));
      plan.planning_s += carry.record.planning_time_s;
      if (!ok) continue;
      const PlannedMotion& reach = pick == first_pick ? best.to_pick : to_pick;
      const double seconds = (pick == first_pick ? restToRestSeconds(reach, *c.options) : to_pick_s) +
                             restToRestSeconds(carry, *c.options);
      if (seconds < best.seconds - 1e-9) {
        PlannedMotion reach_copy = reach;
        best = ArmChoice{pick, std::move(reach_copy), place, std::move(carry), seconds};
      }
    }
  }
  return best;
}

}  // namespace

ObjectId supportOf(const Scenario& scenario, const WorldState& world, int block) {
  const Eigen::Vector3d& p = world.block_positions[static_cast<std::size_t>(block)];
  for (std::size_t i = 0; i < world.block_positions.size(); ++i) {
    if (static_cast<int>(i) == block || static_cast<int>(i) == world.held_block) continue;
    const Eigen::Vector3d& q = world.block_positions[i];
    if ((p.head<2>() - q.head<2>()).norm() < 2.0 * scenario.block_radius &&
        std::abs(p.z() - q.z() - scenario.block_height) < 1e-3)
      return ObjectId{ObjectId::Kind::Block, static_cast<int>(i)};
  }
  return ObjectId{ObjectId::Kind::Table, 0};
}

namespace {

std::vector<PathSegment> transferSegments(const std::vector<JointVector>& waypoints, MotionKind kind, int move,
                                          const TaskOptions& options) {
  std::vector<PathSegment> segments = polylineSegments(waypoints, toString(kind), move);
  // Blended, a transfer runs on into the tool line that follows it; only the return home ends at rest.
  if (options.timing.blend && kind != MotionKind::Home) segments.back().rest_at_end = false;
  return segments;
}

// The two transfers of a planned move polished side by side: each times its own span, so the answers do not
// depend on the threads.
void polishTransfers(const TaskContext& c, MovePlan& plan) {
  if (c.options->polish <= 0 || plan.motions.size() != 6) return;
  const Clock::time_point t0 = Clock::now();
  parallelFor(2, c.options->threads, [&](std::size_t k) {
    if (k == 0) polishTransfer(c, plan.motions[0], {}, firstChord(plan.motions[1]));
    else polishTransfer(c, plan.motions[3], lastChord(plan.motions[2]), firstChord(plan.motions[4]));
  });
  plan.planning_s += secondsSince(t0);
}

}  // namespace

void polishTransfer(const TaskContext& c, PlannedMotion& m, const std::vector<PathSegment>& before,
                    const std::vector<PathSegment>& after) {
  if (c.options->polish <= 0 || m.waypoints.size() < 3 || !m.planning_checker) return;
  const Clock::time_point t0 = Clock::now();
  // The path is checked on the scene it was planned on, padded as the planner padded it.
  const PlanningSetup setup = makePlanningSetup(m.planning_checker, m.waypoints.front(), m.waypoints.back(),
                                                c.options->plan);
  TimePolishOptions options;
  options.evaluations = c.options->polish;
  const TimePolishResult polished = polishForTime(*setup.simple->getSpaceInformation(), m.waypoints, before, after,
                                                  c.options->limits, c.options->timing, options);
  m.record.polish_saved_s = polished.saved_s;
  m.record.polish_timings = polished.timings;
  if (m.record.polish_saved_s > 0.0) {
    const int move = m.segments.empty() ? -1 : m.segments.front().move;
    m.segments = transferSegments(m.waypoints, m.record.kind, move, *c.options);
    m.record.path_length = pathLength(m.waypoints);
  }
  m.record.polish_time_s = secondsSince(t0);
  m.record.planning_time_s += m.record.polish_time_s;
}

PlannedMotion planTransfer(TaskContext& context, const WorldState& world, const JointVector& q,
                           const JointVector& goal, MotionKind kind, int move, bool& ok,
                           const std::vector<int>& grasp_zone, const std::vector<PathSegment>& before,
                           const std::vector<PathSegment>& after) {
  PlannedMotion m;
  const double margin = context.margin;
  m.checker = makeChecker(context, world, margin, grasp_zone, 0.0);
  // Clearance is measured from what the margin applies to: the blocks in the grasp zone are left out.
  WorldState measured = world;
  for (int b : grasp_zone)
    for (int link = 0; link < static_cast<int>(context.robot->links().size()); ++link)
      measured.allowed_contacts.push_back({ObjectId{ObjectId::Kind::Link, link}, ObjectId{ObjectId::Kind::Block, b}});
  m.clearance_checker = makeChecker(context, measured);
  PlanOptions plan = context.options->plan;
  plan.seed = deriveSeed(context.options->plan.seed, context.motions_planned++);
  plan.interpolate = false;
  plan.direct_first = !context.options->planner_only;
  plan.partial_shortcuts = kTransferPartialShortcuts;
  plan.via_points = context.options->planner_only ? 0 : kTransferViaPoints;
  plan.threads = viaPointThreads(*context.options);  // the timing and the re-check work on the waypoints and the timed trajectory
  plan.attempt_threads = context.options->threads;   // attempts side by side: each on one thread, with its via points
  plan.fallback_attempts = context.options->fallback_attempts;
  // Several attempts are compared by the time the arm takes, as the polish times a transfer, not by their length
  // in joint space: the shortest path is often not the fastest (seed-5: four attempts kept by length take 1.0 s
  // longer than one).
  const TaskOptions& options = *context.options;
  plan.path_cost = [&options, &before, &after, kind, move](const std::vector<JointVector>& waypoints) {
    std::vector<PathSegment> span = before;
    for (PathSegment& s : transferSegments(waypoints, kind, move, options)) span.push_back(std::move(s));
    span.insert(span.end(), after.begin(), after.end());
    return restToRestSeconds(std::move(span), options);
  };
  // The planner checks states max_step of motion apart, so between two of them a point comes at most
  // max_step / 2 closer to anything than it is at the nearer one: planned with that padding, the path is free
  // on the unpadded scene everywhere in between (the final re-check's scene, m.checker).
  const auto padded = makeChecker(context, world, transferPadding(context), grasp_zone, 0.5 * plan.max_step,
                                  0.5 * plan.max_step);
  const PlanResult r = planMotion(padded, q, goal, plan);
  if (context.options->polish > 0) m.planning_checker = padded;  // kept for the polish alone
  ok = r.solved();
  m.record.kind = kind;
  m.record.planner = plan.planner;
  m.record.status = toString(r.status);
  m.record.planning_time_s = r.planning_time + r.simplify_time;  // the search and the shortening
  m.record.planner_runs = r.attempts;
  m.record.path_length = r.path_length;
  m.record.message = r.message;
  m.record.method = r.method == PlanResult::Method::Direct     ? MotionMethod::Direct
                    : r.method == PlanResult::Method::ViaPoint ? MotionMethod::ViaPoint
                                                               : MotionMethod::Planner;
  if (!ok && context.margin > 0.0)
    m.record.message += " (keeping a " + formatMillimetres(context.margin) + " margin)";
  if (ok) {
    m.waypoints = r.waypoints;
    m.segments = transferSegments(m.waypoints, kind, move, *context.options);
  }
  return m;
}

namespace {

// The move with grasps of one kind at the pick and the place: a block held from the side is set down from the side.
MovePlan planPickPlaceWith(TaskContext& c, const WorldState& world, const JointVector& q, const MoveSpec& move,
                           GraspKind kind) {
  MovePlan plan;
  const std::string& name = c.scenario->blocks[static_cast<std::size_t>(move.block)].name;
  const Eigen::Vector3d from = world.block_positions[static_cast<std::size_t>(move.block)];
  const ObjectId pick_support = supportOf(*c.scenario, world, move.block);

  // The scenes of the move's motions: what is held, where the blocks are, and what may touch.
  const Clock::time_point t0 = Clock::now();
  const WorldState held = holding(world, move.block, kind);
  WorldState after = world;
  after.block_positions[static_cast<std::size_t>(move.block)] = move.to;
  // Side grasps pass close to the table and the blocks below at the block's height (the wrist's rotor is as wide
  // as a block): their lines are checked with the planner's resolution as padding, so that the arm clears what
  // it passes between the states checked, as the transfers do.
  const double line_padding = kind != GraspKind::TopDown ? 0.5 * c.options->plan.max_step : 0.0;
  const auto descend_scene = makeChecker(c, withFingerContacts(c, world, move.block), line_padding);
  const auto lift_scene = makeChecker(c, withHeldContact(held, pick_support), line_padding);
  const auto lower_scene = makeChecker(c, withHeldContact(held, move.place_support), line_padding);
  const auto retreat_scene = makeChecker(c, withFingerContacts(c, after, move.block), line_padding);

  // The pre-grasp and pre-place poses end transfers: they must be free on the padded scenes the transfers are
  // planned on.
  // The margin keeps the arm off the scene; the arm's own links, and the blocks in the grasp zone, are padded by
  // the planner's resolution only. The block just released (the transfer starts above it) and the one to pick are in the grasp zone.
  const double resolution = 0.5 * c.options->plan.max_step;
  std::vector<int> pick_zone{move.block};
  if (c.last_released >= 0) pick_zone.push_back(c.last_released);
  const auto free_planning = makeChecker(c, world, transferPadding(c), pick_zone, resolution, resolution);
  const auto carry_planning = makeChecker(c, held, transferPadding(c), {}, 0.0, resolution);
  plan.scenes_s = secondsSince(t0);
  plan.grasps_s = plan.scenes_s;  // the grasp searches below add theirs, including grasps checked later

  const MoveArms arms = static_cast<std::size_t>(move.index) < c.options->arms.size()
                             ? c.options->arms[static_cast<std::size_t>(move.index)]
                             : MoveArms{};
  GraspSearch picks(c, kind, GraspUse::Pick, from, q, *free_planning, *descend_scene, *lift_scene, *carry_planning, plan);
  const CheckedGrasp* first_pick = picks.inTurn(0, arms.pick);
  std::optional<GraspSearch> places;
  std::shared_ptr<const CollisionChecker> after_planning;
  if (first_pick) {
    after_planning = makeChecker(c, after, transferPadding(c), {move.block}, resolution, resolution);
    places.emplace(c, kind, GraspUse::Place, move.to, first_pick->grasp.q_above, *carry_planning, *lower_scene,
                   *retreat_scene, *after_planning, plan);
  }
  const CheckedGrasp* first_place = places ? places->inTurn(0, arms.place) : nullptr;
  if (!first_pick || !first_place) {
    const bool pick = !first_pick;
    const std::string what = pick ? "grasp of '" + name + "' at " + formatPoint(from)
                                  : "placement of '" + name + "' at " + formatPoint(move.to);
    // Out of reach and blocked are different faults for the user (move the block, or clear the obstacle).
    const std::string approach = std::to_string(std::lround(c.options->approach_height * 1e3)) + " mm";
    plan.failure = (pick ? picks.reachable() : places->reachable())
                       ? "no collision-free " + std::string(toString(kind)) + " " + what + ": " +
                             rejectionText(pick ? picks.rejections() : places->rejections())
                       : "no " + std::string(toString(kind)) + " " + what +
                             ": out of the arm's reach (no inverse-kinematics solution within the joint limits for the "
                             "tool " + toolDescription(kind, approach) + ")";
    plan.failure += " (" + std::to_string(c.options->yaw_count) +
                    (kind == GraspKind::TopDown ? " yaws" : " directions") + " x every IK branch tried)" +
                    whatTheyHit(pick ? picks.obstructions() : places->obstructions());
    plan.no_grasp = pick;
    return plan;
  }

  std::string last_failure;
  for (std::size_t i = 0; const CheckedGrasp* next_pick = picks.inTurn(i, arms.pick); ++i) {
    const CheckedGrasp& pick = *next_pick;
    bool ok = false;
    PlannedMotion to_pick = planTransfer(c, world, q, pick.grasp.q_above, MotionKind::TransferToPick, move.index, ok,
                                         pick_zone, {}, attemptChord(c, pick.lines.in, MotionKind::Descend, move.index, true));
    plan.planning_s += to_pick.record.planning_time_s;
    if (!ok) {
      last_failure = "transfer to the pre-grasp of '" + name + "': " + to_pick.record.planner + " " +
                     to_pick.record.status + " (" + to_pick.record.message + ")";
      plan.motions = {to_pick};
      continue;
    }
    for (std::size_t k = 0; const CheckedGrasp* next_place = places->inTurn(k, arms.place); ++k) {
      const CheckedGrasp& place = *next_place;
      PlannedMotion carry = planTransfer(c, held, pick.lines.departure(), place.grasp.q_above, MotionKind::TransferToPlace,
                                         move.index, ok, {}, attemptChord(c, pick.lines.out, MotionKind::Lift, move.index, false),
                                         attemptChord(c, place.lines.in, MotionKind::Lower, move.index, true));
      plan.planning_s += carry.record.planning_time_s;
      if (!ok) {
        last_failure = "transfer of '" + name + "' to its pre-place pose: " + carry.record.planner + " " +
                       carry.record.status + " (" + carry.record.message + ")";
        plan.motions = {to_pick, toolMotion(c.robot, pick.lines.in, descend_scene, MotionKind::Descend, move.index, *c.options),
                        toolMotion(c.robot, pick.lines.out, lift_scene, MotionKind::Lift, move.index, *c.options), carry};
        continue;
      }
      ArmChoice best{&pick, std::move(to_pick), &place, std::move(carry), 0.0};
      if (c.options->compare_arms && arms == MoveArms{}) best = fasterArms(c, world, held, q, std::move(best), picks, *places, move, pick_zone, plan);
      plan.motions = {std::move(best.to_pick),
                      toolMotion(c.robot, best.pick->lines.in, descend_scene, MotionKind::Descend, move.index, *c.options),
                      toolMotion(c.robot, best.pick->lines.out, lift_scene, MotionKind::Lift, move.index, *c.options),
                      std::move(best.carry),
                      toolMotion(c.robot, best.place->lines.in, lower_scene, MotionKind::Lower, move.index, *c.options),
                      toolMotion(c.robot, best.place->lines.out, retreat_scene, MotionKind::Retreat, move.index, *c.options)};
      polishTransfers(c, plan);
      plan.arms = {GraspSearch::armOf(best.pick->grasp), GraspSearch::armOf(best.place->grasp)};
      plan.q_end = best.place->lines.departure();
      plan.grasp = kind;
      plan.ok = true;
      return plan;
    }
  }
  plan.failure = last_failure;
  return plan;
}

}  // namespace

MovePlan planPickPlace(TaskContext& c, const WorldState& world, const JointVector& q, const MoveSpec& move) {
  MovePlan plan = planPickPlaceWith(c, world, q, move, GraspKind::TopDown);
  if (plan.ok || !c.options->side_grasps) return plan;
  // The top-down failure is the one to show (the others are fallbacks), with what each fallback met. Side grasps
  // come before angled ones so that what side grasps solve is planned as it was before angled grasps existed.
  for (GraspKind kind : {GraspKind::Side, GraspKind::Angled}) {
    MovePlan other = planPickPlaceWith(c, world, q, move, kind);
    if (other.ok) {
      other.addTimesOf(plan);
      return other;
    }
    plan.addTimesOf(other);
    plan.failure += std::string(kind == GraspKind::Side ? "; from the side: " : "; angled: ") + other.failure;
    plan.no_grasp = plan.no_grasp && other.no_grasp;
  }
  return plan;
}

}  // namespace puma_blocks
