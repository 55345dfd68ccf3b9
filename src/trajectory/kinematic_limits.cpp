#include "puma_blocks/trajectory/kinematic_limits.h"

#include <cmath>
#include <optional>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "../scenario/yaml_documents.h"
#include "../scenario/yaml_reader.h"

#include "puma_blocks/common/data_paths.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/common/text_file.h"

namespace puma_blocks {
namespace {

using scenario_detail::ReadContext;
using scenario_detail::YamlMap;
using scenario_detail::YamlValue;

JointVector readPositiveJointVector(const YamlMap& m, const std::string& key, const std::string& unit) {
  const std::string expectation = "a list of " + std::to_string(kDof) + " numbers > 0 (" + unit + ")";
  const YamlValue list = m.required(key, expectation);
  if (!list.isList() || list.size() != kDof) list.expected(expectation);
  JointVector out{};
  const std::vector<YamlValue> items = list.items(expectation);
  for (std::size_t i = 0; i < kDof; ++i) {
    out[i] = items[i].number("a number > 0 (" + unit + ")");
    if (out[i] <= 0.0) items[i].expected("a number > 0 (" + unit + ")");
  }
  return out;
}

double readScale(const YamlMap& m, const std::string& key) {
  const std::optional<YamlValue> value = m.optional(key);
  if (!value) return 1.0;
  const double scale = value->number("a number in (0, 1]");
  if (!(scale > 0.0 && scale <= 1.0)) value->expected("a number in (0, 1]");
  return scale;
}

}  // namespace

JointVector KinematicLimits::velocityLimits() const {
  JointVector out{};
  for (std::size_t i = 0; i < kDof; ++i) out[i] = max_velocity[i] * velocity_scale;
  return out;
}

JointVector KinematicLimits::accelerationLimits() const {
  JointVector out{};
  for (std::size_t i = 0; i < kDof; ++i) out[i] = max_acceleration[i] * acceleration_scale;
  return out;
}

void KinematicLimits::validate(const std::string& source) const {
  for (std::size_t i = 0; i < kDof; ++i) {
    const std::string index = "[" + std::to_string(i) + "]";
    if (!(std::isfinite(max_velocity[i]) && max_velocity[i] > 0.0))
      throw InputError(source, "max_velocity" + index, "expected a finite number > 0 (rad/s)");
    if (!(std::isfinite(max_acceleration[i]) && max_acceleration[i] > 0.0))
      throw InputError(source, "max_acceleration" + index, "expected a finite number > 0 (rad/s^2)");
  }
  if (!(velocity_scale > 0.0 && velocity_scale <= 1.0))
    throw InputError(source, "velocity_scale", "expected a number in (0, 1]");
  if (!(acceleration_scale > 0.0 && acceleration_scale <= 1.0))
    throw InputError(source, "acceleration_scale", "expected a number in (0, 1]");
}

KinematicLimits parseKinematicLimits(const std::string& yaml_text, const std::string& source) {
  // The scenario loader's reader: key paths, line and column, suggestions for misspelt keys.
  const YAML::Node root = scenario_detail::loadOneDocument(yaml_text, source, "a YAML map with keys max_velocity, max_acceleration");
  ReadContext context{source, {}};
  const YamlMap m = YamlValue(root, "", root.Mark(), context)
                        .map({"max_velocity", "max_acceleration", "velocity_scale", "acceleration_scale"},
                             "a mapping with keys max_velocity, max_acceleration (and optionally velocity_scale, "
                             "acceleration_scale)");
  KinematicLimits limits;
  limits.max_velocity = readPositiveJointVector(m, "max_velocity", "rad/s");
  limits.max_acceleration = readPositiveJointVector(m, "max_acceleration", "rad/s^2");
  limits.velocity_scale = readScale(m, "velocity_scale");
  limits.acceleration_scale = readScale(m, "acceleration_scale");
  return limits;
}

KinematicLimits loadKinematicLimits(const std::string& path) {
  return parseKinematicLimits(readTextFile(path, "missing or unreadable joint limits file"), path);
}

std::string defaultLimitsPath() { return dataPath("config/puma560_limits.yaml"); }

}  // namespace puma_blocks
