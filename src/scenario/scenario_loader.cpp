// Reading scenario files: YAML text -> Scenario, with every key and type checked, then validateScenario().

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "puma_blocks/common/data_paths.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/common/text_file.h"
#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/scenario/scenario.h"
#include "scenario_validation.h"
#include "yaml_documents.h"
#include "yaml_reader.h"

namespace puma_blocks {

namespace {

namespace fs = std::filesystem;
using scenario_detail::ReadContext;
using scenario_detail::YamlMap;
using scenario_detail::YamlValue;

// A scenario is a page of text; anything much larger is not one (and would only waste memory).
constexpr std::uintmax_t kMaxFileBytes = 16u * 1024u * 1024u;
constexpr double kDegree = 3.14159265358979323846 / 180.0;

const std::string kPoint3 = "a list of 3 finite numbers [x, y, z] (metres)";
const std::string kSize3 = "a list of 3 finite numbers [x, y, z] (edge lengths, metres)";
const std::string kTopKeysText = "name, robot, table, obstacles, blocks, goal, queries, planning";

Eigen::Vector3d vector3(const YamlValue& v, const std::string& expectation) {
  const std::vector<double> n = v.numbers(3, expectation);
  return {n[0], n[1], n[2]};
}

JointVector jointVector(const YamlValue& v, bool degrees) {
  const std::vector<double> n =
      v.numbers(kDof, degrees ? "a list of 6 finite joint angles (degrees)" : "a list of 6 finite joint angles (radians)");
  JointVector q{};
  for (std::size_t i = 0; i < kDof; ++i) q[i] = degrees ? n[i] * kDegree : n[i];
  return q;
}

/// A configuration given in radians under `key` or in degrees under `key_deg` (at most one of them).
std::optional<JointVector> configuration(const YamlMap& m, const std::string& key) {
  const std::string key_deg = key + "_deg";
  m.exclusive(key, key_deg, "'" + key + "' in radians or '" + key_deg + "' in degrees");
  if (auto v = m.optional(key)) return jointVector(*v, false);
  if (auto v = m.optional(key_deg)) return jointVector(*v, true);
  return std::nullopt;
}

std::string resolveUrdf(const YamlValue& v, const std::string& base_dir) {
  const std::string given = v.text("a path to the robot's URDF file");
  std::vector<fs::path> candidates;
  if (fs::path(given).is_absolute()) {
    candidates.emplace_back(given);
  } else {
    candidates.push_back(base_dir.empty() ? fs::path(given) : fs::path(base_dir) / given);
    candidates.emplace_back(dataPath(given));
  }
  std::string looked;
  for (const fs::path& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) return c.lexically_normal().string();
    looked += (looked.empty() ? "" : ", ") + c.lexically_normal().string();
  }
  v.fail("URDF file '" + given + "' not found (looked for " + looked + ")");
}

void readRobot(const YamlValue& v, const std::string& base_dir, Scenario& s) {
  const YamlMap m = v.map({"urdf", "base", "yaw_deg", "start", "start_deg"}, "a map with keys urdf, base, yaw_deg, start");
  if (auto u = m.optional("urdf")) s.urdf = resolveUrdf(*u, base_dir);
  if (auto b = m.optional("base")) s.base = vector3(*b, kPoint3);
  if (auto y = m.optional("yaw_deg")) s.base_yaw = y->number("a finite angle (degrees)") * kDegree;
  s.start = configuration(m, "start");
}

Box readBox(const YamlValue& v) {
  const YamlMap m = v.map({"center", "size"}, "a map {center: [x, y, z], size: [x, y, z]}");
  return Box{vector3(m.required("center", kPoint3), kPoint3), vector3(m.required("size", kSize3), kSize3)};
}

Obstacle readObstacle(const YamlValue& v) {
  const YamlMap m = v.map({"name", "box", "cylinder"}, "a map {name: ..., box: {...}} or {name: ..., cylinder: {...}}");
  Obstacle o;
  o.name = m.required("name", "the obstacle's name").text("a name (text)");
  m.exclusive("box", "cylinder", "an obstacle has one shape");
  if (auto b = m.optional("box")) {
    const Box box = readBox(*b);
    o.shape = Obstacle::Shape::Box;
    o.center = box.center;
    o.size = box.size;
  } else if (auto c = m.optional("cylinder")) {
    const YamlMap cm = c->map({"center", "radius", "height"}, "a map {center: [x, y, z], radius: r, height: h}");
    o.shape = Obstacle::Shape::Cylinder;
    o.center = vector3(cm.required("center", kPoint3), kPoint3);
    o.radius = cm.required("radius", "the radius (metres)").number("a finite number (metres)");
    o.height = cm.required("height", "the height (metres)").number("a finite number (metres)");
  } else {
    m.self().failAt(m.self().path(), "missing its shape; expected 'box: {center, size}' or "
                    "'cylinder: {center, radius, height}'", "");
  }
  return o;
}

void readBlocks(const YamlValue& v, Scenario& s) {
  const YamlMap m = v.map({"radius", "height", "items"}, "a map with keys radius, height, items");
  s.block_radius = m.required("radius", "the block radius (metres)").number("a finite number (metres)");
  s.block_height = m.required("height", "the block height (metres)").number("a finite number (metres)");
  const YamlValue items = m.required("items", "a list of blocks {name: ..., position: [x, y, z]}");
  // Refuse an oversized list before reading it item by item.
  if (items.isList() && items.size() > kMaxScenarioBlocks)
    items.fail("has " + std::to_string(items.size()) + " blocks; at most " + std::to_string(kMaxScenarioBlocks) +
               " are accepted (the task plans a pick and place per block and checks every pair of blocks; a table "
               "holds a few dozen)");
  for (const YamlValue& item : items.items("a list of blocks {name: ..., position: [x, y, z]}")) {
    const YamlMap im = item.map({"name", "position"}, "a map {name: ..., position: [x, y, z]}");
    Block b;
    b.name = im.required("name", "the block's name").text("a name (text)");
    b.position = vector3(im.required("position", "the block's centre " + kPoint3), kPoint3);
    s.blocks.push_back(b);
  }
}

Goal readGoal(const YamlValue& v) {
  const YamlMap m = v.map({"tower", "at"}, "a map {tower: [names, bottom to top], at: [x, y]}");
  Goal g;
  for (const YamlValue& n : m.required("tower", "the block names, bottom to top").items("a list of block names"))
    g.tower.push_back(n.text("a block name"));
  const std::vector<double> at =
      m.required("at", "the tower's position [x, y] on the table").numbers(2, "a list of 2 finite numbers [x, y] (metres)");
  g.at = Eigen::Vector2d(at[0], at[1]);
  return g;
}

Query readQuery(const YamlValue& v) {
  const YamlMap m = v.map({"name", "from", "from_deg", "to", "to_deg"}, "a map {name: ..., from: [6 rad], to: [6 rad]}");
  Query q;
  q.name = m.required("name", "the query's name").text("a name (text)");
  const auto from = configuration(m, "from");
  const auto to = configuration(m, "to");
  if (!from) m.required("from", "the start configuration (6 radians; or from_deg in degrees)");
  if (!to) m.required("to", "the goal configuration (6 radians; or to_deg in degrees)");
  q.from = *from;
  q.to = *to;
  return q;
}

PlanningSettings readPlanning(const YamlValue& v) {
  const YamlMap m = v.map({"planner", "time_limit", "seed", "params"}, "a map with keys planner, time_limit, seed, params");
  PlanningSettings p;
  if (auto x = m.optional("planner")) p.planner = x->text("a planner name (text)");
  if (auto x = m.optional("time_limit")) p.time_limit = x->number("a finite number of seconds");
  if (auto x = m.optional("seed")) p.seed = x->unsignedInteger("a non-negative integer seed");
  if (auto x = m.optional("params")) {
    if (!x->isNull()) {
      const YamlMap params = x->anyKeys("a map of planner parameter names to values");
      for (const auto& [key, value] : params.entries()) p.params[key] = value.text("a parameter value (a number or text)");
    }
  }
  return p;
}

void readScenario(const YamlValue& root, const std::string& base_dir, Scenario& s) {
  const YamlMap m = root.map({"name", "robot", "table", "obstacles", "blocks", "goal", "queries", "planning"},
                             "a map with keys " + kTopKeysText);
  s.name = m.required("name", "the scenario's name").text("a name (text)");
  s.urdf = defaultUrdfPath();
  if (auto r = m.optional("robot")) readRobot(*r, base_dir, s);
  s.table = readBox(m.required("table", "the table as {center: [x, y, z], size: [x, y, z]}"));
  if (auto o = m.optional("obstacles")) {
    if (o->isList() && o->size() > kMaxScenarioObstacles)
      o->fail("has " + std::to_string(o->size()) + " obstacles; at most " + std::to_string(kMaxScenarioObstacles) +
              " are accepted");
    for (const YamlValue& item : o->items("a list of obstacles", true)) s.obstacles.push_back(readObstacle(item));
  }
  readBlocks(m.required("blocks", "a map with keys radius, height, items"), s);
  if (auto g = m.optional("goal")) s.goal = readGoal(*g);
  if (auto q = m.optional("queries"))
    for (const YamlValue& item : q->items("a list of queries", true)) s.queries.push_back(readQuery(item));
  if (auto p = m.optional("planning")) s.planning = readPlanning(*p);
}

std::string locate(const ReadContext& context, std::string field) {
  // Fall back to the nearest enclosing key path that was read ("blocks.items[3].position" -> "blocks.items[3]").
  while (!field.empty()) {
    const auto it = context.marks.find(field);
    if (it != context.marks.end()) return scenario_detail::describeMark(it->second);
    const std::size_t cut = field.find_last_of(".[");
    field = cut == std::string::npos ? std::string() : field.substr(0, cut);
  }
  return "";
}

}  // namespace

