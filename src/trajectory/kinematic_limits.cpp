#include "puma_blocks/trajectory/kinematic_limits.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "puma_blocks/common/data_paths.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/common/text_file.h"

namespace puma_blocks {
namespace {

std::string where(const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return "";
  return " (line " + std::to_string(m.line + 1) + ")";
}

double readNumber(const YAML::Node& node, const std::string& source, const std::string& field) {
  if (!node.IsScalar()) throw InputError(source, field, "expected a number" + where(node));
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value))
    throw InputError(source, field, "expected a number, got '" + node.Scalar() + "'" + where(node));
  if (!std::isfinite(value)) throw InputError(source, field, "expected a finite number" + where(node));
  return value;
}

JointVector readPositiveJointVector(const YAML::Node& root, const std::string& key, const std::string& source,
                                    const std::string& unit) {
  const YAML::Node node = root[key];
  if (!node) throw InputError(source, key, "missing: expected a sequence of " + std::to_string(kDof) +
                                               " numbers > 0 (" + unit + ")");
  if (!node.IsSequence() || node.size() != kDof)
    throw InputError(source, key, "expected a sequence of " + std::to_string(kDof) + " numbers > 0 (" + unit +
                                      ")" + where(node));
  JointVector out{};
  for (std::size_t i = 0; i < kDof; ++i) {
    const std::string field = key + "[" + std::to_string(i) + "]";
    out[i] = readNumber(node[i], source, field);
    if (out[i] <= 0.0) throw InputError(source, field, "expected a number > 0 (" + unit + ")" + where(node[i]));
  }
  return out;
}

double readScale(const YAML::Node& root, const std::string& key, const std::string& source) {
  const YAML::Node node = root[key];
  if (!node) return 1.0;
  const double value = readNumber(node, source, key);
  if (!(value > 0.0 && value <= 1.0)) throw InputError(source, key, "expected a number in (0, 1]" + where(node));
  return value;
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
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(source, "", "not valid YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
  if (!root.IsMap()) throw InputError(source, "", "expected a mapping with keys max_velocity, max_acceleration");
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (key != "max_velocity" && key != "max_acceleration" && key != "velocity_scale" &&
        key != "acceleration_scale")
      throw InputError(source, key,
                       "unknown key (expected max_velocity, max_acceleration, velocity_scale, acceleration_scale)" +
                           where(entry.first));
  }
  KinematicLimits limits;
  limits.max_velocity = readPositiveJointVector(root, "max_velocity", source, "rad/s");
  limits.max_acceleration = readPositiveJointVector(root, "max_acceleration", source, "rad/s^2");
  limits.velocity_scale = readScale(root, "velocity_scale", source);
  limits.acceleration_scale = readScale(root, "acceleration_scale", source);
  return limits;
}

KinematicLimits loadKinematicLimits(const std::string& path) {
  return parseKinematicLimits(readTextFile(path, "missing or unreadable joint limits file"), path);
}

std::string defaultLimitsPath() { return dataPath("config/puma560_limits.yaml"); }

}  // namespace puma_blocks
