// puma-blocks view: the animated 3D page of a solution (one self-contained HTML file).

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "command.h"
#include "options.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/common/text_file.h"
#include "puma_blocks/io/viewer_html.h"
#include "puma_blocks/scenario/scenario.h"

namespace puma_blocks::cli {

namespace {

namespace fs = std::filesystem;

std::string readSolution(const std::string& path) { return readTextFile(path, "no such solution file, or not readable"); }

// A path the solution names: relative ones are taken from the solution file's folder.
std::string pathFromSolution(const nlohmann::json& doc, const std::string& key, const std::string& solution_path) {
  if (!doc.contains(key) || !doc[key].is_string() || doc[key].get<std::string>().empty()) return "";
  const fs::path p = doc[key].get<std::string>();
  return p.is_absolute() ? p.string() : (fs::path(solution_path).parent_path() / p).lexically_normal().string();
}

// The options are long-only (see options.h); "-o" is accepted as the usual short name of --output.
std::vector<std::string> withShortOutput(std::vector<std::string> args) {
  for (std::string& a : args)
    if (a == "-o") a = "--output";
  return args;
}

}  // namespace

int runView(const std::vector<std::string>& args) {
  po::options_description options("Options");
  options.add_options()
      ("help", "show this help")
      ("output", po::value<std::string>(), "the HTML file to write (-o or --output)")
      ("scenario", po::value<std::string>(), "scenario file (default: the solution's scenario_file)")
      ("urdf", po::value<std::string>(), "robot URDF (default: the solution's urdf, else the scenario's)")
      ("solution", po::value<std::string>(), "solution.json written by 'puma-blocks solve'");
  po::positional_options_description positional;
  positional.add("solution", 1);
  const po::variables_map vm = parseArguments(withShortOutput(args), options, positional);
  if (vm.count("help")) {
    printCommandHelp(std::cout, "view", "SOLUTION.json -o FILE.html [--scenario FILE] [--urdf FILE]",
                     "Writes an animated 3D view of the solution: one HTML file that opens from disk with no\n"
                     "network (three.js inlined). Open it in a browser; FILE.html#t=end opens at the end.",
                     options);
    return kExitOk;
  }
  if (!vm.count("solution")) throw UsageError("missing the solution file (SOLUTION.json)");
  if (!vm.count("output")) throw UsageError("missing -o FILE.html (the page to write)");
  const std::string solution_path = vm["solution"].as<std::string>();
  const std::string out = vm["output"].as<std::string>();

  const std::string text = readSolution(solution_path);
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(solution_path, "", std::string("is not valid JSON (view reads the solution.json that solve --out "
                                                    "writes): ") + e.what());
  }
  if (!doc.is_object()) throw InputError(solution_path, "", "expected a JSON object (a solution document)");
  const std::string scenario_path =
      vm.count("scenario") ? vm["scenario"].as<std::string>() : pathFromSolution(doc, "scenario_file", solution_path);
  if (scenario_path.empty())
    throw InputError(solution_path, "scenario_file", "is missing or empty: give the scenario with --scenario FILE");
  const Scenario scenario = loadScenario(scenario_path);
  if (doc.contains("scenario") && doc["scenario"].is_string() && doc["scenario"] != scenario.name)
    throw InputError(solution_path, "scenario",
                     "is '" + doc["scenario"].get<std::string>() + "', but " + scenario_path + " holds scenario '" +
                         scenario.name + "'");
  std::string urdf = vm.count("urdf") ? vm["urdf"].as<std::string>() : pathFromSolution(doc, "urdf", solution_path);
  if (urdf.empty()) urdf = scenario.urdf;
  const RobotModel model = RobotModel::fromUrdfFile(urdf);

  writeViewerHtml(model, scenario, text, out, solution_path);
  std::cout << "wrote " << out << " (" << fs::file_size(out) / 1024 << " KiB)\n";
  return kExitOk;
}

}  // namespace puma_blocks::cli
