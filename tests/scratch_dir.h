#pragma once
// A test's own directory for the files it writes, removed with them when the test is done.

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

#include <gtest/gtest.h>

namespace puma_blocks::testing_support {

/// `<gtest's temp dir>/puma_blocks_<tag>_<pid>`, emptied when made and removed with everything in it when the
/// object goes, so that a run of the suite leaves nothing behind. The pid keeps the test processes ctest runs side
/// by side out of each other's files. A function-local static one lives until the test process exits.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag)
      : path_(std::filesystem::path(::testing::TempDir()) /
              ("puma_blocks_" + tag + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;  // a destructor must not throw; a leftover is harmless
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  /// `name` in it with nothing there (what an earlier test of the process left is removed); made a folder when
  /// `folder`, else left for the test to make.
  std::filesystem::path fresh(const std::string& name, bool folder) const {
    const std::filesystem::path p = path_ / name;
    std::filesystem::remove_all(p);
    if (folder) std::filesystem::create_directories(p);
    return p;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace puma_blocks::testing_support
