#pragma once
// The animated 3D view of a scene and its solution: one self-contained HTML file (three.js, the page's
// script and all data inlined; it opens from disk with no network).
//
// The page is assembled from the data directory at run time: viewer/index.html (template), viewer/app.js
// (the page's script) and three.js from viewer/node_modules/three (installed by `npm ci` in viewer/, which
// scripts/setup runs). The arm is drawn from the model's link tree and visual geometry; the page computes
// the forward kinematics itself from that tree, so what it shows is what the planner checked.

#include <string>

#include <Eigen/Core>

#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/scenario/scenario.h"

namespace puma_blocks {

/// \brief The colour a block is drawn in, RGB in [0, 1], from its name.
///
/// Known colour names (red, green, blue, white, yellow, orange, purple, black, grey/gray, pink, cyan,
/// magenta, brown), case-insensitive, ignoring trailing digits and a trailing '_' or '-' ("red2",
/// "Blue_3"). Any other name gets a colour from a fixed palette chosen by a hash of the name, so the same
/// name always gets the same colour. Thread safe.
Eigen::Vector3d blockColour(const std::string& name);

/// \brief Whether the page checks the solution text it is given.
enum class SolutionCheck {
  Check,    ///< parse it and check it against the schema, the robot and the scenario (a document from a file)
  Trusted,  ///< take it as it is: the text solutionJson() has just made for this robot and scenario
};

/// \brief The page for a solution, as one HTML document.
///
/// \param model the arm (its link tree, joint names and visual geometry are exported into the page).
/// \param scenario the scene the solution was planned in (table, obstacles, blocks at their start
///        positions; the arm is placed at Scenario::basePose()).
/// \param solution_json the solver's solution document (see docs: status, moves, events, final,
///        trajectory with joint_names and points {t, q}; "failure" for a failed one). Times in s, joint
///        values in rad, positions in m in the world frame.
/// \param solution_source names the solution in error messages (e.g. its file path).
/// \param check SolutionCheck::Trusted skips parsing a document known to be good (15 ms on seed-5's 1.3 MB).
///        The page embeds the solution's text as it is, either way.
/// \returns the HTML text.
/// \throws InputError naming `solution_source` and the key path when the solution is not valid JSON or
///         does not fit the schema, the robot or the scenario (joint names, block names, attach/detach
///         order); InputError naming the missing file when the page's assets (viewer/ or three.js under
///         viewer/node_modules) are not installed.
/// Thread safe (reads files, touches no shared state).
std::string renderViewerHtml(const RobotModel& model, const Scenario& scenario, const std::string& solution_json,
                             const std::string& solution_source = "solution",
                             SolutionCheck check = SolutionCheck::Check);

/// \brief Renders the page (as renderViewerHtml) and writes it to `out_path` atomically.
///
/// The page is rendered first, then written to a new temporary file in the same folder and renamed over
/// `out_path`, so a failure never leaves a half-written or partial file behind (nor a temporary one).
/// \throws InputError as renderViewerHtml, or naming `out_path` when it cannot be written.
void writeViewerHtml(const RobotModel& model, const Scenario& scenario, const std::string& solution_json,
                     const std::string& out_path, const std::string& solution_source = "solution",
                     SolutionCheck check = SolutionCheck::Check);

}  // namespace puma_blocks
