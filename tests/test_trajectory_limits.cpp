// The kinematic limits file: values, agreement with the URDF, scaling, and rejection of bad content.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "puma_blocks/common/input_error.h"
#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/trajectory/kinematic_limits.h"

namespace puma_blocks {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// The Puma 560 table the file is built from, in degrees (see the comment in config/puma560_limits.yaml).
constexpr double kVelocityDeg[kDof] = {100, 95, 100, 150, 130, 110};
constexpr double kAccelerationDeg[kDof] = {45, 40, 75, 70, 90, 80};

const char* kValid =
    "max_velocity: [1, 2, 3, 4, 5, 6]\n"
    "max_acceleration: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5]\n";

// The InputError message for `text`, or "" if it parses.
std::string parseError(const std::string& text) {
  try {
    parseKinematicLimits(text, "limits.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(KinematicLimitsFile, ShippedFileHoldsThePumaTableInRadians) {
  const KinematicLimits limits = loadKinematicLimits(defaultLimitsPath());
  for (std::size_t i = 0; i < kDof; ++i) {
    EXPECT_NEAR(limits.max_velocity[i], kVelocityDeg[i] * kDeg, 1e-12) << "joint " << i + 1;
    EXPECT_NEAR(limits.max_acceleration[i], kAccelerationDeg[i] * kDeg, 1e-12) << "joint " << i + 1;
  }
  EXPECT_EQ(limits.velocity_scale, 1.0);
  EXPECT_EQ(limits.acceleration_scale, 1.0);
}

TEST(KinematicLimitsFile, AgreesWithTheUrdfVelocityLimits) {
  const KinematicLimits limits = loadKinematicLimits(defaultLimitsPath());
  const RobotModel model = RobotModel::fromUrdfFile(defaultUrdfPath());
  for (std::size_t i = 0; i < kDof; ++i)
    EXPECT_NEAR(model.joints()[i].velocity, limits.max_velocity[i], 1e-9) << model.joints()[i].name;
}

TEST(KinematicLimitsFile, ScalesMultiplyTheEffectiveLimits) {
  const KinematicLimits limits =
      parseKinematicLimits(std::string(kValid) + "velocity_scale: 0.5\nacceleration_scale: 0.25\n", "x");
  for (std::size_t i = 0; i < kDof; ++i) {
    EXPECT_DOUBLE_EQ(limits.velocityLimits()[i], 0.5 * (i + 1.0));
    EXPECT_DOUBLE_EQ(limits.accelerationLimits()[i], 0.125);
  }
}

TEST(KinematicLimitsFile, ScalesDefaultToOne) {
  const KinematicLimits limits = parseKinematicLimits(kValid, "x");
  EXPECT_EQ(limits.velocity_scale, 1.0);
  EXPECT_EQ(limits.acceleration_scale, 1.0);
  EXPECT_EQ(limits.velocityLimits(), limits.max_velocity);
}

TEST(KinematicLimitsFile, RejectsAMissingKeyNamingIt) {
  const std::string message = parseError("max_velocity: [1, 2, 3, 4, 5, 6]\n");
  EXPECT_NE(message.find("limits.yaml: max_acceleration: missing"), std::string::npos) << message;
}

TEST(KinematicLimitsFile, RejectsAWrongNumberOfJoints) {
  const std::string message = parseError("max_velocity: [1, 2, 3]\nmax_acceleration: [1, 1, 1, 1, 1, 1]\n");
  EXPECT_NE(message.find("limits.yaml: max_velocity: expected a list of 6 numbers > 0 (rad/s), got a list of 3 items "
                         "(line 1, column 15)"),
            std::string::npos)
      << message;
}

TEST(KinematicLimitsFile, RejectsANonPositiveLimitNamingTheElement) {
  const std::string message = parseError("max_velocity: [1, 2, 3, 0, 5, 6]\nmax_acceleration: [1, 1, 1, 1, 1, 1]\n");
  EXPECT_NE(message.find("limits.yaml: max_velocity[3]: expected a number > 0"), std::string::npos) << message;
}

TEST(KinematicLimitsFile, RejectsANonNumber) {
  const std::string message = parseError("max_velocity: [1, 2, 3, 4, 5, 6]\nmax_acceleration: [1, 1, fast, 1, 1, 1]\n");
  EXPECT_NE(message.find("limits.yaml: max_acceleration[2]: expected a number > 0 (rad/s^2), got 'fast' (line 2"),
            std::string::npos)
      << message;
}

TEST(KinematicLimitsFile, RejectsAScaleOutsideZeroToOne) {
  const std::string too_big = parseError(std::string(kValid) + "velocity_scale: 1.5\n");
  EXPECT_NE(too_big.find("velocity_scale: expected a number in (0, 1]"), std::string::npos) << too_big;
  EXPECT_NE(parseError(std::string(kValid) + "acceleration_scale: 0\n").find("acceleration_scale: expected"),
            std::string::npos);
}

TEST(KinematicLimitsFile, RejectsAnUnknownKey) {
  const std::string message = parseError(std::string(kValid) + "max_jerk: [1, 1, 1, 1, 1, 1]\n");
  EXPECT_NE(message.find("limits.yaml: max_jerk: unknown key"), std::string::npos) << message;
}

// The scenario loader's reader: a misspelt key gets a suggestion, two documents are refused.
TEST(KinematicLimitsFile, SuggestsTheKeyMeantAndRefusesTwoDocuments) {
  const std::string misspelt = parseError("max_velocty: [1, 2, 3, 4, 5, 6]\nmax_acceleration: [1, 1, 1, 1, 1, 1]\n");
  EXPECT_NE(misspelt.find("limits.yaml: max_velocty:"), std::string::npos) << misspelt;
  EXPECT_NE(misspelt.find("max_velocity"), std::string::npos) << misspelt;
  const std::string two = parseError(std::string(kValid) + "---\n" + kValid);
  EXPECT_NE(two.find("holds 2 YAML documents"), std::string::npos) << two;
}

TEST(KinematicLimitsFile, RejectsInvalidYamlAndNonMappings) {
  EXPECT_NE(parseError("max_velocity: [1, 2\n").find("limits.yaml: not valid YAML"), std::string::npos);
  EXPECT_NE(parseError("- 1\n- 2\n").find("limits.yaml: expected a mapping"), std::string::npos);
}

TEST(KinematicLimitsFile, RejectsAMissingFileNamingIt) {
  try {
    loadKinematicLimits("/nonexistent/limits.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/limits.yaml"), std::string::npos) << e.what();
  }
}

TEST(KinematicLimitsFile, LoadsFromAFileAndNamesItInErrors) {
  const std::string path = ::testing::TempDir() + "bad_limits.yaml";
  {
    std::ofstream out(path);
    out << "max_velocity: [1, 2, 3, 4, 5, -6]\nmax_acceleration: [1, 1, 1, 1, 1, 1]\n";
  }
  try {
    loadKinematicLimits(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path);
    EXPECT_EQ(e.field(), "max_velocity[5]");
  }
  std::remove(path.c_str());
}

TEST(KinematicLimitsValidate, RejectsInvalidValuesSetInCode) {
  KinematicLimits limits = loadKinematicLimits(defaultLimitsPath());
  EXPECT_NO_THROW(limits.validate("code"));
  limits.max_acceleration[4] = std::nan("");
  EXPECT_THROW(limits.validate("code"), InputError);
}

}  // namespace
}  // namespace puma_blocks
