// The viewer's JSON for <script> elements (src/io/script_json.h), against an independent computation:
// nlohmann::json's own dump (ensure_ascii off, bad UTF-8 replaced) with every '<' then written \u003c.

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../src/io/script_json.h"
#include "puma_blocks/common/data_paths.h"

namespace puma_blocks {
namespace {

std::string reference(const std::string& text) {
  const std::string dumped =
      nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  for (char c : dumped) out += c == '<' ? std::string("\\u003c") : std::string(1, c);
  return out;
}

std::string escaped(const std::string& text) {
  std::string out = "prefix:";  // appended to, not overwritten
  viewer::appendScriptJsonString(out, text);
  return out.substr(7);
}

TEST(ScriptJson, EveryByteAloneAndInsideLongerTextAsNlohmannDumpsIt) {
  for (int c = 0; c < 256; ++c) {
    const std::string one(1, static_cast<char>(c));
    EXPECT_EQ(escaped(one), reference(one)) << "byte " << c;
    // At every offset within and across the 16-byte blocks the scan takes at once.
    for (std::size_t at : {0, 5, 15, 16, 17, 31, 40}) {
      std::string text(41, 'a');
      text[at] = static_cast<char>(c);
      EXPECT_EQ(escaped(text), reference(text)) << "byte " << c << " at " << at;
    }
  }
}

TEST(ScriptJson, RandomTextWithUtf8AndBrokenSequences) {
  // Pieces: plain script, the escaped characters, well-formed 2/3/4-byte UTF-8, and malformed sequences
  // (a lone continuation byte, an overlong form, a surrogate, a truncated sequence, above U+10FFFF).
  const std::string pieces[] = {"var x = a;", "<", "</script>", "\"", "\\", "\n", "\t", std::string(1, '\0'),
                                "\x1f", "\x7f", "\xC3\xA9", "\xE2\x82\xAC", "\xF0\x9F\x98\x80", "\x80",
                                "\xC0\xAF", "\xED\xA0\x80", "\xE2\x82", "\xF4\x90\x80\x80", "\xF5\x80\x80\x80"};
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, std::size(pieces) - 1), count(0, 60);
  for (int trial = 0; trial < 2000; ++trial) {
    std::string text;
    const std::size_t n = count(rng);
    // Mostly well-formed text (the fast path); one trial in four may carry a malformed piece.
    const std::size_t limit = trial % 4 == 0 ? std::size(pieces) : 14;
    for (std::size_t k = 0; k < n; ++k) text += pieces[pick(rng) % limit];
    ASSERT_EQ(escaped(text), reference(text)) << "trial " << trial;
  }
}

TEST(ScriptJson, ThreeJsAsBefore) {
  const std::string path = dataPath("viewer/node_modules/three/build/three.core.js");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "three.js is not installed (run scripts/setup)";
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_EQ(escaped(text.str()), reference(text.str()));
}

TEST(ScriptJson, DocumentTextKeepsItsValueAndLosesEveryLessThan) {
  const nlohmann::json doc = {{"name", "a<b </script><!-- x"}, {"list", {1, 2.5, "<"}}, {"plain", "text"}};
  const std::string text = viewer::scriptJsonText(doc.dump());
  EXPECT_EQ(text.find('<'), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(text), doc);
  EXPECT_EQ(viewer::scriptJsonText("{\"a\":1}"), "{\"a\":1}");
}

}  // namespace
}  // namespace puma_blocks
