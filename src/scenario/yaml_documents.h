#pragma once
// Loading one YAML document safely: counting the documents of a text without YAML::LoadAll. Shared by the
// loaders of the scenario and of the joint limits (private to the library).
//
// yaml-cpp 0.7's LoadAll never returns on some malformed inputs (a lone ',' among them, found by our fuzzer;
// upstream jbeder/yaml-cpp#1040, fixed after 0.7 by jbeder/yaml-cpp#1319): its parser reports an empty document
// without consuming the offending token, so LoadAll appends null documents until memory runs out. This scan
// stops at the first empty document, as the upstream fix does, so every input ends.

#include <cstddef>
#include <string>

#include <yaml-cpp/mark.h>
#include <yaml-cpp/node/node.h>

namespace puma_blocks::scenario_detail {

struct YamlDocumentScan {
  std::size_t documents = 0;  ///< documents seen, counting the empty one the scan stopped at
  bool ends_empty = false;    ///< the last document seen has no value ("---" alone, "~", or text the parser
                              ///< could not place, such as a stray ',')
  YAML::Mark empty_mark;      ///< where that empty document's value was expected
};

/// Parses \p text event by event. Throws YAML::Exception on syntax errors, as YAML::Load does.
YamlDocumentScan scanYamlDocuments(const std::string& text);

/// \brief The one document of \p yaml, parsed: text only (no control bytes, valid UTF-8), exactly one document
/// (empty: "the file is empty; expected <expected>"), no stray flow indicator. \throws InputError naming
/// \p source, with the line and column.
YAML::Node loadOneDocument(const std::string& yaml, const std::string& source, const std::string& expected);

}  // namespace puma_blocks::scenario_detail
