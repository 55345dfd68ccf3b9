#pragma once
// A blocks-world task: the initial state, the goal tower, and how many table spots there are. Built from
// the identified stacks (stacks.h) or from abstract stacks, and validated once.

#include <cstddef>
#include <optional>
#include <vector>

#include "puma_blocks/task/blocks_world.h"
#include "puma_blocks/task/stacks.h"

namespace puma_blocks {

/// \brief The task: build `goal` (every block, bottom to top) at the destination, starting from `initial`.
///
/// Blocks are numbered 0..n-1. Table spot ids: the initial table stacks first (0..k-1), then the free spots
/// the geometric layer found (k, k+1, ...), in its order.
struct BlocksProblem {
  BlocksState initial;
  std::vector<int> goal;
  /// For spot ids 0..k-1: the index of the stack that stood there in the list given to makeBlocksProblem.
  std::vector<std::size_t> spot_stack;
  /// The table's size in the cells of the spot search (tableSpotGrid), the seed report's L x B, which its rule
  /// between its two approaches reads (strategy "seed-rule"). 0 x 0 when unknown (problems built from abstract stacks).
  int table_length_cells = 0;
  int table_breadth_cells = 0;
};

/// \brief Builds a problem from abstract stacks.
/// \param table_stacks the stacks on the table, bottom to top (spot ids 0..k-1 in this order); none empty.
/// \param destination the blocks already at the destination, bottom to top (may be empty).
/// \param goal the tower to build, bottom to top: every block exactly once.
/// \param free_spots how many further free table spots exist (the geometric layer finds them); nullopt = as many
/// as needed.
/// \throws InputError when the blocks are not 0..n-1 each exactly once, or the goal is not a permutation.
BlocksProblem makeBlocksProblem(const std::vector<std::vector<int>>& table_stacks, const std::vector<int>& destination,
                                const std::vector<int>& goal, std::optional<std::size_t> free_spots);

/// \brief Builds a problem from identified stacks: the stack at index `destination_stack` (see stackAt) is the
/// destination stack, the others become spots 0..k-1 in their order (recorded in `spot_stack`). Other
/// parameters as above.
/// \throws InputError as above, or when `destination_stack` is out of range.
BlocksProblem makeBlocksProblemFromStacks(const std::vector<BlockStack>& stacks, std::optional<std::size_t> destination_stack,
                                          const std::vector<int>& goal, std::optional<std::size_t> free_spots);

/// \brief Checks a problem built by hand (the same checks as makeBlocksProblem). \throws InputError.
void validateBlocksProblem(const BlocksProblem& problem);

/// \brief rank[b] = height of block b in the goal tower. The goal must be a permutation of 0..n-1.
std::vector<int> goalRanks(const std::vector<int>& goal);

}  // namespace puma_blocks
