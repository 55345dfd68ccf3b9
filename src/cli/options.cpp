#include "options.h"

#include <cmath>
#include <iostream>

namespace puma_blocks::cli {

po::variables_map parseArguments(const std::vector<std::string>& args, const po::options_description& options,
                                 const po::positional_options_description& positional) {
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args)
                  .options(options)
                  .positional(positional)
                  .style(po::command_line_style::unix_style ^ po::command_line_style::allow_short)
                  .run(),
              vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(e.what());
  }
  return vm;
}

JointVector jointVectorFrom(const po::variables_map& vm, const std::string& key, bool deg) {
  if (!vm.count(key)) throw UsageError("missing joint values for '" + key + "': expected six numbers Q1..Q6");
  const auto& values = vm[key].as<std::vector<double>>();
  if (values.size() != kDof)
    throw UsageError("'" + key + "' takes six joint values Q1..Q6, got " + std::to_string(values.size()));
  JointVector q{};
  for (std::size_t j = 0; j < kDof; ++j) {
    if (!std::isfinite(values[j])) throw UsageError("'" + key + "': joint " + std::to_string(j + 1) + " is not finite");
    q[j] = deg ? values[j] * M_PI / 180.0 : values[j];
  }
  return q;
}

unsigned threadsFrom(const po::variables_map& vm) {
  const long threads = vm["threads"].as<long>();
  if (threads < 0 || threads > 64)
    throw UsageError("--threads: expected a whole number from 0 to 64, got " + std::to_string(threads));
  return static_cast<unsigned>(threads);
}

void printCommandHelp(std::ostream& out, const std::string& name, const std::string& synopsis,
                      const std::string& description, const po::options_description& options) {
  out << "Usage: puma-blocks " << name << " " << synopsis << "\n" << description << "\n\n" << options << "\n";
}

}  // namespace puma_blocks::cli
