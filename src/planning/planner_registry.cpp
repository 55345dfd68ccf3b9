#include "puma_blocks/planning/planner_registry.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <map>
#include <set>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rlrt/RLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyLBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include "puma_blocks/common/input_error.h"
#include "puma_blocks/planning/arm_validity_checker.h"
#include "puma_blocks/planning/joint_nearest_neighbors.h"
#include "puma_blocks/planning/ompl_logging.h"

namespace og = ompl::geometric;
namespace ob = ompl::base;

namespace puma_blocks {

namespace {

using Factory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

template <typename P>
Factory make() {
  return [](const ob::SpaceInformationPtr& si) { return std::make_shared<P>(si); };
}

// OMPL's RRTConnect with its two trees in JointNearestNeighbors rather than GNAT, on the arm's joint space: the
// same planner and the same nearest motions, found by a flat scan (a tenth of a plan's time went to GNAT's
// queries through std::function and the virtual distance). On any other space it keeps OMPL's default.
class FlatRRTConnect : public og::RRTConnect {
 public:
  using og::RRTConnect::RRTConnect;

  void setup() override {
    const ob::StateSpacePtr& space = si_->getStateSpace();
    if (!tStart_ && space->getType() == ob::STATE_SPACE_REAL_VECTOR && space->getDimension() == kDof) {
      tStart_ = std::make_shared<JointNearestNeighbors<Motion*>>();
      tGoal_ = std::make_shared<JointNearestNeighbors<Motion*>>();
      // OMPL's GNAT trees each drew a seed from OMPL's global sequence for their pivots. The flat trees draw
      // the same two, so that the generators made after the planner (the path simplifier's) get the seeds they
      // had: a seed plans, simplifies and times what it did with GNAT.
      for (int tree = 0; tree < 2; ++tree) ompl::RNG{};
    }
    og::RRTConnect::setup();
  }

  // Each new state of the goal tree is checked only to check the motion from it next; with the arm's own checkers
  // the motion validator checks it in that motion's sphere batch instead (ArmValidityChecker::Deferral). The start
  // and goal are then checked here first, as OMPL would check them: the deferral answers true for them too.
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    const auto* validity = dynamic_cast<const ArmValidityChecker*>(si_->getStateValidityChecker().get());
    if (validity == nullptr || !endpointsValid(*validity)) return og::RRTConnect::solve(ptc);
    const ArmValidityChecker::Deferral deferral(*validity);
    return og::RRTConnect::solve(ptc);
  }

