#include "puma_blocks/io/viewer_html.h"

#include <cctype>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

#include "puma_blocks/common/data_paths.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/common/text_file.h"
#include "puma_blocks/io/atomic_file.h"
#include "script_json.h"
#include "viewer_scene.h"
#include "viewer_solution.h"

namespace puma_blocks {

namespace {

const char* const kInstallHint = "the viewer's three.js is not installed: run scripts/setup (it runs 'npm ci' in viewer/)";

std::string readFile(const std::string& path, const std::string& why_missing) { return readTextFile(path, why_missing); }

std::string pinnedThreeVersion(const std::string& package_json_path) {
  const std::string text = readFile(package_json_path, "missing from the data directory");
  try {
    return nlohmann::json::parse(text).at("dependencies").at("three").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(package_json_path, "dependencies.three", std::string("expected the pinned version: ") + e.what());
  }
}

// three.js as the page loads it: its ES modules as text, imported from blob URLs by the page (a page
// opened from disk can import nothing else, and inline modules cannot import one another). The object's
// text is made here, not dumped by nlohmann: escaping its 2 MB took 11 ms of seed-5's 45 ms of --html.
std::string threeModulesJson() {
  const std::string three_dir = dataPath("viewer/node_modules/three");
  const std::string pinned = pinnedThreeVersion(dataPath("viewer/package.json"));
  const std::string installed_package = three_dir + "/package.json";
  std::string installed;
  try {
    installed = nlohmann::json::parse(readFile(installed_package, kInstallHint)).at("version").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(installed_package, "version", std::string("unreadable: ") + e.what());
  }
  if (installed != pinned)
    throw InputError(installed_package, "version",
                     "is " + installed + " but viewer/package.json pins " + pinned + ": run 'npm ci' in viewer/");
  const std::pair<const char*, std::string> members[] = {
      {"OrbitControls.js", three_dir + "/examples/jsm/controls/OrbitControls.js"},
      {"three.core.js", three_dir + "/build/three.core.js"},
      {"three.module.js", three_dir + "/build/three.module.js"}};
  std::string out = "{";
  for (const auto& [name, path] : members) {
    viewer::appendScriptJsonString(out, name);
    out += ':';
    viewer::appendScriptJsonString(out, readFile(path, kInstallHint));
    out += ',';
  }
  out += "\"version\":";
  viewer::appendScriptJsonString(out, installed);
  out += '}';
  return out;
}

// JSON inside <script type="application/json">, where no "</script>" or "<!--" may end or disturb it.
std::string jsonForScript(const nlohmann::json& value) {
  return viewer::scriptJsonText(value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string appScript() {
  const std::string path = dataPath("viewer/app.js");
  std::string text = readFile(path, "missing from the data directory");
  const std::string lower = lowercase(text);
  if (lower.find("</script") != std::string::npos || lower.find("<!--") != std::string::npos)
    throw InputError(path, "", "must not contain '</script' or '<!--' (it is inlined into a <script> element)");
  return text;
}

std::string escapeHtml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Replaces each @@KEY@@ of the template with its value; inserted text is not scanned again.
std::string fillTemplate(const std::string& text, const std::string& source,
                         const std::map<std::string, std::string>& values) {
  std::string out;
  std::size_t size = text.size();
  for (const auto& [key, value] : values) size += value.size();
  out.reserve(size);  // the page is megabytes: no copies as it grows
  std::map<std::string, int> used;
  std::size_t pos = 0;
  while (true) {
    const std::size_t open = text.find("@@", pos);
    if (open == std::string::npos) break;
    const std::size_t close = text.find("@@", open + 2);
    if (close == std::string::npos) throw InputError(source, "", "has an unterminated @@ placeholder");
    const std::string key = text.substr(open + 2, close - open - 2);
    const auto it = values.find(key);
    if (it == values.end()) throw InputError(source, "", "has an unknown placeholder @@" + key + "@@");
    out.append(text, pos, open - pos);
    out += it->second;
    ++used[key];
    pos = close + 2;
  }
  out.append(text, pos, std::string::npos);
  for (const auto& [key, value] : values)
    if (used[key] == 0) throw InputError(source, "", "lacks the placeholder @@" + key + "@@");
  return out;
}

}  // namespace

std::string renderViewerHtml(const RobotModel& model, const Scenario& scenario, const std::string& solution_json,
                             const std::string& solution_source, SolutionCheck check) {
  if (check == SolutionCheck::Check) viewer::checkedSolution(solution_json, solution_source, model, scenario);
  // The solution goes in as its own text (valid JSON, checked or made by solutionJson): parsing it into the
  // data object and dumping it again took 20 ms of seed-5's 45 ms of --html. A byte order mark, which the
  // parser skips, would stop the page's JSON.parse.
  std::string_view solution = solution_json;
  if (solution.substr(0, 3) == "\xEF\xBB\xBF") solution.remove_prefix(3);
  // The members in the order nlohmann's object (a std::map) dumped them.
  const std::string data = "{\"format\":\"puma-blocks-viewer/1\",\"robot\":" +
                           jsonForScript(viewer::robotJson(model, scenario.basePose())) +
                           ",\"scene\":" + jsonForScript(viewer::sceneJson(scenario)) +
                           ",\"solution\":" + viewer::scriptJsonText(solution) + "}";
  const std::string template_path = dataPath("viewer/index.html");
  const std::string page = readFile(template_path, "missing from the data directory");
  const std::string title = scenario.name.empty() ? std::string("puma-blocks") : scenario.name + " - puma-blocks";
  return fillTemplate(page, template_path,
                      {{"TITLE", escapeHtml(title)},
                       {"THREE_MODULES_JSON", threeModulesJson()},
                       {"DATA_JSON", data},
                       {"APP_JS", appScript()}});
}

void writeViewerHtml(const RobotModel& model, const Scenario& scenario, const std::string& solution_json,
                     const std::string& out_path, const std::string& solution_source, SolutionCheck check) {
  writeFileAtomically(out_path, renderViewerHtml(model, scenario, solution_json, solution_source, check));
}

}  // namespace puma_blocks
