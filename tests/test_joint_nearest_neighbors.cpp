// JointNearestNeighbors against OMPL's own linear structure (the independent answer): the same nearest element
// for random joint-space queries, through adds in blocks and single adds, removals and clear; and the error on
// an empty structure.

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace puma_blocks
