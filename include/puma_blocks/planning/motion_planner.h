#pragma once
// Planning one joint-space motion with any OMPL geometric planner, on one scene.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/common/types.h"
#include "puma_blocks/scenario/scenario.h"

namespace puma_blocks {

/// \brief How a planner's states are checked.
enum class StateChecker {
  Fcl,  ///< the exact CollisionChecker (FCL's narrow phase), motions by conservative advancement
  /// Motions checked with the sphere model (SphereChecker, a batch of SIMD lanes at a time, ArmMotionValidator:
  /// probes, then stretches proven free by the model grown over them): a state or stretch the spheres call free
  /// is free, a state they call colliding is confirmed by the exact checker, so the answers, and with them the
  /// paths, are the same as Fcl's. Single states are checked as with Fcl.
  Spheres
};

/// \brief "fcl" or "spheres".
const char* toString(StateChecker checker);
/// \brief The checker named "fcl" or "spheres". \throws InputError for another name.
StateChecker stateCheckerNamed(const std::string& name);

/// \brief Settings for one motion. Plain struct with defaults.
struct PlanOptions {
  std::string planner = "rrtconnect";          ///< a name from plannerNames()
  std::map<std::string, std::string> params;   ///< OMPL parameter name -> value
  double time_limit = 5.0;                     ///< seconds of planning (simplification not included)
  bool simplify = true;                        ///< shortcut and smooth the path (OMPL PathSimplifier)
  bool interpolate = true;                     ///< fill PlanResult::dense (callers that need only the waypoints skip it)
  double max_step = 0.005;                     ///< metres any point may move between two checked states
  std::uint64_t seed = 1;                      ///< the run is a function of this seed
  /// Planner runs, each simplified, the path of least `path_cost` kept (>= 1). The first is seeded with `seed`,
  /// the k-th with deriveSeed(seed, k); each has the whole time_limit. With `direct_first` a free straight motion
  /// ends the search before any run. A run that fails leaves the others to solve. More attempts: better paths,
  /// longer planning.
  int attempts = 1;
  /// With a single attempt whose path came from the planner (`direct_first` and `via_points` found none), this
  /// many attempts in all, that first one among them, compared by `path_cost` as `attempts` are. A planner's path
  /// wanders, and where the straight motion and the via points fail a transfer is slowest; 1: none.
  int fallback_attempts = 1;
  /// What the attempts are compared by, lower is better (the first attempt wins ties); empty: the joint-space
  /// length (pathLength). Called on the simplified waypoints, start and goal included, from any thread (see
  /// attempt_threads): it must be safe to call concurrently.
  std::function<double(const std::vector<JointVector>&)> path_cost;
  /// Threads the attempts run on, side by side (parallelFor; 0: one a core); the path kept, and the counts, are the
  /// same with any number.
  unsigned attempt_threads = 1;
  /// Try the straight joint-space motion first (checked like any edge); when it is free it is the path.
  bool direct_first = false;
  /// Partial shortcuts (one joint at a time, partial_shortcut.h) tried after OMPL's simplification, then
  /// simplified again; 0: none.
  int partial_shortcuts = 0;
  /// When the straight motion is blocked, first look for a path through one via point (via_point_search.h),
  /// drawing this many candidates per spread; used instead of the planner when found. 0: straight to the planner.
  int via_points = 0;
  StateChecker checker = StateChecker::Fcl;  ///< how the planner's states are checked
  /// Threads the via-point search may use (ViaPointOptions::threads; 0: one a core). The path is the same with
  /// any number.
  unsigned threads = 1;
};

/// \brief The one place a scenario's planner settings (planner, parameters, time limit per motion, seed) become
/// PlanOptions; every other field at its default. Command-line options are applied over the result.
PlanOptions planOptionsOf(const PlanningSettings& settings);

/// \brief Outcome of planning one motion. A failure is a value, not an exception.
struct PlanResult {
  enum class Status { Exact, Approximate, Failed, InvalidStart, InvalidGoal };
  Status status = Status::Failed;
  std::string message;                 ///< why it failed (empty when exact)
  double planning_time = 0.0;          ///< s, the planner's solve()
  double simplify_time = 0.0;          ///< s
  double path_length = 0.0;            ///< joint-space length (rad) of `waypoints`
  double solution_difference = 0.0;    ///< approximate solutions: distance left to the goal (rad)
  std::vector<JointVector> waypoints;  ///< the (simplified) path, start and goal included
  std::vector<JointVector> dense;      ///< waypoints interpolated at the checking resolution (PlanOptions::interpolate)
  std::uint64_t validity_checks = 0;
  std::uint64_t motion_checks = 0;
  std::uint64_t displacement_queries = 0;  ///< conservative-advancement bounds the motion checks computed
  bool direct = false;                 ///< the straight motion was free: no planner ran
  /// How the path was found: the straight motion, a via point (PlanOptions::via_points), or the planner.
  enum class Method { Direct, ViaPoint, Planner };
  Method method = Method::Planner;  ///< how `waypoints` was found
  int attempts = 0;                    ///< planner runs made (PlanOptions::attempts or fallback_attempts; 1 when the straight motion was free, fewer when interrupted)

  bool solved() const { return status == Status::Exact; }
};

/// \brief "exact", "approximate", "failed", "invalid-start", "invalid-goal".
const char* toString(PlanResult::Status status);

/// \brief Plans a collision-free motion from `from` to `to` on `checker`'s scene.
///
/// Start and goal are checked first (joint limits and collisions; reported as InvalidStart / InvalidGoal).
/// The same inputs and seed give the same path, bit for bit. Thread safe: concurrent calls on different or the
/// same checker are independent. \throws InputError for an unknown planner or parameter only.
PlanResult planMotion(std::shared_ptr<const CollisionChecker> checker, const JointVector& from, const JointVector& to,
                      const PlanOptions& options);

/// \brief Whether a straight joint-space motion is collision-free at `max_step` resolution (no planner).
bool straightMotionValid(const CollisionChecker& checker, const JointVector& from, const JointVector& to,
                         double max_step);

/// \brief Joint-space length of a polyline (sum of Euclidean segment lengths, rad).
double pathLength(const std::vector<JointVector>& path);

}  // namespace puma_blocks
