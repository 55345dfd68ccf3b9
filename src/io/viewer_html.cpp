#include "puma_blocks/io/viewer_html.h"

#include <cctype>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "puma_blocks/common/data_paths.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/common/text_file.h"
#include "puma_blocks/io/atomic_file.h"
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
// opened from disk can import nothing else, and inline modules cannot import one another).
nlohmann::json threeModules() {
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
  return {{"version", installed},
          {"three.core.js", readFile(three_dir + "/build/three.core.js", kInstallHint)},
          {"three.module.js", readFile(three_dir + "/build/three.module.js", kInstallHint)},
          {"OrbitControls.js", readFile(three_dir + "/examples/jsm/controls/OrbitControls.js", kInstallHint)}};
}

// JSON inside <script type="application/json">: '<' can only occur inside JSON strings, where \u003c
// means the same, so no "</script>" or "<!--" can end or disturb the element early.
std::string jsonForScript(const nlohmann::json& value) {
  const std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size() + text.size() / 50);
  for (char c : text) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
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
                             const std::string& solution_source) {
  const nlohmann::json solution = viewer::checkedSolution(solution_json, solution_source, model, scenario);
  const nlohmann::json data = {{"format", "puma-blocks-viewer/1"},
                               {"robot", viewer::robotJson(model, scenario.basePose())},
                               {"scene", viewer::sceneJson(scenario)},
                               {"solution", solution}};
  const std::string template_path = dataPath("viewer/index.html");
  const std::string page = readFile(template_path, "missing from the data directory");
  const std::string title = scenario.name.empty() ? std::string("puma-blocks") : scenario.name + " - puma-blocks";
  return fillTemplate(page, template_path,
                      {{"TITLE", escapeHtml(title)},
                       {"THREE_MODULES_JSON", jsonForScript(threeModules())},
                       {"DATA_JSON", jsonForScript(data)},
                       {"APP_JS", appScript()}});
}

void writeViewerHtml(const RobotModel& model, const Scenario& scenario, const std::string& solution_json,
                     const std::string& out_path, const std::string& solution_source) {
  writeFileAtomically(out_path, renderViewerHtml(model, scenario, solution_json, solution_source));
}

}  // namespace puma_blocks
