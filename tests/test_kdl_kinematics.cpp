// Our kinematics against Orocos KDL on a chain built from the same parsed model (joint origins and axes;
// no kdl_parser): KDL's recursive FK must agree with ours, and KDL's numerical LMA inverse kinematics
// must land on one of our closed-form solutions whenever its answer lies inside the joint limits.

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/jntarray.hpp>

#include "kdl_chain.h"
#include "puma_blocks/model/forward_kinematics.h"
#include "puma_blocks/model/inverse_kinematics.h"
#include "random_configuration.h"

namespace puma_blocks {
namespace {

constexpr double kPi = 3.14159265358979323846;

KDL::JntArray toJnt(const JointVector& q) {
  KDL::JntArray a(kDof);
  for (std::size_t j = 0; j < kDof; ++j) a(static_cast<unsigned>(j)) = q[j];
  return a;
}

JointVector fromJnt(const KDL::JntArray& a) {
  JointVector q{};
  for (std::size_t j = 0; j < kDof; ++j) q[j] = a(static_cast<unsigned>(j));
  return q;
}

class KdlKinematics : public ::testing::Test {
 protected:
  double worst_ = 0.0;
  const RobotModel model = RobotModel::fromUrdfFile(defaultUrdfPath());

  JointVector randomInLimits(std::mt19937_64& rng) const { return test::randomConfiguration(model, rng); }
};

TEST_F(KdlKinematics, ChainHasTheModelsJointsInOrder) {
  const KDL::Chain chain = kdl_ref::kdlChainFromModel(model, model.toolLink());
  EXPECT_EQ(chain.getNrOfJoints(), kDof);
  std::size_t j = 0;
  for (const KDL::Segment& segment : chain.segments) {
    if (segment.getJoint().getType() == KDL::Joint::Fixed) continue;
    ASSERT_LT(j, kDof);
    EXPECT_EQ(segment.getJoint().getName(), model.joints()[j].name);
    ++j;
  }
}

TEST_F(KdlKinematics, RecursiveFkAgreesWithOursForFlangeAndTool) {
  const KDL::Chain to_flange = kdl_ref::kdlChainFromModel(model, model.flangeLink());
  const KDL::Chain to_tool = kdl_ref::kdlChainFromModel(model, model.toolLink());
  KDL::ChainFkSolverPos_recursive fk_flange(to_flange), fk_tool(to_tool);
  std::mt19937_64 rng(21);
  LinkPoses poses;
  double worst = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const JointVector q = randomInLimits(rng);
    KDL::Frame flange, tool;
    ASSERT_GE(fk_flange.JntToCart(toJnt(q), flange), 0);
    ASSERT_GE(fk_tool.JntToCart(toJnt(q), tool), 0);
    computeLinkPoses(model, q, poses);
    const Pose kdl_flange = kdl_ref::fromKdl(flange), kdl_tool = kdl_ref::fromKdl(tool);
    worst = std::max(worst, (flangePose(model, q).matrix() - kdl_flange.matrix()).cwiseAbs().maxCoeff());
    worst = std::max(worst, (toolPose(model, q).matrix() - kdl_tool.matrix()).cwiseAbs().maxCoeff());
    worst = std::max(worst, (poses.pose[static_cast<std::size_t>(model.toolLink())].matrix() - kdl_tool.matrix())
                                .cwiseAbs()
                                .maxCoeff());
  }
  EXPECT_LT(worst, 1e-12);
}

// LMA ignores joint limits and finds one configuration near its start; ours lists all of them inside the
// limits. Whenever LMA's answer (taken modulo 2 pi) is inside the limits, it must be one of ours.
TEST_F(KdlKinematics, LmaSolutionsInsideTheLimitsAreAmongOurClosedFormSolutions) {
  const KDL::Chain chain = kdl_ref::kdlChainFromModel(model, model.flangeLink());
  // eps = 1e-10 as in docs/puma560-kinematics.md; LMA then stops within ~1e-5 rad of the exact configuration.
  KDL::ChainIkSolverPos_LMA lma(chain, 1e-10, 500, 1e-15);
  std::mt19937_64 rng(22);
  IkSolutions solutions;
  int compared = 0;
  for (int i = 0; i < 60; ++i) {
    const JointVector q = randomInLimits(rng);
    const Pose target = flangePose(model, q);
    // Start from q = 0 for half the poses, and near the true configuration for the others.
    JointVector start{0, 0, 0, 0, 0, 0};
    if (i % 2 == 1) {
      for (std::size_t j = 0; j < kDof; ++j) start[j] = q[j] + 0.2 * std::sin(1.0 + j + i);
    }
    KDL::JntArray out(kDof);
    const int rc = lma.CartToJnt(toJnt(start), kdl_ref::toKdl(target), out);
    if (rc < 0) continue;
    JointVector found = fromJnt(out);
    const Pose reached = flangePose(model, found);
    ASSERT_LT((reached.translation() - target.translation()).norm(), 1e-5);
    // Bring each angle into its limits by whole turns, if it can be.
    for (std::size_t j = 0; j < kDof; ++j) {
      double v = std::remainder(found[j], 2.0 * kPi);
      if (v < model.joints()[j].lower) v += 2.0 * kPi;
      if (v > model.joints()[j].upper) v -= 2.0 * kPi;
      found[j] = v;
    }
    if (!model.withinLimits(found)) continue;
    solveIkFlange(model, target, solutions);
    // The nearest closed-form solution is within LMA's accuracy, and the next one is far away, so the match
    // is not a coincidence.
    double best = 1e9, second = 1e9;
    for (const IkSolution& s : solutions) {
      double d = 0.0;
      for (std::size_t j = 0; j < kDof; ++j) d = std::max(d, std::abs(s.q[j] - found[j]));
      if (d < best) {
        second = best;
        best = d;
      } else {
        second = std::min(second, d);
      }
    }
    EXPECT_LT(best, 1e-4) << "pose " << i;
    EXPECT_GT(second, 1e-2) << "pose " << i;
    worst_ = std::max(worst_, best);
    ++compared;
  }
  EXPECT_GE(compared, 20);
  std::printf("LMA vs closed form: %d poses compared, largest joint difference %.2g rad\n", compared, worst_);
}

// And the other way round: started at each of our solutions, LMA has nothing to do.
TEST_F(KdlKinematics, OurSolutionsAreFixedPointsOfLma) {
  const KDL::Chain chain = kdl_ref::kdlChainFromModel(model, model.flangeLink());
  KDL::ChainIkSolverPos_LMA lma(chain, 1e-10, 500, 1e-15);
  std::mt19937_64 rng(23);
  IkSolutions solutions;
  for (int i = 0; i < 20; ++i) {
    const Pose target = flangePose(model, randomInLimits(rng));
    solveIkFlange(model, target, solutions);
    for (const IkSolution& s : solutions) {
      KDL::JntArray out(kDof);
      ASSERT_GE(lma.CartToJnt(toJnt(s.q), kdl_ref::toKdl(target), out), 0);
      for (std::size_t j = 0; j < kDof; ++j) EXPECT_NEAR(out(static_cast<unsigned>(j)), s.q[j], 1e-9);
    }
  }
}

}  // namespace
}  // namespace puma_blocks
