// The program starts the same from any working directory: the dynamic loader must not look for its libraries
// there. (A build tree's RUNPATH padded with ':' for CMake's install-time edit holds an empty entry, which the
// loader reads as the current directory: the program then failed to start beside a file named libfcl.so.0.7.)

#include <cstdio>
#include <fstream>
#include <string>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include "scratch_dir.h"

namespace puma_blocks {
namespace {

using testing_support::ScratchDir;

TEST(CliStart, LibrariesInTheWorkingDirectoryAreNotLoaded) {
  const ScratchDir dir("cli_start");
  for (const char* name :
       {"libfcl.so.0.7", "libompl.so.16", "libc.so.6", "libstdc++.so.6", "libpuma_blocks_core.so.0.1"}) {
    std::ofstream bogus(dir / name);
    bogus << "not a shared library\n";
  }
  for (const std::string args : {"--help", "poses"}) {
    const std::string command =
        "cd '" + dir.path().string() + "' && '" + PUMA_BLOCKS_CLI + "' " + args + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string out;
    char buffer[4096];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
    const int status = pclose(pipe);
    ASSERT_TRUE(WIFEXITED(status)) << args;
    EXPECT_EQ(WEXITSTATUS(status), 0) << args << ":\n" << out;
    EXPECT_EQ(out.find("error while loading shared libraries"), std::string::npos) << out;
  }
}

}  // namespace
}  // namespace puma_blocks
