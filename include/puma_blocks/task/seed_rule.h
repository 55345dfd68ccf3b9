#pragma once
// The "seed-rule" strategy: the seed report's own choice between its two approaches (its "Comparison" section).
// The first approach (Algorithms 1-3, the "seed" strategy) when N^2 < L x B, the alternate one (every block to its
// own spot, then build: the "table" strategy) otherwise; N the number of blocks, L x B the table's area in the
// cells its spot search scans.

#include <cstddef>
#include <string>

#include "puma_blocks/task/blocks_problem.h"
#include "puma_blocks/task/plan.h"

namespace puma_blocks {

/// \brief The rule's decision: the strategy it names ("seed" or "table") and a sentence with the numbers.
struct SeedRuleChoice {
  std::string strategy;
  std::string why;
};

/// \brief Applies the report's rule to `blocks` blocks on a table of `length_cells` x `breadth_cells` cells.
SeedRuleChoice chooseSeedApproach(std::size_t blocks, int length_cells, int breadth_cells);

/// \brief Plans with the approach the rule chooses; Plan::strategy is "seed-rule" and Plan::rule says which
/// approach was taken and why. A failure of that approach is returned as it is (the rule does not try the other).
/// \throws InputError when the problem does not know its table's size in cells (BlocksProblem::table_length_cells).
Plan planSeedRule(const BlocksProblem& problem);

}  // namespace puma_blocks
