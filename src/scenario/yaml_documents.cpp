#include "yaml_documents.h"

#include <sstream>

#include <yaml-cpp/yaml.h>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "puma_blocks/common/input_error.h"
#include "puma_blocks/common/text_file.h"
#include "yaml_reader.h"

namespace puma_blocks::scenario_detail {
namespace {

// Notes only whether a document's root is empty; the content is read later by YAML::Load.
class RootRecorder : public YAML::EventHandler {
 public:
  bool rootIsNull() const { return root_is_null_; }
  const YAML::Mark& rootMark() const { return root_mark_; }

  void OnDocumentStart(const YAML::Mark&) override {
    depth_ = 0;
    root_seen_ = false;
    root_is_null_ = false;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { leaf(mark, true); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { leaf(mark, false); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override {
    leaf(mark, false);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    open(mark);
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark);
  }
  void OnMapEnd() override { --depth_; }

 private:
  void leaf(const YAML::Mark& mark, bool is_null) {
    if (depth_ == 0 && !root_seen_) {
      root_seen_ = true;
      root_is_null_ = is_null;
      root_mark_ = mark;
    }
  }
  void open(const YAML::Mark& mark) {
    leaf(mark, false);
    ++depth_;
  }

  int depth_ = 0;
  bool root_seen_ = false;
  bool root_is_null_ = false;
  YAML::Mark root_mark_;
};

}  // namespace

YamlDocumentScan scanYamlDocuments(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  RootRecorder recorder;
  YamlDocumentScan scan;
  while (parser.HandleNextDocument(recorder)) {
    ++scan.documents;
    if (!recorder.rootIsNull()) continue;
    scan.ends_empty = true;
    scan.empty_mark = recorder.rootMark();
    break;  // an empty document may not have consumed anything: going on could loop forever
  }
  return scan;
}

namespace {

/// A document without a value where text stands that the parser could not place (a stray ',' or ']') is a
/// syntax error; yaml-cpp 0.7 reports it as an empty document instead.
void rejectStrayIndicator(const std::string& text, const std::string& source, const YAML::Mark& mark) {
  const std::size_t at = mark.pos >= 0 ? static_cast<std::size_t>(mark.pos) : text.size();
  const char c = at < text.size() ? text[at] : '\0';
  if (c != ',' && c != ']' && c != '}' && c != ':' && c != '?') return;
  const std::string where = describeMark(mark);
  throw InputError(source, "", std::string("not valid YAML: unexpected '") + c + "' where a value belongs" +
                                   (where.empty() ? "" : " (" + where + ")"));
}

}  // namespace

YAML::Node loadOneDocument(const std::string& yaml, const std::string& source, const std::string& expected) {
  requireText(yaml, source, "a YAML text file");
  try {
    const YamlDocumentScan scan = scanYamlDocuments(yaml);
    if (scan.ends_empty) rejectStrayIndicator(yaml, source, scan.empty_mark);
    if (scan.documents == 0 || (scan.documents == 1 && scan.ends_empty))
      throw InputError(source, "", "the file is empty; expected " + expected);
    if (scan.documents > 1)
      throw InputError(source, "", "holds " + std::to_string(scan.documents) +
                                       " YAML documents (separated by '---'); expected exactly one");
    return YAML::Load(yaml);  // one document, so Load reads all of it
  } catch (const YAML::Exception& e) {
    const std::string at = describeMark(e.mark);
    throw InputError(source, "", "not valid YAML: " + e.msg + (at.empty() ? "" : " (" + at + ")"));
  }
}

}  // namespace puma_blocks::scenario_detail