Scenario parseScenario(const std::string& yaml, const std::string& source, const std::string& base_dir) {
  const YAML::Node root = scenario_detail::loadOneDocument(yaml, source, "a YAML map with keys " + kTopKeysText);

  ReadContext context{source, {}};
  Scenario s;
  s.file = source;
  try {
    readScenario(YamlValue(root, "", root.Mark(), context), base_dir, s);
  } catch (const YAML::Exception& e) {
    // The reader checks types before converting, so this is a yaml-cpp surprise; still report it as bad input.
    const std::string at = scenario_detail::describeMark(e.mark);
    throw InputError(source, "", "unreadable YAML: " + e.msg + (at.empty() ? "" : " (" + at + ")"));
  }
  scenario_detail::validateScenario(s, [&context](const std::string& field) { return locate(context, field); });
  return s;
}

Scenario loadScenario(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(path, "", "cannot open the scenario file: no such file");
  if (fs::is_directory(st)) throw InputError(path, "", "is a directory; expected a scenario file (.yaml)");
  const std::uintmax_t bytes = fs::file_size(path, ec);
  if (!ec && bytes > kMaxFileBytes)
    throw InputError(path, "", "is " + std::to_string(bytes) + " bytes; a scenario file is at most " +
                                   std::to_string(kMaxFileBytes) + " bytes");
  const std::string text = readTextFile(path, "unreadable scenario file");
  const fs::path folder = fs::path(path).parent_path();
  return parseScenario(text, path, folder.empty() ? "." : folder.string());
}

}  // namespace puma_blocks
