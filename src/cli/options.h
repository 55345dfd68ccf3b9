#pragma once
// Shared argument handling for the commands: boost::program_options with long options only, so that
// negative numbers ("-1.5") read as values, and errors that say what was expected.

#include <stdexcept>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "puma_blocks/common/types.h"

namespace puma_blocks::cli {

namespace po = boost::program_options;

/// A bad command line: the dispatcher prints it with the command's usage and exits 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses `args` against `options` and `positional`; throws UsageError with program_options' message.
po::variables_map parseArguments(const std::vector<std::string>& args, const po::options_description& options,
                                 const po::positional_options_description& positional);

/// Reads exactly six joint values from a variable holding std::vector<double>; degrees converted when `deg`.
JointVector jointVectorFrom(const po::variables_map& vm, const std::string& key, bool deg);

/// The --threads value (0: one a core, see defaultThreads()); throws UsageError outside 0 to 64.
unsigned threadsFrom(const po::variables_map& vm);

/// A double option with a default, shown in --help as its shortest exact decimal ("0.005", where
/// program_options' own text would be "0.0050000000000000001").
po::typed_value<double>* numberDefaulting(double value);

/// Prints "Usage: puma-blocks NAME SYNOPSIS" and the option table.
void printCommandHelp(std::ostream& out, const std::string& name, const std::string& synopsis,
                      const std::string& description, const po::options_description& options);

}  // namespace puma_blocks::cli
