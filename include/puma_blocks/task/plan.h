#pragma once
// What a blocks-world strategy returns: the moves, their count, the lower bound, or why there is no plan.

#include <cstddef>
#include <string>
#include <vector>

#include "puma_blocks/task/blocks_world.h"

namespace puma_blocks {

/// \brief A strategy's result. Failure is a status with a reason, not an exception.
struct Plan {
  std::string strategy;     ///< "optimal", "seed", "table" or "seed-rule"
  bool solved = false;      ///< true when `moves` lead from the initial state to the goal tower
  std::vector<Move> moves;  ///< in execution order; each legal in the state the previous ones leave
  int lower_bound = 0;      ///< moveLowerBound of the initial state
  /// When not solved: why (a refusal or a failure). When solved: a note, e.g. why the bound was not met; may be empty.
  std::string reason;
  /// optimal only: true when the exhaustive fewest-moves search produced the moves (the rule alone fell short).
  bool searched = false;
  /// seed-rule only: which of the report's approaches its rule took, and why (the numbers it compared).
  std::string rule;

  /// Number of moves.
  std::size_t count() const { return moves.size(); }
  /// True when solved in exactly lower_bound moves (so provably with the fewest moves).
  bool boundMet() const { return solved && static_cast<int>(moves.size()) == lower_bound; }
};

}  // namespace puma_blocks
