#pragma once
// Reading a whole input file, with the error every loader gives when it cannot, and the check that what was
// read is text.

#include <string>

namespace puma_blocks {

/// \brief The bytes of the file at `path`. \throws InputError naming the file: "cannot be opened (`what`)",
/// e.g. what = "missing or unreadable self-collision matrix".
std::string readTextFile(const std::string& path, const std::string& what);

/// \brief Refuses `text` unless it is UTF-8 text: no NUL or other control byte but tab, newline and return, no
/// broken multi-byte sequence. \throws InputError naming `source` and the first such byte by value, line and
/// column: "not `what`: byte 0xcf at line 3, column 7 (expected UTF-8 text)", what = e.g. "a URDF text file".
/// The parsers need it, not only the user: TinyXML (under urdfdom and our SRDF reader) steps over a multi-byte
/// sequence by its lead byte alone, so a lead byte just before the end makes it read past the buffer.
void requireText(const std::string& text, const std::string& source, const std::string& what);

}  // namespace puma_blocks
