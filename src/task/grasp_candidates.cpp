#include "puma_blocks/task/grasp_candidates.h"

#include <algorithm>
#include <cmath>

namespace puma_blocks {

namespace {

void sortByDistance(std::vector<Grasp>& grasps, const JointVector& reference) {
  std::stable_sort(grasps.begin(), grasps.end(), [&](const Grasp& a, const Grasp& b) {
    return jointDistance(a.q_above, reference) < jointDistance(b.q_above, reference);
  });
}

void addIkSolutions(const RobotModel& model, Grasp grasp, const JointVector& reference, std::vector<Grasp>& out) {
  IkSolutions solutions;
  solveIkTool(model, grasp.above, solutions, reference);
  for (const IkSolution& sol : solutions) {
    grasp.branch = sol.branch;
    grasp.q_above = sol.q;
    out.push_back(grasp);
  }
}

// The line from `from` to `to` (same orientation) continuing from the previous line's end, appended to `lines`.
bool appendLine(const RobotModel& model, const Grasp& g, const Pose& from, const Pose& to, std::vector<ToolLine>& lines,
                const JointVector& q_from) {
  std::optional<ToolLine> line = ToolLine::make(model, from, to, g.branch, q_from);
  if (!line) return false;
  lines.push_back(std::move(*line));
  return true;
}

Pose raised(const Pose& p, const Grasp& g, double dz) {
  Pose q = p;
  q.translation() += dz * g.up;
  return q;
}

}  // namespace

const char* toString(GraspKind kind) {
  switch (kind) {
    case GraspKind::Side: return "side";
    case GraspKind::Angled: return "angled";
    default: return "top-down";
  }
}

std::optional<GraspKind> graspKindNamed(const std::string& name) {
  for (GraspKind kind : {GraspKind::TopDown, GraspKind::Side, GraspKind::Angled})
    if (name == toString(kind)) return kind;
  return std::nullopt;
}

double graspTilt(GraspKind kind) {
  switch (kind) {
    case GraspKind::Side: return M_PI / 2;
    case GraspKind::Angled: return M_PI / 4;
    default: return 0.0;
  }
}

double graspRise(GraspKind kind) { return kind == GraspKind::Side ? kSideGraspRise : 0.0; }

namespace {

// sin and cos of the kind's tilt, exact for the level tool (a side grasp's pose has no rounding in its z).
Eigen::Vector2d tiltSinCos(GraspKind kind) {
  if (kind == GraspKind::Side) return {1.0, 0.0};
  const double t = graspTilt(kind);
  return {std::sin(t), std::cos(t)};
}

}  // namespace

Pose topDownToolPose(const Eigen::Vector3d& point, double yaw) {
  Pose p = Pose::Identity();
  // z down: a half turn about x, then the yaw about the world vertical.
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
               Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  p.translation() = point;
  return p;
}

Pose tiltedToolPose(const Eigen::Vector3d& point, double yaw, GraspKind kind) {
  // z towards the block, y level across the azimuth (the jaws close along y, so they meet the cylinder's sides),
  // x = y cross z. Held the other way up is the same pose with joint 6 half a turn on.
  const Eigen::Vector2d t = tiltSinCos(kind);
  const Eigen::Vector3d z(t[0] * std::cos(yaw), t[0] * std::sin(yaw), -t[1]);
  const Eigen::Vector3d y(-std::sin(yaw), std::cos(yaw), 0.0);
  Pose p = Pose::Identity();
  p.linear().col(0) = y.cross(z);
  p.linear().col(1) = y;
  p.linear().col(2) = z;
  p.translation() = point;
  return p;
}

std::optional<GraspLines> graspLines(const RobotModel& model, const Grasp& g) {
  GraspLines lines;
  if (g.kind == GraspKind::TopDown) {
    if (!appendLine(model, g, g.above, g.contact, lines.in, g.q_above)) return std::nullopt;
    lines.out.push_back(lines.in.back().reversed());
    return lines;
  }
  const Pose lifted = raised(g.contact, g, g.set_down);
  if (g.use == GraspUse::Pick) {
    // In level with the block, lift it off its support, back out at that height.
    const Pose out = raised(g.above, g, g.set_down);
    if (!appendLine(model, g, g.above, g.contact, lines.in, g.q_above)) return std::nullopt;
    if (!appendLine(model, g, g.contact, lifted, lines.out, lines.in.back().qTo())) return std::nullopt;
    if (!appendLine(model, g, lifted, out, lines.out, lines.out.back().qTo())) return std::nullopt;
  } else {
    // In above the support, set the block down on it, back out level with it.
    const Pose out = raised(g.above, g, -g.set_down);
    if (!appendLine(model, g, g.above, lifted, lines.in, g.q_above)) return std::nullopt;
    if (!appendLine(model, g, lifted, g.contact, lines.in, lines.in.back().qTo())) return std::nullopt;
    if (!appendLine(model, g, g.contact, out, lines.out, lines.in.back().qTo())) return std::nullopt;
  }
  return lines;
}

std::vector<Grasp> topDownGrasps(const RobotModel& model, const Pose& base_pose, const Eigen::Vector3d& block_centre,
                                 double approach_height, int yaw_count, const JointVector& reference, GraspUse use) {
  std::vector<Grasp> grasps;
  const Pose world_to_base = base_pose.inverse();
  for (int k = 0; k < yaw_count; ++k) {
    Grasp g;
    g.kind = GraspKind::TopDown;
    g.use = use;
    g.yaw = 2.0 * M_PI * k / yaw_count;
    g.contact = world_to_base * topDownToolPose(block_centre, g.yaw);
    g.above = world_to_base * topDownToolPose(block_centre + Eigen::Vector3d(0, 0, approach_height), g.yaw);
    addIkSolutions(model, g, reference, grasps);
  }
  sortByDistance(grasps, reference);
  return grasps;
}

std::vector<Grasp> tiltedGrasps(const RobotModel& model, const Pose& base_pose, const Eigen::Vector3d& block_centre,
                                GraspKind kind, double approach_distance, double set_down, int yaw_count,
                                const JointVector& reference, GraspUse use) {
  std::vector<Grasp> grasps;
  const Pose world_to_base = base_pose.inverse();
  const Eigen::Vector3d point = block_centre + Eigen::Vector3d(0, 0, graspRise(kind));
  for (int k = 0; k < yaw_count; ++k) {
    Grasp g;
    g.kind = kind;
    g.use = use;
    g.yaw = 2.0 * M_PI * k / yaw_count;
    g.set_down = set_down;
    g.up = world_to_base.linear() * Eigen::Vector3d::UnitZ();
    const Pose contact = tiltedToolPose(point, g.yaw, kind);
    const Eigen::Vector3d start = point - approach_distance * contact.linear().col(2) +
                                  Eigen::Vector3d(0, 0, use == GraspUse::Place ? set_down : 0.0);
    g.contact = world_to_base * contact;
    g.above = world_to_base * tiltedToolPose(start, g.yaw, kind);
    addIkSolutions(model, g, reference, grasps);
  }
  sortByDistance(grasps, reference);
  return grasps;
}

Pose heldInTool(GraspKind kind) {
  Pose p = Pose::Identity();
  if (kind == GraspKind::TopDown) return p;  // the tool point at the block centre, the block's axis the tool's z
  // The block upright: the world's vertical is (-sin t, 0, -cos t) in the tool frame; its centre graspRise below
  // the tool point. A side grasp: the block's axis against the tool's x, which points down.
  const Eigen::Vector2d t = tiltSinCos(kind);
  const Eigen::Vector3d down(t[0], 0.0, t[1]);
  p.linear().col(2) = -down;
  p.linear().col(1) = Eigen::Vector3d::UnitY();
  p.linear().col(0) = p.linear().col(1).cross(p.linear().col(2));
  p.translation() = graspRise(kind) * down;
  return p;
}

}  // namespace puma_blocks
