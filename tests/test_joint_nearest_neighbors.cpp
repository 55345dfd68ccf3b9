// JointNearestNeighbors against OMPL's own linear structure (the independent answer): the same nearest element
// for random joint-space queries, through adds in blocks and single adds, removals and clear; and the error on
// an empty structure.

#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/util/Exception.h>

#include "puma_blocks/planning/joint_nearest_neighbors.h"

namespace puma_blocks {
namespace {

namespace ob = ompl::base;

struct Motion {
  ob::State* state = nullptr;
};

struct Trees {
  std::shared_ptr<ob::RealVectorStateSpace> space = std::make_shared<ob::RealVectorStateSpace>(6);
  std::vector<std::unique_ptr<Motion>> motions;
  JointNearestNeighbors<Motion*> flat;
  ompl::NearestNeighborsLinear<Motion*> linear;
  std::mt19937_64 rng{7};

  Trees() {
    space->setBounds(-3.0, 3.0);
    const auto distance = [this](const Motion* a, const Motion* b) { return space->distance(a->state, b->state); };
    flat.setDistanceFunction(distance);
    linear.setDistanceFunction(distance);
  }
  ~Trees() {
    for (auto& m : motions) space->freeState(m->state);
  }

  Motion* random() {
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    auto m = std::make_unique<Motion>();
    m->state = space->allocState();
    for (unsigned j = 0; j < 6; ++j) m->state->as<ob::RealVectorStateSpace::StateType>()->values[j] = u(rng);
    motions.push_back(std::move(m));
    return motions.back().get();
  }

  void add(Motion* m) {
    flat.add(m);
    linear.add(m);
  }

  // Whether every one of `queries` random queries gets OMPL's linear answer.
  ::testing::AssertionResult agree(int queries) {
    for (int k = 0; k < queries; ++k) {
      Motion* q = random();
      const Motion* expected = linear.nearest(q);
      const Motion* got = flat.nearest(q);
      if (got != expected)
        return ::testing::AssertionFailure() << "query " << k << " of " << queries << " over " << linear.size()
                                             << " elements: distance " << space->distance(got->state, q->state)
                                             << " against " << space->distance(expected->state, q->state);
    }
    return ::testing::AssertionSuccess();
  }
};

TEST(JointNearestNeighbors, FindsTheLinearScansNearestAtEverySize) {
  Trees t;
  // Sizes on both sides of a block's end, then a tree of a long plan's size.
  for (int n = 1; n <= 300; ++n) {
    t.add(t.random());
    if (n <= 20 || n % 37 == 0) {
      ASSERT_TRUE(t.agree(n <= 20 ? 10 : 50)) << n;
    }
  }
  EXPECT_EQ(t.flat.size(), 300u);
}

TEST(JointNearestNeighbors, AgreesAfterAddsInBulkRemovalsAndClear) {
  Trees t;
  std::vector<Motion*> bulk;
  for (int i = 0; i < 45; ++i) bulk.push_back(t.random());
  t.flat.add(bulk);
  t.linear.add(bulk);
  ASSERT_TRUE(t.agree(100));
  // Removing shifts the later elements down a slot: the coordinates must follow.
  for (const int i : {0, 17, 30, 41}) {
    ASSERT_TRUE(t.flat.remove(bulk[static_cast<std::size_t>(i)]));
    ASSERT_TRUE(t.linear.remove(bulk[static_cast<std::size_t>(i)]));
  }
  EXPECT_FALSE(t.flat.remove(bulk[0]));
  EXPECT_EQ(t.flat.size(), 41u);
  ASSERT_TRUE(t.agree(100));
  t.flat.clear();
  t.linear.clear();
  EXPECT_THROW(t.flat.nearest(t.random()), ompl::Exception);
  for (int i = 0; i < 9; ++i) t.add(t.random());
  EXPECT_TRUE(t.agree(50));
}

TEST(JointNearestNeighbors, AnElementIsItsOwnNearest) {
  Trees t;
  std::vector<Motion*> added;
  for (int i = 0; i < 70; ++i) {
    added.push_back(t.random());
    t.add(added.back());
  }
  for (Motion* m : added) EXPECT_EQ(t.flat.nearest(m), m);
}

// The AVX2 scan (where the CPU has it) and the plain one give the same index, ties included: blocks holding
// repeated elements, where the smallest index at the least distance must win.
TEST(JointNearestNeighbors, TheVectorScanAndThePlainScanGiveTheSameIndex) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::uniform_int_distribution<int> pick(0, 9);
  constexpr std::size_t kBlock = nearest_detail::kBlock;
  for (int trial = 0; trial < 2000; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(trial % 70);
    const std::size_t blocks = (n + kBlock - 1) / kBlock;
    std::vector<double> c(blocks * kDof * kBlock, std::numeric_limits<double>::infinity());
    std::array<double, kDof> repeated{};
    for (double& v : repeated) v = u(rng);
    for (std::size_t i = 0; i < n; ++i) {
      const bool copy = pick(rng) < 3;  // about a third of the elements alike
      for (std::size_t j = 0; j < kDof; ++j) c[(i / kBlock) * kDof * kBlock + j * kBlock + i % kBlock] = copy ? repeated[j] : u(rng);
    }
    std::array<double, kDof> q{};
    for (double& v : q) v = pick(rng) < 2 ? repeated[&v - q.data()] : u(rng);
    const std::size_t plain = nearest_detail::nearestInBlocksPlain(c.data(), blocks, q.data());
    ASSERT_LT(plain, n);
    ASSERT_EQ(nearest_detail::nearestInBlocks(c.data(), blocks, q.data()), plain) << "trial " << trial;
  }
}

}  // namespace
}  // namespace puma_blocks
