#pragma once
// Free places on the table where a block can be set down aside (kinematic reachability is checked by the caller).

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "puma_blocks/scenario/scenario.h"

namespace puma_blocks {

/// \brief How table spots are laid out and kept apart. Plain struct with defaults.
struct TableSpotOptions {
  double grid = 0.02;    ///< m between candidate spots
  double margin = 0.03;  ///< m of free space kept around a block (for the fingers and palm) beyond touching
};

/// \brief The grid the spot search scans over the table top: `columns` along x, `rows` along y, `options.grid`
/// apart from the table's corner. The seed report's rule between its two approaches counts the table's area in
/// these cells (its L x B).
struct SpotGrid {
  int columns = 0;
  int rows = 0;
  std::size_t cells() const { return static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows); }
};

/// \brief The grid freeTableSpots scans for this scenario's table.
SpotGrid tableSpotGrid(const Scenario& scenario, const TableSpotOptions& options = {});

/// \brief Candidate spots (block centre XY) on the grid over the table (tableSpotGrid): the block's circle inside the table top by
/// `margin`, clear by `margin` of every obstacle standing on the table at block height, at least 2r + margin from the
/// destination and from every position in `occupied`. Sorted by distance to `near`, nearest first (ties by x, y).
std::vector<Eigen::Vector2d> freeTableSpots(const Scenario& scenario, const std::vector<Eigen::Vector2d>& occupied,
                                            const Eigen::Vector2d& destination, const Eigen::Vector2d& near,
                                            const TableSpotOptions& options = {});

/// \brief A subset of `spots` (in their order) pairwise at least 2r + margin apart: how many blocks can be set aside
/// at once.
std::vector<Eigen::Vector2d> packSpots(const std::vector<Eigen::Vector2d>& spots, double radius,
                                       const TableSpotOptions& options = {});

}  // namespace puma_blocks
