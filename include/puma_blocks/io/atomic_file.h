#pragma once
// Outputs are written whole or not at all: into a temporary file beside the target, then renamed over it.

#include <string>
#include <vector>

namespace puma_blocks {

/// \brief Writes `content` to `path` atomically (temporary file in the same folder, fsync'd, then rename(2)).
/// \throws InputError naming the path when the folder is missing or not writable; no partial file remains.
void writeFileAtomically(const std::string& path, const std::string& content);

/// \brief The same for a text made of `pieces`, written in order (a large text built in parts on threads needs
/// no copy into one string).
void writeFileAtomically(const std::string& path, const std::vector<std::string>& pieces);

/// \brief Creates `dir` (and parents) if needed and checks that it is a writable folder. \throws InputError.
void ensureWritableDirectory(const std::string& dir);

}  // namespace puma_blocks
