#include "puma_blocks/io/atomic_file.h"

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "puma_blocks/common/input_error.h"

namespace puma_blocks {

namespace fs = std::filesystem;

namespace {

bool writeAll(int fd, std::string_view content) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

template <typename Pieces>
void writePiecesAtomically(const std::string& path, const Pieces& pieces) {
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string tmpl = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) throw InputError(path, "", std::string("cannot be written: ") + std::strerror(errno));
  bool ok = true;
  for (std::string_view piece : pieces) ok = ok && writeAll(fd, piece);
  ok = ok && ::fsync(fd) == 0;
  const int saved = errno;
  ::close(fd);
  if (!ok || ::rename(tmpl.c_str(), path.c_str()) != 0) {
    const int err = ok ? errno : saved;
    ::unlink(tmpl.c_str());
    throw InputError(path, "", std::string("cannot be written: ") + std::strerror(err));
  }
  ::chmod(path.c_str(), 0644);
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& content) {
  writePiecesAtomically(path, std::array<std::string_view, 1>{content});
}

void writeFileAtomically(const std::string& path, const std::vector<std::string>& pieces) {
  writePiecesAtomically(path, pieces);
}

void ensureWritableDirectory(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir, "", "cannot be created as an output folder: " + ec.message());
  if (!fs::is_directory(dir)) throw InputError(dir, "", "is not a folder");
  if (::access(dir.c_str(), W_OK) != 0) throw InputError(dir, "", "is not writable");
}

}  // namespace puma_blocks
