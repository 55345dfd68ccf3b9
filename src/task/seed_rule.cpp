#include "puma_blocks/task/seed_rule.h"

#include "puma_blocks/common/input_error.h"
#include "puma_blocks/task/seed_strategy.h"
#include "puma_blocks/task/table_strategy.h"

namespace puma_blocks {

SeedRuleChoice chooseSeedApproach(std::size_t blocks, int length_cells, int breadth_cells) {
  const std::size_t n2 = blocks * blocks;
  const std::size_t area = static_cast<std::size_t>(length_cells) * static_cast<std::size_t>(breadth_cells);
  const std::string numbers = "N^2 = " + std::to_string(blocks) + "^2 = " + std::to_string(n2) +
                              (n2 < area ? " < " : " >= ") + "L x B = " + std::to_string(length_cells) + " x " +
                              std::to_string(breadth_cells) + " = " + std::to_string(area) + " table cells";
  if (n2 < area) return {"seed", numbers + ": the first approach (Algorithms 1-3, strategy seed)"};
  return {"table", numbers + ": the alternate approach (every block to its own spot, then build; strategy table)"};
}

Plan planSeedRule(const BlocksProblem& problem) {
  if (problem.table_length_cells <= 0 || problem.table_breadth_cells <= 0)
    throw InputError("task planner", "strategy",
                     "seed-rule needs the table's size in spot cells (L x B), which this problem does not give");
  std::size_t blocks = problem.initial.destination.size();
  for (const auto& spot : problem.initial.spots) blocks += spot.size();
  const SeedRuleChoice choice = chooseSeedApproach(blocks, problem.table_length_cells, problem.table_breadth_cells);
  Plan plan = choice.strategy == "seed" ? planSeed(problem) : planTable(problem);
  plan.strategy = "seed-rule";
  plan.rule = choice.why;
  return plan;
}

}  // namespace puma_blocks
