#include "sphere_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>
#include <utility>
#include <vector>

namespace puma_blocks::collision_detail {

namespace {

int cells(double length, double cell) {
  if (!(cell > 0.0) || length <= cell) return 1;
  return static_cast<int>(std::ceil(length / cell - 1e-9));
}

// The box [-half, half] cut into n[0] x n[1] x n[2] cells, one sphere per cell through its corners.
// `keep(lo, hi)` drops cells (their xy rectangle) that miss the shape.
template <typename Keep>
void grid(const Eigen::Vector3d& half, const std::array<int, 3>& n, double xy_radius_cap, Keep&& keep,
          std::vector<CoverSphere>& out) {
  const Eigen::Vector3d cell(2.0 * half.x() / n[0], 2.0 * half.y() / n[1], 2.0 * half.z() / n[2]);
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int k = 0; k < n[2]; ++k) {
        const Eigen::Vector3d lo(-half.x() + i * cell.x(), -half.y() + j * cell.y(), -half.z() + k * cell.z());
        const Eigen::Vector3d hi = lo + cell;
        if (!keep(lo, hi)) continue;
        CoverSphere s;
        s.centre = 0.5 * (lo + hi);
        const double xy = std::min(xy_radius_cap, 0.5 * std::hypot(cell.x(), cell.y()));
        s.radius = std::hypot(xy, 0.5 * cell.z());
        out.push_back(s);
      }
}

// The cover itself (sphereCover keeps what this computes).
std::vector<CoverSphere> computeSphereCover(const Primitive& p) {
  std::vector<CoverSphere> out;
  const auto all = [](const Eigen::Vector3d&, const Eigen::Vector3d&) { return true; };
  const double inf = std::numeric_limits<double>::infinity();
  switch (p.type) {
    case Geometry::Type::Box: {
      const Eigen::Vector3d half = 0.5 * p.size;
      // Whole across the thinnest edge, cut along the other two into cells 0.6 times as long as the box is thin
      // (the spheres then stick out of the broad faces by 17 % of the thickness); longer when that would exceed
      // the cap.
      Eigen::Index thin_axis = 0;
      const double thin = p.size.minCoeff(&thin_axis);
      for (double cell = 0.6 * thin;; cell *= 1.15) {
        std::array<int, 3> n{};
        for (int a = 0; a < 3; ++a) n[static_cast<std::size_t>(a)] = a == thin_axis ? 1 : cells(p.size[a], cell);
        if (static_cast<std::size_t>(n[0] * n[1] * n[2]) <= kMaxSpheresPerShape) {
          grid(half, n, inf, all, out);
          break;
        }
      }
      break;
    }
    case Geometry::Type::Cylinder: {
      const double r = p.size.x(), length = p.size.y();
      const Eigen::Vector3d half(r, r, 0.5 * length);
      if (length >= r) {
        // Slices 0.35 radii thick along the axis (the spheres stick out of the side by 1.5 % of the radius); each
        // slice's sphere passes through its rims (radius hypot(r, slice / 2)).
        int n = cells(length, 0.35 * r);
        n = std::min(n, static_cast<int>(kMaxSpheresPerShape));
        grid(half, {1, 1, n}, r, all, out);
      } else {
        // A disc: a grid of cells across it 0.6 times as wide as it is thick (as boxes); cells missing the disc
        // are dropped.
        for (double cell = 0.6 * length;; cell *= 1.15) {
          const int n = cells(2.0 * r, cell);
          std::vector<CoverSphere> trial;
          grid(half, {n, n, 1}, n == 1 ? r : inf,
               [r](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
                 // The point of the cell's xy rectangle nearest to the axis.
                 const double x = std::max(lo.x(), std::min(0.0, hi.x())), y = std::max(lo.y(), std::min(0.0, hi.y()));
                 return x * x + y * y <= r * r;
               },
               trial);
          if (trial.size() <= kMaxSpheresPerShape) {
            out = std::move(trial);
            break;
          }
        }
      }
      break;
    }
    case Geometry::Type::Sphere:
      out.push_back(CoverSphere{Eigen::Vector3d::Zero(), p.size.x()});
      break;
  }
  return out;
}

// The covers computed so far, by primitive. At most kMaxCachedCovers: a scene has a few dozen distinct shapes.
struct CoverCache {
  std::mutex mutex;
  std::vector<std::pair<Primitive, std::vector<CoverSphere>>> covers;
};
constexpr std::size_t kMaxCachedCovers = 256;

}  // namespace

std::vector<CoverSphere> sphereCover(const Primitive& p) {
  // A solve builds some fifty sphere models (a motion's planner, a grasp's straight lines) of the same dozen
  // shapes, and a cover took 2,600 instructions: each is computed once for the process.
  static CoverCache cache;
  const auto same = [&](const std::pair<Primitive, std::vector<CoverSphere>>& e) {
    return e.first.type == p.type && e.first.size == p.size;
  };
  {
    const std::lock_guard<std::mutex> lock(cache.mutex);
    const auto it = std::find_if(cache.covers.begin(), cache.covers.end(), same);
    if (it != cache.covers.end()) return it->second;
  }
  std::vector<CoverSphere> cover = computeSphereCover(p);
  const std::lock_guard<std::mutex> lock(cache.mutex);
  if (cache.covers.size() < kMaxCachedCovers && std::none_of(cache.covers.begin(), cache.covers.end(), same))
    cache.covers.emplace_back(p, cover);
  return cover;
}

double coverBound(const std::vector<CoverSphere>& cover) {
  double bound = 0.0;
  for (const CoverSphere& s : cover) bound = std::max(bound, s.centre.norm() + s.radius);
  return bound;
}

}  // namespace puma_blocks::collision_detail