 private:
  // Every start state and the goal state valid (a goal of another kind: false, no deferral).
  bool endpointsValid(const ArmValidityChecker& validity) const {
    if (!pdef_ || pdef_->getStartStateCount() == 0) return false;
    for (unsigned int i = 0; i < pdef_->getStartStateCount(); ++i)
      if (!validity.validNow(pdef_->getStartState(i))) return false;
    const auto* goal = dynamic_cast<const ob::GoalState*>(pdef_->getGoal().get());
    return goal != nullptr && validity.validNow(goal->getState());
  }
};

// BIT* is k-nearest by default, and its setup() renames a k-nearest "BITstar" to "kBITstar" with a warning on
// every run; naming it so from the start gives the same planner without the noise.
Factory makeBitStar() {
  return [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::BITstar>(si, "kBITstar"); };
}

const std::map<std::string, Factory>& factories() {
  static const std::map<std::string, Factory> table = {
      {"abitstar", make<og::ABITstar>()},   {"aitstar", make<og::AITstar>()},
      {"bfmt", make<og::BFMT>()},           {"biest", make<og::BiEST>()},
      {"birlrt", make<og::BiRLRT>()},       {"bitrrt", make<og::BiTRRT>()},
      {"bitstar", makeBitStar()},         {"bkpiece", make<og::BKPIECE1>()},
      {"est", make<og::EST>()},             {"fmt", make<og::FMT>()},
      {"informedrrtstar", make<og::InformedRRTstar>()},
      {"kpiece", make<og::KPIECE1>()},      {"lazyprm", make<og::LazyPRM>()},
      {"lazyprmstar", make<og::LazyPRMstar>()},
      {"lazyrrt", make<og::LazyRRT>()},
      {"lbkpiece", make<og::LBKPIECE1>()},  {"lbtrrt", make<og::LBTRRT>()},
      {"pdst", make<og::PDST>()},           {"prm", make<og::PRM>()},
      {"prmstar", make<og::PRMstar>()},     {"projest", make<og::ProjEST>()},
      {"rlrt", make<og::RLRT>()},           {"rrt", make<og::RRT>()},
      {"rrtconnect", make<FlatRRTConnect>()},
      {"rrtsharp", make<og::RRTsharp>()},   {"rrtstar", make<og::RRTstar>()},
      {"rrtxstatic", make<og::RRTXstatic>()},
      {"sbl", make<og::SBL>()},             {"sorrtstar", make<og::SORRTstar>()},
      {"spars", make<og::SPARS>()},         {"spars2", make<og::SPARStwo>()},
      {"sst", make<og::SST>()},             {"stride", make<og::STRIDE>()},
      {"trrt", make<og::TRRT>()},
  };
  return table;
}

// OMPL planners left out, and why: naming one is an error that says so, not a crash.
const std::map<std::string, std::string>& withheld() {
  static const std::map<std::string, std::string> table = {
      {"lazylbtrrt",
       "OMPL 1.5.2's LazyLBTRRT aborts the process on this arm's queries (assertion `v != source_->getId()` in "
       "LPAstarOnGraph::removeEdge, every seed tried), so it is not offered; lbtrrt is the non-lazy version"}};
  return table;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

bool plannerUsesProjection(const std::string& name) {
  // Those whose setup() asks SelfConfig::configureProjectionEvaluator for the default projection
  // (PlannerRegistry.ThePlannersThatUseTheProjectionAreThoseListed holds the list to what each does).
  static const std::set<std::string> users = {"bkpiece", "kpiece", "lbkpiece", "pdst", "projest", "sbl", "stride"};
  return users.count(canonicalPlannerName(name)) > 0;
}

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : factories()) names.push_back(name);
  return names;
}

std::string canonicalPlannerName(const std::string& given) {
  // OMPL's names for the planners whose keys here are not their lower-case class names.
  static const std::map<std::string, std::string> ompl_names = {
      {"bkpiece1", "bkpiece"}, {"kpiece1", "kpiece"}, {"lbkpiece1", "lbkpiece"},
      {"sparstwo", "spars2"},  {"kbitstar", "bitstar"}, {"rrt#", "rrtsharp"}};
  static const std::string prefix = "geometric_";
  std::string key = given;
  std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (key.compare(0, prefix.size(), prefix) == 0) key.erase(0, prefix.size());
  if (const auto alias = ompl_names.find(key); alias != ompl_names.end()) key = alias->second;
  return factories().count(key) > 0 || withheld().count(key) > 0 ? key : given;
}

ob::PlannerPtr makePlanner(const std::string& given, const ob::SpaceInformationPtr& si) {
  configureOmplLogging();
  const std::string name = canonicalPlannerName(given);
  const auto it = factories().find(name);
  if (const auto w = withheld().find(name); w != withheld().end())
    throw InputError("", "planner", "planner '" + name + "' is not available: " + w->second);
  if (it == factories().end())
    throw InputError("", "planner", "unknown planner '" + name + "'; expected one of: " + joinNames(plannerNames()));
  return it->second(si);
}

void setPlannerParams(ob::Planner& planner, const std::map<std::string, std::string>& params) {
  for (const auto& [key, value] : params) {
    if (!planner.params().hasParam(key)) {
      std::vector<std::string> valid;
      planner.params().getParamNames(valid);
      throw InputError("", "param " + key,
                       "planner '" + planner.getName() + "' has no parameter '" + key + "'; valid: " + joinNames(valid));
    }
    if (!planner.params().setParam(key, value)) {
      const auto& p = planner.params().getParams().at(key);
      throw InputError("", "param " + key,
                       "value '" + value + "' rejected by planner '" + planner.getName() + "'" +
                           (p->getRangeSuggestion().empty() ? "" : " (suggested range " + p->getRangeSuggestion() + ")"));
    }
  }
}

void validatePlanner(const std::string& name, const std::map<std::string, std::string>& params) {
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(6);
  space->setBounds(-1.0, 1.0);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  setPlannerParams(*makePlanner(name, si), params);
}

}  // namespace puma_blocks
