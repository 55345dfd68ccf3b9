#pragma once
// Reading a whole input file, with the error every loader gives when it cannot.

#include <string>

namespace puma_blocks {

/// \brief The bytes of the file at `path`. \throws InputError naming the file: "cannot be opened (`what`)",
/// e.g. what = "missing or unreadable self-collision matrix".
std::string readTextFile(const std::string& path, const std::string& what);

}  // namespace puma_blocks
