#pragma once
// What the report says of each motion of a move: its kind, where its path came from, and how it went.

#include <string>

namespace puma_blocks {

/// \brief The motions of a pick and place, in order, and the return home. Written as toString() gives them.
enum class MotionKind { TransferToPick, Descend, Lift, TransferToPlace, Lower, Retreat, Home };

/// \brief "transfer-to-pick", "descend", "lift", "transfer-to-place", "lower", "retreat" or "home".
const char* toString(MotionKind kind);

/// \brief Descend, lift, lower and retreat: the straight tool lines by a grasp or release.
bool isToolLine(MotionKind kind);

/// \brief Descend and lower: the tool lines that end at the grasp or the release (where the arm rests).
bool endsAtGrasp(MotionKind kind);

/// \brief Where a motion's path came from: a straight tool line (inverse kinematics along it), or for a
/// transfer the straight joint motion, via points, or the planner (PlanResult::Method).
enum class MotionMethod { ToolLine, Direct, ViaPoint, Planner };

/// \brief "tool-line", "direct", "via-point" or "planner".
const char* toString(MotionMethod method);

/// \brief One motion of a move.
struct MotionRecord {
  MotionKind kind = MotionKind::TransferToPick;  ///< which motion of the move (or the return home)
  MotionMethod method = MotionMethod::ToolLine;  ///< where its path came from
  std::string planner;   ///< the OMPL planner the transfer was planned with (empty for tool lines)
  std::string status;    ///< exact / failed / ... (PlanResult status), "valid" for tool lines
  double planning_time_s = 0.0;  ///< s: the search (straight line, via points or planner), the shortening, the polish
  double path_length = 0.0;  ///< rad, joint space, of the planned path (the polyline, before blending)
  double polish_time_s = 0.0;   ///< s: transfers with TaskOptions::polish, what the polish took (in planning_time_s)
  double polish_saved_s = 0.0;  ///< s: what the polish took off the transfer's span, as polishForTime timed it
  int polish_timings = 0;       ///< candidate paths the polish timed
  /// Transfers: the runs whose paths were compared (PlanResult::attempts: 1, or TaskOptions::plan.attempts, or
  /// TaskOptions::fallback_attempts where the planner made the path); 0 for tool lines.
  int planner_runs = 0;
  double t_start = 0.0, t_end = 0.0;  ///< s, in the timed trajectory (blend arcs shared with a neighbour included)
  double joint_length = 0.0;     ///< rad, joint space, of what is executed (blends included; shared arcs split)
  double tool_length = 0.0;      ///< m, of the tool point, of what is executed
  double min_clearance = 0.0;    ///< m, sampled along what is executed (allowed contacts left out)
  std::string message;
};

}  // namespace puma_blocks
