// Forward kinematics against an independent reference: the standard-DH product of the docs/puma560-kinematics.md
// table, typed in here and multiplied as plain 4x4 matrices (not the model's table, not our kernel).

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "puma_blocks/model/forward_kinematics.h"
#include "puma_blocks/model/robot_model.h"
#include "random_configuration.h"

namespace puma_blocks {
namespace {

constexpr double kPi = 3.14159265358979323846;

// docs/puma560-kinematics.md: d, a, alpha of rows 1..6.
constexpr double kD[6] = {0.0, 0.0, 0.15005, 0.4318, 0.0, 0.0};
constexpr double kA[6] = {0.0, 0.4318, 0.0203, 0.0, 0.0, 0.0};
constexpr double kAlpha[6] = {kPi / 2, 0.0, -kPi / 2, kPi / 2, -kPi / 2, 0.0};
constexpr double kToolOffset = 0.175;

Eigen::Matrix4d rotZ(double t) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<2, 2>(0, 0) << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
  return m;
}
Eigen::Matrix4d rotX(double t) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<2, 2>(1, 1) << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
  return m;
}
Eigen::Matrix4d trans(double x, double y, double z) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 1>(0, 3) << x, y, z;
  return m;
}

// A_1 ... A_6 with A_j = Rz(q_j) Tz(d_j) Tx(a_j) Rx(alpha_j).
Eigen::Matrix4d referenceFlange(const JointVector& q) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  for (int j = 0; j < 6; ++j) t = t * rotZ(q[j]) * trans(0, 0, kD[j]) * trans(kA[j], 0, 0) * rotX(kAlpha[j]);
  return t;
}

Eigen::Matrix4d referenceTool(const JointVector& q) { return referenceFlange(q) * trans(0, 0, kToolOffset); }

double maxDifference(const Pose& pose, const Eigen::Matrix4d& reference) {
  return (pose.matrix() - reference).cwiseAbs().maxCoeff();
}

class ForwardKinematics : public ::testing::Test {
 protected:
  const RobotModel model = RobotModel::fromUrdfFile(defaultUrdfPath());

  JointVector randomInLimits(std::mt19937_64& rng) const { return test::randomConfiguration(model, rng); }
};

TEST_F(ForwardKinematics, LinkTreeFlangeAndToolMatchTheDhReference) {
  std::mt19937_64 rng(1);
  LinkPoses poses;
  double worst = 0.0;
  for (int i = 0; i < 5000; ++i) {
    const JointVector q = randomInLimits(rng);
    computeLinkPoses(model, q, poses);
    worst = std::max(worst, maxDifference(poses.pose[static_cast<std::size_t>(model.flangeLink())], referenceFlange(q)));
    worst = std::max(worst, maxDifference(poses.pose[static_cast<std::size_t>(model.toolLink())], referenceTool(q)));
  }
  EXPECT_LT(worst, 1e-12);
}

TEST_F(ForwardKinematics, FlangeAndToolPoseMatchTheDhReference) {
  std::mt19937_64 rng(2);
  double worst = 0.0;
  for (int i = 0; i < 5000; ++i) {
    const JointVector q = randomInLimits(rng);
    worst = std::max(worst, maxDifference(flangePose(model, q), referenceFlange(q)));
    worst = std::max(worst, maxDifference(toolPose(model, q), referenceTool(q)));
    worst = std::max(worst, maxDifference(dhProduct(model.dh(), q), referenceFlange(q)));
  }
  EXPECT_LT(worst, 1e-12);
}

// Angles far outside the limits (and many turns) exercise the argument reduction of the inline sin/cos.
TEST_F(ForwardKinematics, MatchesTheReferenceForAnglesOutsideTheLimits) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> wide(-60.0, 60.0);
  LinkPoses poses;
  double worst = 0.0;
  for (int i = 0; i < 3000; ++i) {
    JointVector q{};
    for (double& v : q) v = wide(rng);
    if (i == 0) q = {1e6, -3e5, 2e7, 0.5, -1e8, 7.0};  // beyond the fast path's range: std::sin/cos
    computeLinkPoses(model, q, poses);
    worst = std::max(worst, maxDifference(flangePose(model, q), referenceFlange(q)));
    worst = std::max(worst, maxDifference(poses.pose[static_cast<std::size_t>(model.flangeLink())], referenceFlange(q)));
  }
  EXPECT_LT(worst, 1e-11);
}

