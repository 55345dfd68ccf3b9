#pragma once
// OMPL geometric planners chosen by name, with parameters set by their OMPL names.

#include <map>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

namespace puma_blocks {

/// \brief Names accepted by makePlanner(), lower case ("rrt", "rrtconnect", "prm", "rrtstar", "bitstar", ...).
std::vector<std::string> plannerNames();

/// \brief The name of plannerNames() that `given` means, else `given` unchanged. Besides those names it takes
/// OMPL's own: the planner classes' getName() in any case ("RRTConnect", "KPIECE1", "SPARStwo", "kBITstar"), as
/// OMPL's benchmark logs and Planner Arena show them, with or without their "geometric_" prefix; "RRT#" too.
std::string canonicalPlannerName(const std::string& given);

/// \brief A new planner of the named kind (any name canonicalPlannerName() takes).
/// \throws InputError (field "planner") listing the valid names.
ompl::base::PlannerPtr makePlanner(const std::string& name, const ompl::base::SpaceInformationPtr& si);

/// \brief Whether the named planner uses its space's default projection (KPIECE, BKPIECE, LBKPIECE, SBL, PDST,
/// ProjEST, STRIDE): the others plan on a space without one (Projection::None), which is cheaper to set up.
bool plannerUsesProjection(const std::string& name);

/// \brief Sets parameters by their OMPL names (see the planner's params()). \throws InputError (field "param")
/// naming an unknown parameter or a rejected value, with the planner's valid parameter names.
void setPlannerParams(ompl::base::Planner& planner, const std::map<std::string, std::string>& params);

/// \brief Checks a planner name and its parameters before any work is done: the planner is made on a 6-D unit
/// joint space (its parameters do not depend on the bounds) and `params` set on it.
/// \throws InputError as makePlanner() and setPlannerParams() do.
void validatePlanner(const std::string& name, const std::map<std::string, std::string>& params);

}  // namespace puma_blocks
