#include "puma_blocks/task/strategy.h"

#include "puma_blocks/common/input_error.h"
#include "puma_blocks/task/optimal_strategy.h"
#include "puma_blocks/task/seed_rule.h"
#include "puma_blocks/task/seed_strategy.h"
#include "puma_blocks/task/table_strategy.h"

namespace puma_blocks {

const std::vector<std::string>& strategyNames() {
  static const std::vector<std::string> names{"optimal", "seed", "table", "seed-rule"};
  return names;
}

Plan planMoves(const BlocksProblem& problem, const std::string& strategy) {
  if (strategy == "optimal") return planOptimal(problem);
  if (strategy == "seed") return planSeed(problem);
  if (strategy == "table") return planTable(problem);
  if (strategy == "seed-rule") return planSeedRule(problem);
  throw InputError("task planner", "strategy",
                   "unknown strategy \"" + strategy + "\"; expected optimal, seed, table or seed-rule");
}

}  // namespace puma_blocks
