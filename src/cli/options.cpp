#include "options.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <iostream>

namespace puma_blocks::cli {

namespace {

// program_options reads "-1" into an unsigned option as 2^64 - 1 (lexical_cast wraps it), so a negative seed or
// count would run as a huge one: refused here, naming the option.
void refuseNegativeUnsigned(const po::parsed_options& parsed) {
  for (const po::option& o : parsed.options) {
    if (o.unregistered || o.string_key.empty()) continue;
    const po::option_description* d = parsed.description->find_nothrow(o.string_key, false);
    const po::value_semantic* kind = d == nullptr ? nullptr : d->semantic().get();
    if (dynamic_cast<const po::typed_value<std::uint64_t>*>(kind) == nullptr &&
        dynamic_cast<const po::typed_value<std::size_t>*>(kind) == nullptr &&
        dynamic_cast<const po::typed_value<unsigned>*>(kind) == nullptr)
      continue;
    for (const std::string& v : o.value)
      if (v.find('-') != std::string::npos)
        throw UsageError("--" + o.string_key + ": expected a non-negative whole number, got '" + v + "'");
  }
}

}  // namespace

po::variables_map parseArguments(const std::vector<std::string>& args, const po::options_description& options,
                                 const po::positional_options_description& positional) {
  po::variables_map vm;
  try {
    const po::parsed_options parsed = po::command_line_parser(args)
                                          .options(options)
                                          .positional(positional)
                                          .style(po::command_line_style::unix_style ^ po::command_line_style::allow_short)
                                          .run();
    refuseNegativeUnsigned(parsed);
    po::store(parsed, vm);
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

po::typed_value<double>* numberDefaulting(double value) {
  char text[32];
  const auto r = std::to_chars(text, text + sizeof text, value);
  return po::value<double>()->default_value(value, std::string(text, r.ptr));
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