// Every link frame on the chain is the partial DH product: link k (moved by joint k) is A_1...A_{k-1} Rz(q_k).
TEST_F(ForwardKinematics, EachLinkFrameIsThePartialDhProduct) {
  std::mt19937_64 rng(4);
  LinkPoses poses;
  for (int i = 0; i < 500; ++i) {
    const JointVector q = randomInLimits(rng);
    computeLinkPoses(model, q, poses);
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
    for (std::size_t j = 0; j < kDof; ++j) {
      const Pose& link = poses.pose[static_cast<std::size_t>(model.joints()[j].link)];
      EXPECT_LT(maxDifference(link, t * rotZ(q[j])), 1e-12) << "link of joint " << j + 1;
      t = t * rotZ(q[j]) * trans(0, 0, kD[j]) * trans(kA[j], 0, 0) * rotX(kAlpha[j]);
    }
  }
}

// The first links alone, as the collision checker computes them, are those links of the whole tree; the
// links after them are not touched.
TEST_F(ForwardKinematics, TheFirstLinksAloneAreTheFirstLinksOfTheWholeTree) {
  std::mt19937_64 rng(8);
  const std::size_t n = model.links().size();
  for (int i = 0; i < 50; ++i) {
    const JointVector q = randomInLimits(rng);
    LinkPoses all;
    computeLinkPoses(model, q, all);
    for (std::size_t count = 0; count <= n; ++count) {
      LinkPoses some;
      Pose marker = Pose::Identity();
      marker.translation() = Eigen::Vector3d::Constant(42.0);
      some.pose.fill(marker);
      computeLinkPoses(model, q, some, count);
      for (std::size_t l = 0; l < n; ++l) {
        if (l < count)
          EXPECT_EQ(some.pose[l].matrix(), all.pose[l].matrix()) << "link " << l << " of " << count;
        else
          EXPECT_EQ(some.pose[l].matrix(), marker.matrix()) << "link " << l << " of " << count;
      }
    }
  }
}

// Corke's named poses, with the flange position worked out by hand from the table (see each comment).
TEST_F(ForwardKinematics, CorkeNamedPoses) {
  struct Named {
    const char* name;
    JointVector q;
    Eigen::Vector3d position;
    Eigen::Matrix3d rotation;
  };
  const double a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318, h = std::sqrt(0.5);
  Eigen::Matrix3d ry90;  // Ry(pi/2): approach along base x
  ry90 << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  const Named named[] = {
      // Arm straight out along x, forearm offset a3, wrist above by d4: (a2 + a3, -d3, d4).
      {"qz", {0, 0, 0, 0, 0, 0}, {a2 + a3, -d3, d4}, Eigen::Matrix3d::Identity()},
      // Upper arm vertical, forearm vertical: (a3, -d3, a2 + d4) = (0.0203, -0.15005, 0.8636).
      {"qr", {0, kPi / 2, -kPi / 2, 0, 0, 0}, {a3, -d3, a2 + d4}, Eigen::Matrix3d::Identity()},
      // Upper arm along x, forearm along x: (a2 + d4, -d3, -a3) = (0.8636, -0.15005, -0.0203).
      {"qs", {0, 0, -kPi / 2, 0, 0, 0}, {a2 + d4, -d3, -a3}, ry90},
      // q23 = 5pi/4: x = (a2 - a3 + d4) / sqrt2, z = (a2 - a3 - d4) / sqrt2; q5 = pi/4 turns the approach to +x.
      {"qn", {0, kPi / 4, kPi, 0, kPi / 4, 0}, {h * (a2 - a3 + d4), -d3, h * (a2 - a3 - d4)}, ry90},
  };
  for (const Named& n : named) {
    const Pose pose = flangePose(model, n.q);
    EXPECT_LT((pose.translation() - n.position).norm(), 1e-12) << n.name << ": " << pose.translation().transpose();
    EXPECT_LT((pose.linear() - n.rotation).cwiseAbs().maxCoeff(), 1e-12) << n.name;
    EXPECT_LT(maxDifference(pose, referenceFlange(n.q)), 1e-12) << n.name;
  }
  // The values Corke prints for qz and qn (4 digits).
  EXPECT_LT((flangePose(model, named[0].q).translation() - Eigen::Vector3d(0.4521, -0.15005, 0.4318)).norm(), 1e-12);
  EXPECT_LT((flangePose(model, named[3].q).translation() - Eigen::Vector3d(0.5963, -0.1500, -0.0144)).norm(), 1e-4);
  // The tool sits 0.175 m along the flange's z: at qz straight up.
  EXPECT_LT((toolPose(model, named[0].q).translation() - Eigen::Vector3d(a2 + a3, -d3, d4 + 0.175)).norm(), 1e-12);
}

TEST_F(ForwardKinematics, RotationsStayOrthonormal) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Matrix3d r = flangePose(model, randomInLimits(rng)).linear();
    EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
  }
}

}  // namespace
}  // namespace puma_blocks
