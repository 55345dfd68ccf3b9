#include "puma_blocks/task/table_spots.h"

#include <algorithm>
#include <cmath>

namespace puma_blocks {

namespace {

// Whether an obstacle reaches down into the layer where blocks stand (a shelf high above does not).
bool standsAtBlockHeight(const Obstacle& o, double top, double layer) {
  const double half = o.shape == Obstacle::Shape::Box ? 0.5 * o.size.z() : 0.5 * o.height;
  return o.center.z() - half < top + layer && o.center.z() + half > top;
}

double footprintDistance(const Obstacle& o, const Eigen::Vector2d& p) {
  if (o.shape == Obstacle::Shape::Cylinder) return (p - o.center.head<2>()).norm() - o.radius;
  const Eigen::Vector2d d = (p - o.center.head<2>()).cwiseAbs() - 0.5 * o.size.head<2>();
  return d.cwiseMax(0.0).norm() + std::min(0.0, d.maxCoeff());
}

}  // namespace

SpotGrid tableSpotGrid(const Scenario& scenario, const TableSpotOptions& options) {
  // From the corners, as the scan places its points, so that the count and the scan agree to the last bit.
  const Eigen::Vector2d lo = scenario.table.center.head<2>() - 0.5 * scenario.table.size.head<2>();
  const Eigen::Vector2d hi = scenario.table.center.head<2>() + 0.5 * scenario.table.size.head<2>();
  return {static_cast<int>(std::floor((hi.x() - lo.x()) / options.grid)) + 1,
          static_cast<int>(std::floor((hi.y() - lo.y()) / options.grid)) + 1};
}

std::vector<Eigen::Vector2d> freeTableSpots(const Scenario& scenario, const std::vector<Eigen::Vector2d>& occupied,
                                            const Eigen::Vector2d& destination, const Eigen::Vector2d& near,
                                            const TableSpotOptions& options) {
  const double r = scenario.block_radius;
  const double keep = 2.0 * r + options.margin;
  const double top = scenario.tableTop();
  const Eigen::Vector2d lo = scenario.table.center.head<2>() - 0.5 * scenario.table.size.head<2>();
  const Eigen::Vector2d hi = scenario.table.center.head<2>() + 0.5 * scenario.table.size.head<2>();
  std::vector<Eigen::Vector2d> spots;
  const SpotGrid grid = tableSpotGrid(scenario, options);
  for (int i = 0; i < grid.columns; ++i) {
    for (int k = 0; k < grid.rows; ++k) {
      const Eigen::Vector2d p(lo.x() + i * options.grid, lo.y() + k * options.grid);
      if ((p - lo).minCoeff() < r + options.margin || (hi - p).minCoeff() < r + options.margin) continue;
      if ((p - destination).norm() < keep) continue;
      bool free = true;
      for (const Eigen::Vector2d& o : occupied) free = free && (p - o).norm() >= keep;
      for (const Obstacle& o : scenario.obstacles)
        free = free && !(standsAtBlockHeight(o, top, scenario.block_height + options.margin) &&
                         footprintDistance(o, p) < r + options.margin);
      if (free) spots.push_back(p);
    }
  }
  std::stable_sort(spots.begin(), spots.end(), [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - near).squaredNorm() < (b - near).squaredNorm();
  });
  return spots;
}

std::vector<Eigen::Vector2d> packSpots(const std::vector<Eigen::Vector2d>& spots, double radius,
                                       const TableSpotOptions& options) {
  std::vector<Eigen::Vector2d> packed;
  for (const Eigen::Vector2d& p : spots) {
    bool apart = true;
    for (const Eigen::Vector2d& q : packed) apart = apart && (p - q).norm() >= 2.0 * radius + options.margin;
    if (apart) packed.push_back(p);
  }
  return packed;
}

}  // namespace puma_blocks
