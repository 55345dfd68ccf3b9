#include "puma_blocks/common/text_file.h"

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

}  // namespace puma_blocks
