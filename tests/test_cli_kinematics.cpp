// The built puma-blocks binary: fk and ik in text and JSON, the ik -> fk round trip through the command
// line, and the exit codes 0 (done), 1 (pose out of reach) and 2 (bad input).

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "puma_blocks/model/forward_kinematics.h"
#include "puma_blocks/model/inverse_kinematics.h"

namespace puma_blocks {
namespace {

constexpr double kPi = 3.14159265358979323846;

using testing_support::CliRun;

// `puma-blocks ARGS` (testing_support::runCli).
CliRun run(const std::string& args) { return testing_support::runCli(args, "cli_kinematics"); }

std::string numbers(const double* v, std::size_t n, double scale = 1.0) {
  std::ostringstream s;
  s.precision(17);
  for (std::size_t i = 0; i < n; ++i) s << (i ? " " : "") << v[i] * scale;
  return s.str();
}

// X Y Z ROLL PITCH YAW of a pose, R = Rz(yaw) Ry(pitch) Rx(roll).
std::string poseArguments(const Pose& pose, double angle_scale = 1.0) {
  const Eigen::Vector3d ypr = pose.linear().eulerAngles(2, 1, 0);
  const double v[6] = {pose.translation().x(), pose.translation().y(), pose.translation().z(),
                       ypr[2] * angle_scale, ypr[1] * angle_scale, ypr[0] * angle_scale};
  std::ostringstream s;
  s.precision(17);
  for (int i = 0; i < 6; ++i) s << (i ? " " : "") << v[i];
  return s.str();
}

struct Line {
  std::string branch;
  JointVector q{};
};

std::vector<Line> parseIkText(const std::string& out) {
  std::vector<Line> lines;
  std::istringstream in(out);
  std::string text;
  while (std::getline(in, text)) {
    std::istringstream fields(text);
    Line line;
    fields >> line.branch;
    for (double& v : line.q) fields >> v;
    EXPECT_FALSE(fields.fail()) << text;
    lines.push_back(line);
  }
  return lines;
}

Eigen::Matrix4d parseFkText(const std::string& out) {
  std::istringstream in(out);
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) in >> m(r, c);
  EXPECT_FALSE(in.fail()) << out;
  return m;
}

Eigen::Matrix4d parseFkJson(const std::string& out) {
  const nlohmann::json j = nlohmann::json::parse(out);
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = j.at("matrix").at(r).at(c).get<double>();
  return m;
}

class CliKinematics : public ::testing::Test {
 protected:
  const RobotModel model = RobotModel::fromUrdfFile(defaultUrdfPath());
  // A configuration well inside the limits with several branches reachable.
  const JointVector q_{0.4, 0.9, -2.3, 0.5, -0.7, 1.1};
};

TEST_F(CliKinematics, FkTextAndJsonGiveTheLibraryPose) {
  const CliRun text = run("fk " + numbers(q_.data(), 6));
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_LT((parseFkText(text.out) - flangePose(model, q_).matrix()).cwiseAbs().maxCoeff(), 1e-9);
  const CliRun json = run("fk " + numbers(q_.data(), 6, 180.0 / kPi) + " --deg --frame tool --json");
  ASSERT_EQ(json.code, 0) << json.err;
  EXPECT_EQ(nlohmann::json::parse(json.out).at("frame"), "tool");
  EXPECT_LT((parseFkJson(json.out) - toolPose(model, q_).matrix()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST_F(CliKinematics, IkTextListsTheLibrarysSolutions) {
  const Pose target = flangePose(model, q_);
  const CliRun r = run("ik " + poseArguments(target));
  ASSERT_EQ(r.code, 0) << r.err;
  IkSolutions expected;
  solveIkFlange(model, target, expected);
  const std::vector<Line> lines = parseIkText(r.out);
  ASSERT_EQ(lines.size(), expected.size()) << r.out;
  bool found_q = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    EXPECT_EQ(lines[i].branch, expected[i].branch.name());
    for (std::size_t j = 0; j < kDof; ++j) EXPECT_NEAR(lines[i].q[j], expected[i].q[j], 1e-8);
    double d = 0.0;
    for (std::size_t j = 0; j < kDof; ++j) d = std::max(d, std::abs(lines[i].q[j] - q_[j]));
    found_q = found_q || d < 1e-8;
  }
  EXPECT_TRUE(found_q) << r.out;
}

TEST_F(CliKinematics, IkJsonThenFkJsonRoundTripsThroughTheCommandLine) {
  const Pose target = flangePose(model, q_);
  const CliRun r = run("ik " + poseArguments(target) + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_FALSE(j.at("solutions").empty());
  EXPECT_EQ(j.at("unit"), "rad");
  for (const auto& s : j.at("solutions")) {
    EXPECT_FALSE(s.at("branch").get<std::string>().empty());
    const std::vector<double> q = s.at("q").get<std::vector<double>>();
    ASSERT_EQ(q.size(), kDof);
    const CliRun fk = run("fk " + numbers(q.data(), 6) + " --json");
    ASSERT_EQ(fk.code, 0) << fk.err;
    EXPECT_LT((parseFkJson(fk.out) - target.matrix()).cwiseAbs().maxCoeff(), 1e-9) << s.dump();
  }
}

TEST_F(CliKinematics, ToolFrameInDegreesRoundTripsThroughTheCommandLine) {
  const Pose target = toolPose(model, q_);
  const CliRun r = run("ik " + poseArguments(target, 180.0 / kPi) + " --deg --frame tool");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<Line> lines = parseIkText(r.out);
  ASSERT_FALSE(lines.empty());
  for (const Line& line : lines) {
    const CliRun fk = run("fk " + numbers(line.q.data(), 6) + " --deg --frame tool");
    ASSERT_EQ(fk.code, 0) << fk.err;
    // The text outputs carry nine decimals (of a degree, then of a metre).
    EXPECT_LT((parseFkText(fk.out) - target.matrix()).cwiseAbs().maxCoeff(), 1e-8) << line.branch;
  }
}

TEST_F(CliKinematics, UnreachablePoseExitsOneAndSaysSo) {
  const CliRun text = run("ik 2 2 2 0 0 0");
  EXPECT_EQ(text.code, 1);
  EXPECT_TRUE(text.out.empty()) << text.out;
  EXPECT_NE(text.err.find("pose out of reach"), std::string::npos) << text.err;
  const CliRun json = run("ik 2 2 2 0 0 0 --json");
  EXPECT_EQ(json.code, 1);
  EXPECT_TRUE(nlohmann::json::parse(json.out).at("solutions").empty());
}

TEST_F(CliKinematics, BadInputExitsTwoWithAMessage) {
  struct Case {
    const char* args;
    const char* says;
  } cases[] = {
      {"ik 0.5 x 0.3 0 0 0", "invalid"},                    // non-numeric value
      {"ik 0.5 0.1 0.3 0 0", "six numbers"},                 // a value missing
      {"ik 0.5 0.1 0.3 0 0 0 0", "six numbers"},             // one too many
      {"ik 0.5 0.1 0.3 0 0 0 --frame", "missing"},           // option without its value
      {"ik 0.5 0.1 0.3 0 0 0 --bogus", "bogus"},             // unknown option
      {"ik 0.5 0.1 0.3 0 0 0 --frame hand", "hand"},         // bad frame name
      {"ik 0.5 0.1 0.3 0 0 0 --urdf /no/such/robot.urdf", "/no/such/robot.urdf"},
      {"fk 0 0 0 0 0 zero", "invalid"},
      {"fk 0 0 0", "six joint values"},
      {"fk 0 0 0 0 0 0 --bogus", "bogus"},
  };
  for (const Case& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\n" << r.err;
  }
}

// Corke's nominal pose qn has joint 3 at pi, past its 45 degree limit: the pose is still printed, and the
// warning names joint 3 alone, with how far out it is.
TEST_F(CliKinematics, FkComputesAnyAnglesAndNamesTheJointsOutsideTheirLimits) {
  const CliRun r = run("fk 0 0.785398 3.141593 0 0.785398 0 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  // qn's flange, from the DH table: about (0.5963, -0.1500, -0.0144).
  EXPECT_NEAR(j.at("matrix")[0][3].get<double>(), 0.5963, 1e-3);
  EXPECT_NEAR(j.at("matrix")[1][3].get<double>(), -0.15005, 1e-4);
  EXPECT_NEAR(j.at("matrix")[2][3].get<double>(), -0.0144, 1e-3);
  EXPECT_NE(r.err.find("joint 3 (j3)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("by 2.35619"), std::string::npos) << r.err;  // pi - 45 degrees
  for (const char* other : {"joint 1", "joint 2", "joint 4", "joint 5", "joint 6"})
    EXPECT_EQ(r.err.find(other), std::string::npos) << other << "\n" << r.err;
  const CliRun inside = run("fk 0 0.785398 -1 0 0.785398 0");
  EXPECT_EQ(inside.code, 0);
  EXPECT_EQ(inside.err, "");
}

TEST_F(CliKinematics, HelpExitsZero) {
  const CliRun r = run("ik --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("ROLL PITCH YAW"), std::string::npos);
}

}  // namespace
}  // namespace puma_blocks
