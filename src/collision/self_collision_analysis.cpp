// Sampling the joint space for link pairs that never (or always) touch.

#include "puma_blocks/collision/self_collision_analysis.h"

#include <random>
#include <sstream>

#include "primitive_collision.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/model/forward_kinematics.h"
#include "robot_shapes.h"

namespace puma_blocks {

using collision_detail::PlacedPrimitive;
using Reason = SelfCollisionPairResult::Reason;

namespace {

struct ShapePairToSample {
  std::size_t a, b;       // indices into the shape list
  std::size_t result;     // index into the analysis' pairs
};

// Per-sample poses and libccd objects of every shape, exact and grown by the padding.
struct SampleScratch {
  LinkPoses links;
  std::vector<Pose> pose;
  std::vector<PlacedPrimitive> exact, grown;
};

}  // namespace

const char* reasonName(Reason reason) {
  switch (reason) {
    case Reason::Checked: return "checked";
    case Reason::Adjacent: return "adjacent";
    case Reason::Never: return "never";
    case Reason::Always: return "always";
  }
  return "checked";
}

SelfCollisionAnalysis analyzeSelfCollision(const RobotModel& robot, const SelfCollisionSampling& sampling) {
  if (sampling.samples == 0) throw InputError("self-collision sampling", "samples", "must be at least 1");
  if (!(sampling.padding >= 0.0)) throw InputError("self-collision sampling", "padding", "must be >= 0 metres");
  const std::vector<collision_detail::RobotShape> shapes = collision_detail::robotShapes(robot);
  const std::vector<int> bodies = collision_detail::rigidBodies(robot);
  const auto& links = robot.links();

  SelfCollisionAnalysis analysis;
  analysis.sampling = sampling;
  std::vector<ShapePairToSample> to_sample;
  for (std::size_t a = 0; a < links.size(); ++a) {
    if (links[a].collisions.empty()) continue;
    for (std::size_t b = a + 1; b < links.size(); ++b) {
      if (links[b].collisions.empty()) continue;
      SelfCollisionPairResult r;
      r.first = links[a].name;
      r.second = links[b].name;
      const bool adjacent = collision_detail::adjacentLinks(robot, bodies, static_cast<int>(a), static_cast<int>(b));
      r.reason = adjacent ? Reason::Adjacent : Reason::Checked;
      analysis.pairs.push_back(r);
      if (adjacent) continue;
      for (std::size_t i = 0; i < shapes.size(); ++i)
        for (std::size_t j = 0; j < shapes.size(); ++j)
          if (shapes[i].link == static_cast<int>(a) && shapes[j].link == static_cast<int>(b))
            to_sample.push_back({i, j, analysis.pairs.size() - 1});
    }
  }

  std::vector<collision_detail::Primitive> grown(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) grown[i] = collision_detail::inflated(shapes[i].primitive, sampling.padding);

  std::mt19937_64 rng(sampling.seed);
  std::array<std::uniform_real_distribution<double>, kDof> joint;
  for (std::size_t j = 0; j < kDof; ++j) joint[j] = std::uniform_real_distribution<double>(robot.joints()[j].lower, robot.joints()[j].upper);
  SampleScratch s;
  s.pose.resize(shapes.size());
  s.exact.resize(shapes.size());
  s.grown.resize(shapes.size());
  // A pair of links touches in a sample when any of their primitive pairs does; count each link pair once.
  std::vector<char> touched(analysis.pairs.size()), near(analysis.pairs.size());
  for (std::size_t n = 0; n < sampling.samples; ++n) {
    JointVector q;
    for (std::size_t j = 0; j < kDof; ++j) q[j] = joint[j](rng);
    computeLinkPoses(robot, q, s.links);
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      s.pose[i] = s.links.pose[static_cast<std::size_t>(shapes[i].link)] * shapes[i].origin;
      collision_detail::place(shapes[i].primitive, s.pose[i], s.exact[i]);
      collision_detail::place(grown[i], s.pose[i], s.grown[i]);
    }
    std::fill(touched.begin(), touched.end(), 0);
    std::fill(near.begin(), near.end(), 0);
    for (const ShapePairToSample& p : to_sample) {
      const double reach = shapes[p.a].radius + shapes[p.b].radius + 2.0 * sampling.padding;
      if ((s.pose[p.a].translation() - s.pose[p.b].translation()).squaredNorm() > reach * reach) continue;
      if (!near[p.result] && collision_detail::intersect(s.grown[p.a], s.grown[p.b])) near[p.result] = 1;
      if (near[p.result] && !touched[p.result] && collision_detail::intersect(s.exact[p.a], s.exact[p.b]))
        touched[p.result] = 1;
    }
    for (std::size_t r = 0; r < analysis.pairs.size(); ++r) {
      analysis.pairs[r].contacts += static_cast<std::uint64_t>(touched[r]);
      analysis.pairs[r].near += static_cast<std::uint64_t>(near[r]);
    }
  }
  for (SelfCollisionPairResult& r : analysis.pairs) {
    if (r.reason == Reason::Adjacent) continue;
    if (r.near == 0) r.reason = Reason::Never;
    else if (r.contacts == sampling.samples) r.reason = Reason::Always;
  }
  return analysis;
}

SelfCollisionMatrix SelfCollisionAnalysis::matrix() const {
  SelfCollisionMatrix m;
  for (const SelfCollisionPairResult& r : pairs)
    if (r.reason != Reason::Checked) m.disabled.emplace_back(r.first, r.second);
  return m;
}

std::string SelfCollisionAnalysis::toSrdf(const std::string& robot_name, const std::string& header) const {
  std::string comment = header;
  for (std::size_t at; (at = comment.find("--")) != std::string::npos;) comment.replace(at, 2, "- -");
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!--\n";
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "  " << line << "\n";
  out << "-->\n<robot name=\"" << robot_name << "\">\n";
  for (const SelfCollisionPairResult& r : pairs) {
    if (r.reason == Reason::Checked) continue;
    std::string reason = reasonName(r.reason);
    reason[0] = static_cast<char>(reason[0] - 'a' + 'A');  // MoveIt's spelling: Adjacent, Never, Always
    out << "  <disable_collisions link1=\"" << r.first << "\" link2=\"" << r.second << "\" reason=\"" << reason
        << "\"/>\n";
  }
  out << "</robot>\n";
  return out.str();
}

}  // namespace puma_blocks
