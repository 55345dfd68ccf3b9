#include "puma_blocks/planning/partial_shortcut.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "puma_blocks/common/joint_distance.h"
#include "puma_blocks/planning/edge_checker.h"
#include "puma_blocks/planning/joint_space.h"
#include "puma_blocks/planning/motion_planner.h"

namespace ob = ompl::base;

namespace puma_blocks {
namespace {

JointVector lerp(const JointVector& a, const JointVector& b, double t) {
  JointVector q{};
  for (std::size_t j = 0; j < kDof; ++j) q[j] = a[j] + t * (b[j] - a[j]);
  return q;
}

std::vector<JointVector> subdivided(const std::vector<JointVector>& path, double max_segment) {
  std::vector<JointVector> out{path.front()};
  for (std::size_t i = 1; i < path.size(); ++i) {
    const auto n = static_cast<int>(std::max(1.0, std::ceil(jointDistance(path[i - 1], path[i]) / max_segment)));
    for (int k = 1; k <= n; ++k) out.push_back(k == n ? path[i] : lerp(path[i - 1], path[i], static_cast<double>(k) / n));
  }
  return out;
}

// Cumulative arc length at each vertex.
std::vector<double> arcLengths(const std::vector<JointVector>& path) {
  std::vector<double> s{0.0};
  for (std::size_t i = 1; i < path.size(); ++i) s.push_back(s.back() + jointDistance(path[i - 1], path[i]));
  return s;
}

// The point at arc length `at`, and the index of the vertex that starts its edge.
JointVector pointAt(const std::vector<JointVector>& path, const std::vector<double>& s, double at, std::size_t& edge) {
  edge = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), at) - s.begin());
  edge = std::clamp<std::size_t>(edge, 1, path.size() - 1) - 1;
  const double length = s[edge + 1] - s[edge];
  return lerp(path[edge], path[edge + 1], length > 0.0 ? (at - s[edge]) / length : 0.0);
}


}  // namespace

int clampOvershoots(const ob::SpaceInformation& si, std::vector<JointVector>& path) {
  if (path.size() < 3) return 0;
  EdgeChecker edges(si);
  int kept = 0;
  for (std::size_t v = 1; v + 1 < path.size(); ++v)
    for (std::size_t j = 0; j < kDof; ++j) {
      const double lo = std::min(path[v - 1][j], path[v + 1][j]), hi = std::max(path[v - 1][j], path[v + 1][j]);
      const double now = path[v][j], target = std::clamp(now, lo, hi);
      if (target == now) continue;
      for (double f : {1.0, 0.5, 0.25}) {
        JointVector q = path[v];
        q[j] = now + f * (target - now);
        if (edges.valid(path[v - 1], q) && edges.valid(q, path[v + 1])) {
          path[v] = q;
          ++kept;
          break;
        }
      }
    }
  return kept;
}

int partialShortcut(const ob::SpaceInformation& si, std::vector<JointVector>& path,
                    const PartialShortcutOptions& options) {
  if (path.size() < 3) return 0;
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> joint(0, kDof - 1);
  EdgeChecker edges(si);
  path = subdivided(path, options.max_segment);
  int kept = 0;
  for (int it = 0; it < options.iterations; ++it) {
    const std::vector<double> s = arcLengths(path);
    double ta = unit(rng) * s.back(), tb = unit(rng) * s.back();
    if (ta > tb) std::swap(ta, tb);
    std::size_t ea = 0, eb = 0;
    const JointVector qa = pointAt(path, s, ta, ea), qb = pointAt(path, s, tb, eb);
    if (eb <= ea) continue;  // no vertex in between: nothing to straighten
    const std::size_t j = joint(rng);
    // The new stretch: qa, the vertices ea + 1 .. eb with joint j straightened, qb.
    std::vector<JointVector> stretch{qa};
    for (std::size_t v = ea + 1; v <= eb; ++v) {
      JointVector q = path[v];
      q[j] = qa[j] + (qb[j] - qa[j]) * (s[v] - ta) / (tb - ta);
      stretch.push_back(q);
    }
    stretch.push_back(qb);
    double before = jointDistance(qa, path[ea + 1]) + jointDistance(path[eb], qb), after = 0.0;
    for (std::size_t v = ea + 1; v < eb; ++v) before += jointDistance(path[v], path[v + 1]);
    for (std::size_t k = 1; k < stretch.size(); ++k) after += jointDistance(stretch[k - 1], stretch[k]);
    if (!(after < before - 1e-9)) continue;
    bool valid = true;
    for (std::size_t k = 1; valid && k < stretch.size(); ++k) valid = edges.valid(stretch[k - 1], stretch[k]);
    if (!valid) continue;
    std::vector<JointVector> next(path.begin(), path.begin() + static_cast<long>(ea) + 1);
    next.insert(next.end(), stretch.begin(), stretch.end());
    next.insert(next.end(), path.begin() + static_cast<long>(eb) + 1, path.end());
    path = std::move(next);
    ++kept;
  }
  return kept;
}

}  // namespace puma_blocks
