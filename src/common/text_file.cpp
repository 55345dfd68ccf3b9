#include "puma_blocks/common/text_file.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "puma_blocks/common/input_error.h"

namespace puma_blocks {

std::string readTextFile(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot be opened (" + what + ")");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "cannot be read (" + what + ")");
  return text.str();
}

void requireText(const std::string& text, const std::string& source, const std::string& what) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t length = 1;
    bool ok;
    if (c < 0x80) {
      ok = c >= 0x20 ? c != 0x7f : (c == '\t' || c == '\n' || c == '\r');
    } else {
      length = c >= 0xf0 && c < 0xf5 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 && c < 0xe0 ? 2 : 0;
      ok = length != 0 && c < 0xf5 && i + length <= text.size();
      for (std::size_t k = 1; ok && k < length; ++k) ok = (static_cast<unsigned char>(text[i + k]) & 0xc0) == 0x80;
    }
    if (!ok) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", c);
      throw InputError(source, "", "not " + what + ": byte " + hex + " at line " +
                                       std::to_string(line) + ", column " + std::to_string(column) +
                                       (c == 0 ? " (binary data?)" : " (expected UTF-8 text)"));
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += length;
  }
}

}  // namespace puma_blocks
