// puma-blocks: the thin command-line layer over the core library.

#include <csignal>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "command.h"
#include "options.h"
#include "puma_blocks/common/cancellation.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/common/process_heap.h"

namespace {

using puma_blocks::cli::Command;

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"poses", "print the arm's forward kinematics at its named poses (qz, qr, qs, qn)", puma_blocks::cli::runPoses},
      {"fk", "forward kinematics: the 4x4 pose of the flange or tool for a joint vector", puma_blocks::cli::runFk},
      {"ik", "inverse kinematics: every joint configuration (branch by branch) for a flange or tool pose",
       puma_blocks::cli::runIk},
      {"check", "collision check of one configuration in a scenario: valid or not, pairs, clearance",
       puma_blocks::cli::runCheck},
      {"self-collision-matrix", "derive the link pairs never checked for self-collision (sampling)",
       puma_blocks::cli::runSelfCollisionMatrix},
      {"solve", "build the scenario's goal tower: moves, planned motions, timed trajectory, report",
       puma_blocks::cli::runSolve},
      {"plan", "plan one collision-free motion on a scenario's scene with any OMPL planner", puma_blocks::cli::runPlan},
      {"view", "write an animated 3D view of a solution as one self-contained HTML file", puma_blocks::cli::runView},
      {"bench", "benchmark OMPL planners on a scenario's transfer motions (OMPL's benchmark log)",
       puma_blocks::cli::runBench},
  };
  return table;
}

void printUsage(std::ostream& out) {
  out << "Usage: puma-blocks <command> [options]\n"
         "Plans pick-and-place motions for a Puma 560 stacking blocks (OMPL + FCL).\n\nCommands:\n";
  for (const Command& c : commands()) {
    const std::size_t width = std::string(c.name).size();
    out << "  " << c.name << std::string(width < 10 ? 10 - width : 2, ' ') << c.summary << "\n";
  }
  out << "\nRun 'puma-blocks <command> --help' for a command's options.\n";
}

// Ctrl-C asks the running command to stop (planners end at their next check; commands write nothing partial).
// SA_RESETHAND: a second Ctrl-C gets the default action and kills the process at once.
void installInterruptHandler() {
  struct sigaction action {};
  action.sa_handler = [](int) { puma_blocks::requestCancel(); };
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    printUsage(std::cerr);
    return puma_blocks::cli::kExitBadInput;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    printUsage(std::cout);
    return puma_blocks::cli::kExitOk;
  }
  installInterruptHandler();
  puma_blocks::reserveHugePageHeap(std::size_t{32} << 20);
  for (const Command& c : commands()) {
    if (name != c.name) continue;
    try {
      return c.run(std::vector<std::string>(argv + 2, argv + argc));
    } catch (const puma_blocks::cli::UsageError& e) {
      std::cerr << "puma-blocks " << name << ": " << e.what() << "\n(see 'puma-blocks " << name << " --help')\n";
      return puma_blocks::cli::kExitBadInput;
    } catch (const puma_blocks::InputError& e) {
      std::cerr << "puma-blocks " << name << ": error: " << e.what() << "\n";
      return puma_blocks::cli::kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << "puma-blocks " << name << ": internal error: " << e.what() << "\n";
      return 3;
    }
  }
  std::cerr << "puma-blocks: unknown command '" << name << "'\n\n";
  printUsage(std::cerr);
  return puma_blocks::cli::kExitBadInput;
}
