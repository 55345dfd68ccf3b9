#pragma once
// Strategy selection by name: the one entry point the rest of the product (the CLI, the task pipeline) calls.

#include <string>
#include <vector>

#include "puma_blocks/task/blocks_problem.h"
#include "puma_blocks/task/plan.h"

namespace puma_blocks {

/// \brief The strategy names, the default ("optimal") first.
const std::vector<std::string>& strategyNames();

/// \brief Plans the moves with the named strategy: "optimal" (planOptimal, default options), "seed" (planSeed),
/// "table" (planTable) or "seed-rule" (planSeedRule: the report's own choice between seed and table). A failure is
/// returned in the Plan, not thrown.
/// \throws InputError for an unknown strategy name or an invalid problem.
Plan planMoves(const BlocksProblem& problem, const std::string& strategy = "optimal");

}  // namespace puma_blocks
