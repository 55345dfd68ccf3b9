#pragma once
// Runs the built puma-blocks binary (PUMA_BLOCKS_CLI) for end-to-end tests: exit code, stdout, stderr.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace puma_blocks::testing_support {

struct CliRun {
  int code = -1;
  std::string out, err;
};

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `puma-blocks ARGS` from the source tree (so relative scenario paths resolve): stdout through a pipe, stderr
/// through a temporary file, one per process and call (ctest runs a file's test cases as parallel processes).
inline CliRun runCli(const std::string& args, const std::string& tag = "cli") {
  static int calls = 0;
  const std::string err_path = std::string(::testing::TempDir()) + "/puma_blocks_" + tag + "_" +
                               std::to_string(::getpid()) + "_" + std::to_string(++calls) + "_stderr.txt";
  const std::string command = std::string("cd '") + PUMA_BLOCKS_SOURCE_DIR + "' && '" + PUMA_BLOCKS_CLI + "' " + args +
                              " 2>'" + err_path + "'";
  CliRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.out.append(buffer, n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = readFile(err_path);
  std::remove(err_path.c_str());
  return r;
}

/// The result of runCliWithin: `finished` is false when the hang guard had to kill the program.
struct BoundedCliRun {
  CliRun run;
  bool finished = false;
  bool signalled = false;  ///< ended by a signal (a crash), not by exit()
  double seconds = 0.0;    ///< wall time until it ended or was killed
};

/// Runs `puma-blocks ARGS...` from the source tree like runCli, but as a hang guard: the program is killed
/// (SIGKILL) once `bound` has passed. The bound is a guard against hangs, not a speed measurement.
inline BoundedCliRun runCliWithin(const std::vector<std::string>& args, std::chrono::milliseconds bound,
                                  const std::string& tag) {
  // The pid keeps test processes that ctest runs side by side from sharing these files.
  const std::string base = std::string(::testing::TempDir()) + "/puma_blocks_" + tag + "_" + std::to_string(getpid());
  const std::string out_path = base + "_stdout.txt", err_path = base + "_stderr.txt";
  std::vector<std::string> argv_text{PUMA_BLOCKS_CLI};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);

  BoundedCliRun r;
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) return r;
  if (pid == 0) {
    const int out = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0 || ::chdir(PUMA_BLOCKS_SOURCE_DIR) != 0) _exit(126);
    ::dup2(out, 1);
    ::dup2(err, 2);
    ::execv(PUMA_BLOCKS_CLI, argv.data());
    _exit(127);
  }
  int status = 0;
  const auto deadline = t0 + bound;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      r.finished = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (!r.finished) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.signalled = WIFSIGNALED(status);
  r.run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.run.out = readFile(out_path);
  r.run.err = readFile(err_path);
  std::remove(out_path.c_str());
  std::remove(err_path.c_str());
  return r;
}

}  // namespace puma_blocks::testing_support
