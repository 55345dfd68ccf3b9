#pragma once
// docs/output-formats.md as the tests read it: the key paths a section's tables document, and the key paths a JSON
// document holds, so that a test can hold the two to each other both ways.

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "test_scenario_support.h"

namespace puma_blocks::test {

/// Every key path in `json`: "a.b" for a field b of object a, "a[]" for the elements of array a (all of them, so
/// that a key only some elements have counts); arrays of numbers or strings are leaves.
inline void collectKeys(const nlohmann::json& json, const std::string& path, std::set<std::string>& keys) {
  if (json.is_object()) {
    for (const auto& [key, value] : json.items()) {
      const std::string child = path.empty() ? key : path + "." + key;
      keys.insert(child);
      collectKeys(value, child, keys);
    }
  } else if (json.is_array()) {
    for (const nlohmann::json& element : json)
      if (element.is_object()) collectKeys(element, path + "[]", keys);
  }
}

/// The reference's text.
inline std::string outputReference() {
  std::ifstream in(sourceDir() + "/docs/output-formats.md", std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The keys documented under the heading `heading` (a whole line, "## ..." or "### ..."), down to the next heading
/// of its level or above: the first cell of its tables' rows, written as code.
inline std::set<std::string> documentedKeys(const std::string& markdown, const std::string& heading) {
  const std::size_t level = heading.find_first_not_of('#');
  const std::regex row(R"(^\| `([a-z_0-9.\[\]]+)` \|)");
  std::set<std::string> keys;
  bool inside = false;
  std::istringstream lines(markdown);
  std::smatch match;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind('#', 0) == 0) {
      const std::size_t hashes = line.find_first_not_of('#');
      if (inside && hashes <= level) break;
      if (line == heading) inside = true;
      continue;
    }
    if (inside && std::regex_search(line, match, row)) keys.insert(match[1]);
  }
  return keys;
}

/// The keys of `a` missing from `b`, listed for a failure message ("" when none).
inline std::string missingFrom(const std::set<std::string>& a, const std::set<std::string>& b) {
  std::string text;
  for (const std::string& k : a)
    if (!b.count(k)) text += " " + k;
  return text;
}

}  // namespace puma_blocks::test
