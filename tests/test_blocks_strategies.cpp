// The strategies against an independent breadth-first search (test_blocks_bfs.h): optimal equals it with
// unlimited table spots on every arrangement of up to 5 blocks and every goal order (and a random sample of 6),
// and stays legal and complete with few spots; the seed and table strategies on the seed's scenes and refusals.

#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "puma_blocks/common/input_error.h"
#include "puma_blocks/task/blocks_problem.h"
#include "puma_blocks/task/move_bound.h"
#include "puma_blocks/task/optimal_strategy.h"
#include "puma_blocks/task/seed_rule.h"
#include "puma_blocks/task/seed_strategy.h"
#include "puma_blocks/task/stacks.h"
#include "puma_blocks/task/strategy.h"
#include "puma_blocks/task/table_strategy.h"
#include "test_blocks_bfs.h"

namespace puma_blocks {
namespace {

using blocks_ref::Arrangement;
using blocks_ref::checkPlan;

BlocksProblem problemOf(const Arrangement& a, const std::vector<int>& goal, std::optional<int> free_spots) {
  std::optional<std::size_t> free;
  if (free_spots) free = static_cast<std::size_t>(*free_spots);
  return makeBlocksProblem(a.table, a.destination, goal, free);
}

std::string caseText(const Arrangement& a, const std::vector<int>& goal, std::optional<int> free_spots) {
  std::string t = "table:";
  for (const auto& s : a.table) {
    t += " [";
    for (int b : s) t += std::to_string(b);
    t += "]";
  }
  t += " destination: [";
  for (int b : a.destination) t += std::to_string(b);
  t += "] goal: [";
  for (int b : goal) t += std::to_string(b);
  return t + "] free spots: " + (free_spots ? std::to_string(*free_spots) : std::string("unlimited"));
}

// Tallies of one sweep with limited spots, printed for the report.
struct LimitedTally {
  int cases = 0, reachable = 0, bound_achievable = 0, rule_met_bound = 0, searched = 0;
  void print(const std::string& label) const {
    std::cout << label << ": " << cases << " cases, " << reachable << " reachable, " << bound_achievable
              << " with the bound achievable (BFS = bound), " << rule_met_bound << " met by the rule alone, " << searched
              << " needed the exact search\n";
  }
};

// One case with unlimited spots: optimal is legal, reaches the goal, and has exactly BFS's count, which is the bound.
void expectOptimalUnlimited(blocks_ref::ReferenceSolver& bfs, const Arrangement& a, const std::vector<int>& goal) {
  const Plan plan = planOptimal(problemOf(a, goal, std::nullopt));
  const auto best = bfs.fewestMoves(a, goal, std::nullopt);
  ASSERT_TRUE(best.has_value()) << caseText(a, goal, std::nullopt);
  ASSERT_TRUE(plan.solved) << caseText(a, goal, std::nullopt) << ": " << plan.reason;
  ASSERT_EQ(checkPlan(a, std::nullopt, goal, plan.moves), "") << caseText(a, goal, std::nullopt);
  ASSERT_EQ(static_cast<int>(plan.count()), *best) << caseText(a, goal, std::nullopt);
  ASSERT_EQ(plan.lower_bound, *best) << caseText(a, goal, std::nullopt);
  ASSERT_FALSE(plan.searched) << caseText(a, goal, std::nullopt);
}

// One case with `free` spots: when BFS reaches the goal, optimal does too, legally, with BFS's count; otherwise
// it fails with a reason. The bound never exceeds BFS's count.
void expectOptimalLimited(blocks_ref::ReferenceSolver& bfs, const Arrangement& a, const std::vector<int>& goal,
                          int free, LimitedTally& tally) {
  const Plan plan = planOptimal(problemOf(a, goal, free));
  const auto best = bfs.fewestMoves(a, goal, free);
  ++tally.cases;
  if (!best) {
    ASSERT_FALSE(plan.solved) << caseText(a, goal, free);
    ASSERT_NE(plan.reason.find("cannot be built"), std::string::npos) << plan.reason;
    return;
  }
  ++tally.reachable;
  ASSERT_TRUE(plan.solved) << caseText(a, goal, free) << ": " << plan.reason;
  ASSERT_EQ(checkPlan(a, free, goal, plan.moves), "") << caseText(a, goal, free);
  ASSERT_LE(plan.lower_bound, *best) << caseText(a, goal, free);
  if (*best == plan.lower_bound) ++tally.bound_achievable;
  if (plan.boundMet() && !plan.searched) ++tally.rule_met_bound;
  if (plan.searched) ++tally.searched;
  ASSERT_EQ(static_cast<int>(plan.count()), *best) << caseText(a, goal, free);
  ASSERT_EQ(plan.boundMet(), plan.reason.empty()) << caseText(a, goal, free) << ": " << plan.reason;
}

TEST(OptimalStrategy, EqualsBreadthFirstSearchOnEveryArrangementUpToFiveBlocksWithUnlimitedSpots) {
  blocks_ref::ReferenceSolver bfs;
  int cases = 0;
  for (int n = 1; n <= 5; ++n)
    for (const auto& goal : blocks_ref::allGoals(n))
      for (const auto& a : blocks_ref::allArrangements(n)) {
        expectOptimalUnlimited(bfs, a, goal);
        if (HasFatalFailure()) return;
        ++cases;
      }
  std::cout << "optimal = BFS = lower bound on " << cases << " cases (n = 1..5, unlimited spots)\n";
}

TEST(OptimalStrategy, EqualsBreadthFirstSearchOnRandomSixBlockArrangementsWithUnlimitedSpots) {
  blocks_ref::ReferenceSolver bfs;
  std::mt19937 rng(6);
  const auto goals = blocks_ref::allGoals(6);
  for (int i = 0; i < 30000; ++i) {
    const int stacks = 1 + i % 6;
    const Arrangement a = blocks_ref::randomArrangement(6, stacks, rng);
    expectOptimalUnlimited(bfs, a, goals[std::uniform_int_distribution<std::size_t>(0, goals.size() - 1)(rng)]);
    if (HasFatalFailure()) return;
  }
}

TEST(OptimalStrategy, LegalCompleteAndEqualToBreadthFirstSearchOnEveryArrangementUpToFiveBlocksWithFewSpots) {
  blocks_ref::ReferenceSolver bfs;
  for (int free : {0, 1}) {
    LimitedTally tally;
    for (int n = 1; n <= 5; ++n)
      for (const auto& goal : blocks_ref::allGoals(n))
        for (const auto& a : blocks_ref::allArrangements(n)) {
          expectOptimalLimited(bfs, a, goal, free, tally);
          if (HasFatalFailure()) return;
        }
    tally.print("n = 1..5, " + std::to_string(free) + " free spot(s)");
  }
}

TEST(OptimalStrategy, LegalCompleteAndEqualToBreadthFirstSearchOnRandomSixBlockCasesWithFewSpots) {
  blocks_ref::ReferenceSolver bfs;
  std::mt19937 rng(5);
  for (int n : {6})
    for (int free : {0, 1}) {
      LimitedTally tally;
      const auto goals = blocks_ref::allGoals(n);
      for (int i = 0; i < 6000; ++i) {
        const Arrangement a = blocks_ref::randomArrangement(n, 1 + i % n, rng);
        expectOptimalLimited(bfs, a, goals[std::uniform_int_distribution<std::size_t>(0, goals.size() - 1)(rng)], free,
                             tally);
        if (HasFatalFailure()) return;
      }
      tally.print("random n = " + std::to_string(n) + ", " + std::to_string(free) + " free spot(s)");
    }
}

TEST(OptimalStrategy, RuleAloneFallsBackToTheLeastHarmfulMoveAndSaysSo) {
  // Blocks A=0, B=1, C=2, goal A B C. C covers A; the only other stack is B (needed before C); no free spot.
  // C must go onto B and move again: 5 moves against a bound of 4, and BFS agrees that 5 is the best.
  const Arrangement a{{{0, 2}, {1}}, {}};
  const std::vector<int> goal{0, 1, 2};
  OptimalOptions rule_only;
  rule_only.max_search_expansions = 0;
  const Plan plan = planOptimal(problemOf(a, goal, 0), rule_only);
  ASSERT_TRUE(plan.solved) << plan.reason;
  EXPECT_EQ(checkPlan(a, 0, goal, plan.moves), "");
  EXPECT_EQ(plan.lower_bound, 4);
  EXPECT_EQ(plan.count(), 5u);
  EXPECT_FALSE(plan.boundMet());
  EXPECT_NE(plan.reason.find("needed before it"), std::string::npos) << plan.reason;
  blocks_ref::ReferenceSolver bfs;
  EXPECT_EQ(bfs.fewestMoves(a, goal, 0), 5);
}

TEST(OptimalStrategy, FailsWithAReasonWhenTheGoalCannotBeBuilt) {
  // One stack A B, goal A B, no free spot: B can only go onto the destination, and then A has nowhere to go.
  const Arrangement a{{{0, 1}}, {}};
  blocks_ref::ReferenceSolver bfs;
  ASSERT_FALSE(bfs.fewestMoves(a, {0, 1}, 0).has_value());
  OptimalOptions rule_only;
  rule_only.max_search_expansions = 0;
  const Plan by_rule = planOptimal(problemOf(a, {0, 1}, 0), rule_only);
  EXPECT_FALSE(by_rule.solved);
  EXPECT_NE(by_rule.reason.find("no free table spot"), std::string::npos) << by_rule.reason;
  const Plan searched = planOptimal(problemOf(a, {0, 1}, 0));
  EXPECT_FALSE(searched.solved);
  EXPECT_NE(searched.reason.find("cannot be built"), std::string::npos) << searched.reason;
}

TEST(OptimalStrategy, LeavesTheCorrectBottomOfTheTowerInPlace) {
  // A and B already stand at the destination in goal order; C on D on the table. Goal A B C D: C then D.
  const Arrangement a{{{3, 2}}, {0, 1}};
  const Plan plan = planOptimal(problemOf(a, {0, 1, 2, 3}, std::nullopt));
  ASSERT_TRUE(plan.solved);
  ASSERT_EQ(plan.count(), 2u);
  EXPECT_EQ(plan.moves[0].block, 2);
  EXPECT_EQ(plan.moves[1].block, 3);
  EXPECT_EQ(checkPlan(a, std::nullopt, {0, 1, 2, 3}, plan.moves), "");
}

TEST(OptimalStrategy, PutsABlockAsideOntoTheTightestBlockNeededAfterIt) {
  // Goal 0 1 2 3 4. Block 2 covers 0; stacks [4] and [3] both accept it ([1] does not): best fit is 3.
  const Arrangement a{{{0, 2}, {4}, {3}, {1}}, {}};
  const Plan plan = planOptimal(problemOf(a, {0, 1, 2, 3, 4}, 0));
  ASSERT_TRUE(plan.boundMet()) << plan.reason;
  ASSERT_EQ(plan.moves[0].to.kind, Target::Kind::OntoBlock);
  EXPECT_EQ(plan.moves[0].to.block, 3);
}

TEST(OptimalStrategy, IsDeterministic) {
  const Arrangement a{{{4, 0, 3}, {1, 5, 2}}, {}};
  const std::vector<int> goal{0, 1, 2, 3, 4, 5};
  const Plan p1 = planOptimal(problemOf(a, goal, 0));
  const Plan p2 = planOptimal(problemOf(a, goal, 0));
  ASSERT_EQ(p1.count(), p2.count());
  for (std::size_t i = 0; i < p1.count(); ++i) EXPECT_EQ(describe(p1.moves[i]), describe(p2.moves[i]));
}

// --- The seed's scenes (docs/seed-report.md), from positions through identifyStacks ---

constexpr double kRadius = 0.03;
constexpr double kHeight = 0.06;
const Eigen::Vector2d kDestination(-0.25, 0.62);

Eigen::Vector3d onTable(double x, double y, int level) { return {x, y, kHeight / 2 + level * kHeight}; }

struct Scene {
  std::string name;
  std::vector<std::string> colours;  // block index -> colour
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::string> goal;  // bottom to top
};

std::vector<Scene> seedScenes() {
  // Scene 1: the report's Figure 1 goal, base blue, middle green, top red. Scene 2's goal is not given; the
  // seed's five-block goal without yellow is used. Scene 3: green, yellow, white, red, blue (bottom to top).
  return {
      {"scattered, 3 blocks",
       {"red", "green", "blue"},
       {onTable(0.25, 0.6, 0), onTable(0.15, 0.6, 0), onTable(0.05, 0.6, 0)},
       {"blue", "green", "red"}},
      {"one stack, 4 blocks",
       {"green", "blue", "white", "red"},
       {onTable(0.25, 0.6, 0), onTable(0.25, 0.6, 1), onTable(0.25, 0.6, 2), onTable(0.25, 0.6, 3)},
       {"green", "white", "red", "blue"}},
      {"two stacks, 5 blocks",
       {"green", "blue", "white", "yellow", "red"},
       {onTable(0.25, 0.6, 0), onTable(0.25, 0.6, 1), onTable(0.25, 0.6, 2), onTable(0.15, 0.6, 0),
        onTable(0.15, 0.6, 1)},
       {"green", "yellow", "white", "red", "blue"}},
  };
}

BlocksProblem sceneProblem(const Scene& scene, std::optional<std::size_t> free_spots) {
  const auto stacks = identifyStacks(scene.positions, kRadius);
  std::vector<int> goal;
  for (const auto& c : scene.goal)
    goal.push_back(static_cast<int>(std::find(scene.colours.begin(), scene.colours.end(), c) - scene.colours.begin()));
  return makeBlocksProblemFromStacks(stacks, stackAt(stacks, kDestination, kRadius), goal, free_spots);
}

Arrangement arrangementOf(const BlocksProblem& p) {
  Arrangement a;
  for (const auto& s : p.initial.spots)
    if (!s.empty()) a.table.push_back(s);
  a.destination = p.initial.destination;
  return a;
}

TEST(SeedStrategy, ReachesTheGoalOnTheSeedScenesAndIsComparedWithOptimal) {
  // The seed's counts by hand, reading it as documented. Scene 1: three tower moves. Scene 2 (green, blue, white,
  // red up): red to a new spot, white and blue onto it, green to the tower; blue to the emptied spot, white to the
  // tower; red, blue: 8. Scene 3: white, blue onto the yellow/red stack; green to the tower; blue to the emptied
  // spot, white and red onto it; yellow to the tower; red to the emptied spot; white, red, blue: 11.
  const std::vector<std::size_t> seed_by_hand{3, 8, 11};
  blocks_ref::ReferenceSolver bfs;
  const auto scenes = seedScenes();
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const BlocksProblem p = sceneProblem(scenes[i], std::nullopt);
    const Arrangement a = arrangementOf(p);
    const Plan seed = planSeed(p), optimal = planOptimal(p), table = planTable(p);
    for (const Plan* plan : {&seed, &optimal, &table}) {
      ASSERT_TRUE(plan->solved) << scenes[i].name << " " << plan->strategy << ": " << plan->reason;
      EXPECT_EQ(checkPlan(a, std::nullopt, p.goal, plan->moves), "") << scenes[i].name << " " << plan->strategy;
    }
    EXPECT_EQ(seed.count(), seed_by_hand[i]) << scenes[i].name;
    EXPECT_EQ(static_cast<int>(optimal.count()), *bfs.fewestMoves(a, p.goal, std::nullopt)) << scenes[i].name;
    EXPECT_GE(seed.count(), optimal.count());
    std::cout << "scene \"" << scenes[i].name << "\": seed " << seed.count() << " moves, optimal " << optimal.count()
              << ", table " << table.count() << ", lower bound " << optimal.lower_bound << "\n";
  }
}

TEST(SeedStrategy, SecondSceneNeedsOneFreeSpotForItsTempStack) {
  const BlocksProblem p = sceneProblem(seedScenes()[1], 0);
  const Plan seed = planSeed(p);
  EXPECT_FALSE(seed.solved);
  EXPECT_NE(seed.reason.find("tempStack"), std::string::npos) << seed.reason;
  EXPECT_TRUE(planSeed(sceneProblem(seedScenes()[1], 1)).solved);
}

TEST(SeedStrategy, RefusesScenesOutsideItsAssumptions) {
  // Three stacks, one of them two high.
  const Plan three = planSeed(makeBlocksProblem({{0, 1}, {2}, {3}}, {}, {0, 1, 2, 3}, std::nullopt));
  EXPECT_FALSE(three.solved);
  EXPECT_NE(three.reason.find("3 stacks"), std::string::npos) << three.reason;
  // A block already at the destination.
  const Plan at_destination = planSeed(makeBlocksProblem({{1}}, {0}, {0, 1}, std::nullopt));
  EXPECT_FALSE(at_destination.solved);
  EXPECT_NE(at_destination.reason.find("destination"), std::string::npos) << at_destination.reason;
  // Many single blocks are inside its assumptions.
  EXPECT_TRUE(planSeed(makeBlocksProblem({{2}, {0}, {3}, {1}}, {}, {0, 1, 2, 3}, 0)).solved);
}

TEST(SeedStrategy, ReachesTheGoalOnEveryArrangementWithinItsAssumptionsUpToFiveBlocks) {
  blocks_ref::ReferenceSolver bfs;
  int cases = 0, refused = 0;
  long extra = 0;
  for (int n = 1; n <= 5; ++n)
    for (const auto& goal : blocks_ref::allGoals(n))
      for (const auto& a : blocks_ref::allArrangements(n)) {
        const Plan plan = planSeed(problemOf(a, goal, std::nullopt));
        bool tall = false;
        for (const auto& s : a.table) tall = tall || s.size() > 1;
        const bool inside = a.destination.empty() && (a.table.size() <= 2 || !tall);
        ASSERT_EQ(plan.solved, inside) << caseText(a, goal, std::nullopt) << ": " << plan.reason;
        if (!inside) {
          ++refused;
          continue;
        }
        ASSERT_EQ(checkPlan(a, std::nullopt, goal, plan.moves), "") << caseText(a, goal, std::nullopt);
        const int best = *bfs.fewestMoves(a, goal, std::nullopt);
        ASSERT_GE(static_cast<int>(plan.count()), best);
        extra += static_cast<long>(plan.count()) - best;
        ++cases;
      }
  std::cout << "seed: " << cases << " cases solved (" << extra << " moves more than optimal in total), " << refused
            << " refused\n";
}

// --- The table strategy ---

TEST(TableStrategy, SetsEveryCoveredBlockOnItsOwnSpotThenBuildsTheTower) {
  blocks_ref::ReferenceSolver bfs;
  for (int n = 1; n <= 4; ++n)
    for (const auto& goal : blocks_ref::allGoals(n))
      for (const auto& a : blocks_ref::allArrangements(n)) {
        const Plan plan = planTable(problemOf(a, goal, std::nullopt));
        ASSERT_TRUE(plan.solved) << caseText(a, goal, std::nullopt);
        ASSERT_EQ(checkPlan(a, std::nullopt, goal, plan.moves), "") << caseText(a, goal, std::nullopt);
        // Independent count: the settled bottom stays; bottoms of table stacks move once; all others twice.
        std::size_t settled = 0;
        while (settled < a.destination.size() && a.destination[settled] == goal[settled]) ++settled;
        std::size_t covered = a.destination.size() - settled;
        for (const auto& s : a.table) covered += s.size() - 1;
        ASSERT_EQ(plan.count(), 2 * covered + a.table.size()) << caseText(a, goal, std::nullopt);
        // Every table move comes before every tower move.
        bool building = false;
        for (const auto& m : plan.moves) {
          if (m.to.kind == Target::Kind::Tower) building = true;
          ASSERT_TRUE(m.to.kind == Target::Kind::Tower || (!building && m.to.kind == Target::Kind::Table));
        }
        ASSERT_GE(static_cast<int>(plan.count()), *bfs.fewestMoves(a, goal, std::nullopt));
      }
}

TEST(TableStrategy, FailsWithAReasonWithoutEnoughFreeSpots) {
  const auto p = makeBlocksProblem({{0, 1, 2}}, {}, {2, 1, 0}, 1);  // two blocks to set down, one spot
  const Plan plan = planTable(p);
  EXPECT_FALSE(plan.solved);
  EXPECT_NE(plan.reason.find("only 1 are free"), std::string::npos) << plan.reason;
  EXPECT_TRUE(planTable(makeBlocksProblem({{0, 1, 2}}, {}, {2, 1, 0}, 2)).solved);
}

// --- The report's rule between its approaches ---

std::string describePlan(const Plan& plan) {
  std::string text = plan.solved ? "solved:" : "not solved: " + plan.reason;
  for (const auto& m : plan.moves) text += " " + describe(m);
  return text;
}

TEST(SeedRule, TakesTheFirstApproachExactlyWhenNSquaredIsBelowTheTableCells) {
  EXPECT_EQ(chooseSeedApproach(5, 51, 20).strategy, "seed");  // 25 < 1020: the seed's table in 2 cm cells
  EXPECT_EQ(chooseSeedApproach(4, 4, 4).strategy, "table");   // 16 = 16: not below
  EXPECT_EQ(chooseSeedApproach(3, 5, 2).strategy, "seed");    // 9 < 10
  EXPECT_EQ(chooseSeedApproach(4, 5, 3).strategy, "table");   // 16 >= 15
  const std::string why = chooseSeedApproach(5, 51, 20).why;
  EXPECT_NE(why.find("N^2 = 5^2 = 25 < L x B = 51 x 20 = 1020"), std::string::npos) << why;
  EXPECT_NE(chooseSeedApproach(4, 4, 4).why.find("alternate approach"), std::string::npos);
}

TEST(SeedRule, PlansWhatTheChosenStrategyPlansAndSaysWhichAndWhy) {
  for (const Scene& scene : seedScenes()) {
    BlocksProblem p = sceneProblem(scene, 4);
    const std::size_t n = scene.positions.size();
    for (const auto& [length, breadth] : {std::pair<int, int>{51, 20}, {static_cast<int>(n), 1}}) {
      p.table_length_cells = length;
      p.table_breadth_cells = breadth;
      const Plan rule = planSeedRule(p);
      const bool first = n * n < static_cast<std::size_t>(length * breadth);
      const Plan expected = first ? planSeed(p) : planTable(p);
      EXPECT_EQ(rule.strategy, "seed-rule");
      EXPECT_EQ(describePlan(rule), describePlan(expected)) << scene.name;
      EXPECT_NE(rule.rule.find(first ? "first approach" : "alternate approach"), std::string::npos) << rule.rule;
    }
  }
}

TEST(SeedRule, RefusesAProblemThatDoesNotKnowItsTable) {
  const auto p = sceneProblem(seedScenes()[2], std::nullopt);
  EXPECT_THROW(planSeedRule(p), InputError);
}

// --- Selection by name ---

TEST(Strategies, AreSelectedByName) {
  auto p = sceneProblem(seedScenes()[2], std::nullopt);
  p.table_length_cells = 51;
  p.table_breadth_cells = 20;
  for (const auto& name : strategyNames()) EXPECT_EQ(planMoves(p, name).strategy, name);
  EXPECT_EQ(planMoves(p).strategy, "optimal");
  EXPECT_THROW(planMoves(p, "fastest"), InputError);
}

}  // namespace
}  // namespace puma_blocks
