// Closed-form inverse kinematics: round trips through forward kinematics, every solution checked against
// the pose and the limits, branch labels checked against their geometric meaning, singular and unreachable
// poses, and no heap allocation during a solve.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <new>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "puma_blocks/common/input_error.h"
#include "puma_blocks/model/forward_kinematics.h"
#include "puma_blocks/model/inverse_kinematics.h"
#include "puma_blocks/model/robot_model.h"
#include "random_configuration.h"
#include "urdf_text.h"

// Every heap allocation of this test program is counted, so a test can check that a call makes none.
namespace {
std::atomic<long> g_allocations{0};
void* countedAllocation(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
}  // namespace
void* operator new(std::size_t n) { return countedAllocation(n); }
void* operator new[](std::size_t n) { return countedAllocation(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace puma_blocks {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 1e-9;

double angularDistance(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * kPi)); }

// Largest per-joint distance modulo 2 pi.
double distanceMod2Pi(const JointVector& a, const JointVector& b) {
  double d = 0.0;
  for (std::size_t j = 0; j < kDof; ++j) d = std::max(d, angularDistance(a[j], b[j]));
  return d;
}

// Whether two configurations have the same arm joints q1..q3 (mod 2 pi).
bool sameArm(const JointVector& a, const JointVector& b) {
  return distanceMod2Pi({a[0], a[1], a[2], 0, 0, 0}, {b[0], b[1], b[2], 0, 0, 0}) < 1e-9;
}

double positionError(const Pose& a, const Pose& b) { return (a.translation() - b.translation()).norm(); }
double rotationError(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

bool contains(const IkSolutions& solutions, const JointVector& q, double tolerance) {
  return std::any_of(solutions.begin(), solutions.end(),
                     [&](const IkSolution& s) { return distanceMod2Pi(s.q, q) < tolerance; });
}

using test::replaceOnce;

std::string shippedText() { return test::shippedUrdfText(); }

class InverseKinematics : public ::testing::Test {
 protected:
  int missing_branches_ = 0;
  const RobotModel model = RobotModel::fromUrdfFile(defaultUrdfPath());

  JointVector randomInLimits(std::mt19937_64& rng, const RobotModel& m) const {
    return test::randomConfiguration(m, rng);
  }
  JointVector randomInLimits(std::mt19937_64& rng) const { return randomInLimits(rng, model); }

  // Every solution reproduces `target` (flange frame) and lies inside the limits.
  void expectAllValid(const RobotModel& m, const IkSolutions& solutions, const Pose& target) const {
    for (const IkSolution& s : solutions) {
      const Pose fk = flangePose(m, s.q);
      EXPECT_LT(positionError(fk, target), kTol) << s.branch.name();
      EXPECT_LT(rotationError(fk, target), kTol) << s.branch.name();
      EXPECT_TRUE(m.withinLimits(s.q)) << s.branch.name();
    }
  }
};

TEST_F(InverseKinematics, RoundTripOfTenThousandRandomConfigurations) {
  std::mt19937_64 rng(2024);
  IkSolutions solutions;
  int missing = 0;
  std::size_t total = 0;
  for (int i = 0; i < 10000; ++i) {
    const JointVector q = randomInLimits(rng);
    const Pose target = flangePose(model, q);
    solveIkFlange(model, target, solutions);
    if (!contains(solutions, q, kTol)) ++missing;
    expectAllValid(model, solutions, target);
    total += solutions.size();
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_EQ(missing, 0);
  EXPECT_GT(total, 10000u * 4);  // several branches per pose on average
}

// The branch flags mean what IkBranch says (Corke's ikine560 conventions), checked from the joint values:
// right shoulder: the wrist centre lies in front of the shoulder in the arm plane (x > 0 in frame 1);
// elbow up: for the right shoulder the forearm turns clockwise from the upper arm (v < 0), mirrored for
// the left; no flip: sin q5 <= 0 (q4 = atan2(R36(1,2), R36(0,2))).
TEST_F(InverseKinematics, BranchFlagsMatchTheirGeometricMeaning) {
  const auto& dh = model.dh();
  const double a2 = dh[1].a, a3 = dh[2].a, d4 = dh[3].d;
  std::mt19937_64 rng(7);
  IkSolutions solutions;
  for (int i = 0; i < 2000; ++i) {
    solveIkFlange(model, flangePose(model, randomInLimits(rng)), solutions);
    for (const IkSolution& s : solutions) {
      const double q2 = s.q[1], q3 = s.q[2], q23 = q2 + q3;
      const double x = a2 * std::cos(q2) + a3 * std::cos(q23) - d4 * std::sin(q23);
      const double v = a3 * std::sin(q3) + d4 * std::cos(q3);
      EXPECT_EQ(s.branch.right_shoulder, x > 0.0) << s.branch.name();
      EXPECT_EQ(s.branch.elbow_down, (x > 0.0) == (v > 0.0)) << s.branch.name();
      EXPECT_EQ(s.branch.wrist_flip, std::sin(s.q[4]) > 0.0) << s.branch.name();
    }
  }
}

TEST_F(InverseKinematics, AllEightBranchesForAGenericInteriorPose) {
  const JointVector q{-1.147, 2.390, -0.547, 1.447, -0.821, 3.545};
  ASSERT_TRUE(model.withinLimits(q));
  IkSolutions solutions;
  solveIkFlange(model, flangePose(model, q), solutions);
  unsigned seen = 0;
  for (const IkSolution& s : solutions) seen |= 1u << s.branch.index();
  EXPECT_EQ(seen, 0xFFu);
  EXPECT_TRUE(contains(solutions, q, kTol));
  expectAllValid(model, solutions, flangePose(model, q));
  const char* names[8] = {"left-up-noflip", "right-up-noflip", "left-down-noflip", "right-down-noflip",
                          "left-up-flip",   "right-up-flip",   "left-down-flip",   "right-down-flip"};
  for (const IkSolution& s : solutions) EXPECT_EQ(s.branch.name(), names[s.branch.index()]);
}

TEST_F(InverseKinematics, SolutionsAreSortedByBranchThenJointValuesWithoutDuplicates) {
  std::mt19937_64 rng(8);
  IkSolutions solutions;
  for (int i = 0; i < 500; ++i) {
    solveIkFlange(model, flangePose(model, randomInLimits(rng)), solutions);
    for (std::size_t k = 1; k < solutions.size(); ++k) {
      const IkSolution& a = solutions[k - 1];
      const IkSolution& b = solutions[k];
      const bool ordered =
          a.branch.index() < b.branch.index() || (a.branch.index() == b.branch.index() && a.q < b.q);
      EXPECT_TRUE(ordered) << a.branch.name() << " before " << b.branch.name();
    }
  }
}

// Joint 6 spans 532 degrees: whenever q6 +/- 2 pi is inside its limits, that equivalent is listed too.
TEST_F(InverseKinematics, EveryTwoPiEquivalentInsideTheLimitsIsListed) {
  std::mt19937_64 rng(9);
  IkSolutions solutions;
  int with_two_values = 0;
  for (int i = 0; i < 500; ++i) {
    solveIkFlange(model, flangePose(model, randomInLimits(rng)), solutions);
    for (const IkSolution& s : solutions) {
      for (std::size_t j = 0; j < kDof; ++j) {
        for (double shift : {-2.0 * kPi, 2.0 * kPi}) {
          JointVector other = s.q;
          other[j] += shift;
          if (!model.withinLimits(other)) continue;
          with_two_values += j == 5 ? 1 : 0;
          const bool listed = std::any_of(solutions.begin(), solutions.end(), [&](const IkSolution& t) {
            return t.branch.index() == s.branch.index() &&
                   std::equal(t.q.begin(), t.q.end(), other.begin(),
                              [](double x, double y) { return std::abs(x - y) < 1e-12; });
          });
          EXPECT_TRUE(listed) << s.branch.name() << " joint " << j + 1;
        }
      }
    }
  }
  EXPECT_GT(with_two_values, 0);
}

TEST_F(InverseKinematics, OneBranchSolveReturnsExactlyThatBranchOfTheFullSolve) {
  std::mt19937_64 rng(10);
  IkSolutions all, one;
  for (int i = 0; i < 300; ++i) {
    const Pose target = flangePose(model, randomInLimits(rng));
    solveIkFlange(model, target, all);
    for (int index = 0; index < 8; ++index) {
      IkBranch branch;
      branch.right_shoulder = (index & 1) != 0;
      branch.elbow_down = (index & 2) != 0;
      branch.wrist_flip = (index & 4) != 0;
      ASSERT_EQ(branch.index(), index);
      solveIkFlangeBranch(model, target, branch, one);
      std::vector<JointVector> expected;
      for (const IkSolution& s : all)
        if (s.branch.index() == index) expected.push_back(s.q);
      ASSERT_EQ(one.size(), expected.size()) << branch.name();
      for (std::size_t k = 0; k < one.size(); ++k) {
        EXPECT_EQ(one[k].branch.index(), index);
        EXPECT_EQ(one[k].q, expected[k]);
      }
    }
  }
}

TEST_F(InverseKinematics, WristSingularityKeepsTheReferenceQ4AndReproducesThePose) {
  std::mt19937_64 rng(11);
  IkSolutions solutions;
  for (int i = 0; i < 500; ++i) {
    JointVector q = randomInLimits(rng);
    q[4] = 0.0;
    const Pose target = flangePose(model, q);
    solveIkFlange(model, target, solutions, q);
    ASSERT_FALSE(solutions.empty());
    expectAllValid(model, solutions, target);
    // The wrist is singular only on the arm branch of q (other shoulder/elbow choices turn the forearm,
    // so their q5 is not 0): there both wrist labels give q4 = the reference and q5 = 0.
    int singular = 0;
    for (const IkSolution& s : solutions) {
      if (!sameArm(s.q, q)) continue;
      ++singular;
      EXPECT_LT(angularDistance(s.q[3], q[3]), 1e-12) << s.branch.name();
      EXPECT_EQ(s.q[4], 0.0) << s.branch.name();
    }
    EXPECT_GE(singular, 2);
    // With q4 fixed to the reference, q6 absorbs the rest: the configuration itself is found.
    EXPECT_TRUE(contains(solutions, q, kTol));
    // Without a reference q4 is 0.
    solveIkFlange(model, target, solutions);
    expectAllValid(model, solutions, target);
    for (const IkSolution& s : solutions) {
      if (sameArm(s.q, q)) {
        EXPECT_LT(angularDistance(s.q[3], 0.0), 1e-12);
      }
    }
  }
}

TEST_F(InverseKinematics, NearTheWristSingularityPosesAreStillReproduced) {
  std::mt19937_64 rng(12);
  IkSolutions solutions;
  for (double q5 : {1e-14, -1e-11, 1e-9, -1e-7, 1e-5}) {
    for (int i = 0; i < 200; ++i) {
      JointVector q = randomInLimits(rng);
      q[4] = q5;
      const Pose target = flangePose(model, q);
      solveIkFlange(model, target, solutions, q);
      ASSERT_FALSE(solutions.empty()) << q5;
      expectAllValid(model, solutions, target);
      // q4 is ill-conditioned there, but the arm joints are recovered.
      EXPECT_TRUE(std::any_of(solutions.begin(), solutions.end(),
                              [&](const IkSolution& s) { return sameArm(s.q, q); }))
          << q5;
    }
  }
}

TEST_F(InverseKinematics, WorkspaceBoundariesStretchedElbowAndWristOverTheShoulder) {
  const auto& dh = model.dh();
  // Forearm in line with the upper arm: Rz(q3) (a3, d4) points along x2, i.e. q3 = -atan2(d4, a3).
  const double straight = -std::atan2(dh[3].d, dh[2].a);
  // Wrist centre on the shoulder's offset circle (x = 0 in frame 1): q2 = pi/2, tan(q2 + q3) = a3 / d4.
  const double over = std::atan2(dh[2].a, dh[3].d) - kPi / 2;
  IkSolutions solutions;
  for (const JointVector& q : {JointVector{0.3, 0.4, straight, 0.5, 0.6, 0.7},
                               JointVector{-0.4, kPi / 2, over, 0.5, -0.6, 0.7}}) {
    ASSERT_TRUE(model.withinLimits(q));
    const Pose target = flangePose(model, q);
    solveIkFlange(model, target, solutions);
    EXPECT_TRUE(contains(solutions, q, 1e-7));  // sqrt of rounding at a double root
    expectAllValid(model, solutions, target);
  }
}

TEST_F(InverseKinematics, UnreachablePosesGiveNoSolutionAndNoException) {
  IkSolutions solutions;
  Pose far = flangePose(model, {0, 0, 0, 0, 0, 0});
  far.translation() += Eigen::Vector3d(2.0, 0.0, 0.0);
  solveIkFlange(model, far, solutions);
  EXPECT_TRUE(solutions.empty());
  // Inside the cylinder of radius d3 around joint 1 (the shoulder offset keeps the wrist out of it).
  Pose inside = Pose::Identity();
  inside.translation() = Eigen::Vector3d(0.05, 0.02, 0.3);
  solveIkFlange(model, inside, solutions);
  EXPECT_TRUE(solutions.empty());
  // Too close to the shoulder for the folded elbow.
  Pose near = Pose::Identity();
  near.translation() = Eigen::Vector3d(0.0, -0.15005, 0.0);
  solveIkFlange(model, near, solutions);
  EXPECT_TRUE(solutions.empty());
  // Not a pose at all.
  Pose bad = far;
  bad.translation().x() = std::nan("");
  solveIkFlange(model, bad, solutions);
  EXPECT_TRUE(solutions.empty());
  // A rotation matrix that is not orthonormal matches no configuration.
  Pose skewed = flangePose(model, {0, 0.5, -1.0, 0.3, 0.4, 0.5});
  skewed.linear()(0, 1) += 1e-6;
  solveIkFlange(model, skewed, solutions);
  EXPECT_TRUE(solutions.empty());
}

TEST_F(InverseKinematics, ToolFrameRoundTrip) {
  std::mt19937_64 rng(13);
  IkSolutions solutions;
  for (int i = 0; i < 2000; ++i) {
    const JointVector q = randomInLimits(rng);
    const Pose target = toolPose(model, q);
    solveIkTool(model, target, solutions);
    EXPECT_TRUE(contains(solutions, q, kTol));
    for (const IkSolution& s : solutions) {
      EXPECT_LT(positionError(toolPose(model, s.q), target), kTol);
      EXPECT_LT(rotationError(toolPose(model, s.q), target), kTol);
    }
  }
}

TEST_F(InverseKinematics, SolvesMakeNoHeapAllocation) {
  std::mt19937_64 rng(14);
  const JointVector reference = randomInLimits(rng);
  const std::optional<JointVector> with_reference = reference;
  JointVector singular = reference;
  singular[4] = 0.0;
  Pose far = Pose::Identity();
  far.translation() = Eigen::Vector3d(3.0, 0.0, 0.0);
  const Pose targets[] = {flangePose(model, reference), flangePose(model, singular), far};
  IkSolutions solutions;
  IkBranch branch;
  branch.elbow_down = true;
  const long before = g_allocations.load();
  for (const Pose& target : targets) {
    solveIkFlange(model, target, solutions);
    solveIkFlange(model, target, solutions, with_reference);
    solveIkTool(model, target, solutions, with_reference);
    solveIkFlangeBranch(model, target, branch, solutions, with_reference);
  }
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0);
  // The counter works: a std::string past the small-string buffer allocates.
  const std::string text(100, 'x');
  EXPECT_GT(g_allocations.load(), after);
}

TEST_F(InverseKinematics, RejectsADhTableWithoutThePumaStructure) {
  const std::string text = shippedText();
  // alpha3 = -1 instead of -pi/2 (stored in joint 4's origin).
  const RobotModel bent = RobotModel::fromUrdfString(
      replaceOnce(text, "<origin xyz=\"0.0203 0 0.15005\" rpy=\"-1.5707963267948966 0 0\"/>",
                  "<origin xyz=\"0.0203 0 0.15005\" rpy=\"-1.0 0 0\"/>"),
      "bent.urdf");
  IkSolutions solutions;
  try {
    solveIkFlange(bent, flangePose(bent, {0, 0, 0, 0, 0, 0}), solutions);
    FAIL() << "solved for a non-Puma table";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bent.urdf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("dh[3].alpha"), std::string::npos) << e.what();
  }
  // a1 != 0 (stored in joint 2's origin) breaks the shoulder geometry.
  const RobotModel offset = RobotModel::fromUrdfString(
      replaceOnce(text, "<origin xyz=\"0 0 0\" rpy=\"1.5707963267948966 0 0\"/><axis xyz=\"0 0 1\"/>\n    <limit lower=\"-0.78",
                  "<origin xyz=\"0.05 0 0\" rpy=\"1.5707963267948966 0 0\"/><axis xyz=\"0 0 1\"/>\n    <limit lower=\"-0.78"),
      "offset.urdf");
  EXPECT_THROW(solveIkFlange(offset, flangePose(offset, {0, 0, 0, 0, 0, 0}), solutions), InputError);
}

// The closed form also handles a base height d1 and a flange offset d6 (Puma variants); the shipped arm has
// both zero.
TEST_F(InverseKinematics, HandlesBaseHeightAndFlangeOffset) {
  std::string text = shippedText();
  text = replaceOnce(text, "<origin xyz=\"0 0 0\" rpy=\"1.5707963267948966 0 0\"/><axis xyz=\"0 0 1\"/>\n    <limit lower=\"-0.78",
                     "<origin xyz=\"0 0 0.6604\" rpy=\"1.5707963267948966 0 0\"/><axis xyz=\"0 0 1\"/>\n    <limit lower=\"-0.78");
  text = replaceOnce(text, "<parent link=\"link6\"/><child link=\"flange\"/><origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>",
                     "<parent link=\"link6\"/><child link=\"flange\"/><origin xyz=\"0 0 0.056\" rpy=\"0 0 0\"/>");
  const RobotModel variant = RobotModel::fromUrdfString(text, "variant.urdf");
  ASSERT_DOUBLE_EQ(variant.dh()[0].d, 0.6604);
  ASSERT_DOUBLE_EQ(variant.dh()[5].d, 0.056);
  std::mt19937_64 rng(15);
  IkSolutions solutions;
  for (int i = 0; i < 2000; ++i) {
    const JointVector q = randomInLimits(rng, variant);
    const Pose target = flangePose(variant, q);
    solveIkFlange(variant, target, solutions);
    EXPECT_TRUE(contains(solutions, q, kTol));
    expectAllValid(variant, solutions, target);
  }
}

// With joints 1, 2, 3, 5 free over a full turn all eight branches exist, and with joints 4 and 6 free over
// more than one turn each branch appears with every 2 pi equivalent: the count per branch is the product
// of the equivalents each joint has inside its limits.
TEST_F(InverseKinematics, WideLimitsGiveEveryEquivalentOfEveryBranch) {
  std::string text = shippedText();
  const char* shipped[6] = {"lower=\"-2.792526803190927\" upper=\"2.792526803190927\"",
                            "lower=\"-0.7853981633974483\" upper=\"3.9269908169872414\"",
                            "lower=\"-3.9269908169872414\" upper=\"0.7853981633974483\"",
                            "lower=\"-1.9198621771937625\" upper=\"2.9670597283903604\"",
                            "lower=\"-1.7453292519943295\" upper=\"1.7453292519943295\"",
                            "lower=\"-4.642575810304916\" upper=\"4.642575810304916\""};
  const double half_span[6] = {3.1, 3.1, 3.1, 4.5, 3.1, 7.5};
  for (std::size_t j = 0; j < kDof; ++j) {
    text = replaceOnce(text, shipped[j],
                       "lower=\"" + std::to_string(-half_span[j]) + "\" upper=\"" + std::to_string(half_span[j]) + "\"");
  }
  const RobotModel wide = RobotModel::fromUrdfString(text, "wide.urdf");
  std::mt19937_64 rng(16);
  IkSolutions solutions;
  for (int i = 0; i < 300; ++i) {
    const JointVector q = randomInLimits(rng, wide);
    const Pose target = flangePose(wide, q);
    solveIkFlange(wide, target, solutions);
    expectAllValid(wide, solutions, target);
    EXPECT_TRUE(contains(solutions, q, kTol));
    int per_branch[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (const IkSolution& s : solutions) ++per_branch[s.branch.index()];
    for (int index = 0; index < 8; ++index) {
      const IkSolution* s = std::find_if(solutions.begin(), solutions.end(),
                                         [&](const IkSolution& t) { return t.branch.index() == index; });
      if (s == solutions.end()) {
        // A branch may only be missing because one of its angles falls in the small gap left by +/- 3.1.
        continue;
      }
      int expected = 1;
      for (std::size_t j = 0; j < kDof; ++j) {
        int n = 0;
        for (int k = -3; k <= 3; ++k) n += std::abs(s->q[j] + 2.0 * kPi * k) <= half_span[j] ? 1 : 0;
        expected *= n;
      }
      EXPECT_EQ(per_branch[index], expected) << index;
    }
    unsigned seen = 0;
    for (const IkSolution& s : solutions) seen |= 1u << s.branch.index();
    if (seen != 0xFFu) ++missing_branches_;
  }
  EXPECT_LT(missing_branches_, 30);  // the gaps (2 x 0.083 rad of each full turn) are rarely hit
}

}  // namespace
}  // namespace puma_blocks
