// isValid() allocates nothing: every heap allocation of this process is counted (global operator new and
// malloc replaced) while it runs, on free and on colliding configurations. The counter is shown to work on
// fcl::collide, which does allocate.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>
#include <random>
#include <vector>

#include "../src/collision/primitive_collision.h"
#include "puma_blocks/collision/sphere_checker.h"
#include "test_collision_support.h"

// Under AddressSanitizer or ThreadSanitizer (scripts/sanitize) the runtime owns malloc; replacing it there crashes
// the program before main, so the counting is compiled out and the tests say they are skipped.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define PUMA_BLOCKS_COUNT_ALLOCATIONS 0
#else
#define PUMA_BLOCKS_COUNT_ALLOCATIONS 1
#endif

extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* __libc_calloc(std::size_t n, std::size_t size);
extern "C" void* __libc_realloc(void* p, std::size_t size);

namespace {

std::atomic<bool> counting{false};
std::atomic<long> allocations{0};

void note() {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}

// Counts the allocations `f` makes.
template <typename F>
long allocationsDuring(F&& f) {
  allocations = 0;
  counting = true;
  f();
  counting = false;
  return allocations.load();
}

}  // namespace

#if PUMA_BLOCKS_COUNT_ALLOCATIONS
// glibc lets a program interpose malloc; its own entry points stay reachable as __libc_*.
extern "C" void* malloc(std::size_t size) {
  note();
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t n, std::size_t size) {
  note();
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, std::size_t size) {
  note();
  return __libc_realloc(p, size);
}

void* operator new(std::size_t size) {
  note();
  if (void* p = __libc_malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  note();
  return __libc_malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& t) noexcept { return operator new(size, t); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace puma_blocks {
namespace {

using test::degrees;

TEST(CollisionAllocation, TheCounterSeesAllocations) {
  if (!PUMA_BLOCKS_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocations cannot be counted under a sanitizer";
  EXPECT_GE(allocationsDuring([] { std::vector<int> v(100); }), 1);
  EXPECT_GE(allocationsDuring([] { std::free(std::malloc(16)); }), 1);
  // FCL's own entry point allocates (libccd objects and the contact list) - why isValid does not use it.
  const collision_detail::Primitive box{Geometry::Type::Box, Eigen::Vector3d(0.1, 0.1, 0.1)};
  const collision_detail::Primitive cylinder{Geometry::Type::Cylinder, Eigen::Vector3d(0.05, 0.2, 0.0)};
  Pose near = Pose::Identity();
  near.translation() = Eigen::Vector3d(0.05, 0.0, 0.0);
  EXPECT_GE(allocationsDuring([&] { collision_detail::collideReference(box, Pose::Identity(), cylinder, near); }), 1);
}

TEST(CollisionAllocation, IsValidAllocatesNothing) {
  if (!PUMA_BLOCKS_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocations cannot be counted under a sanitizer";
  const Scenario s = test::seedFiveBlockScene();
  WorldState w = WorldState::initial(s);
  const CollisionChecker plain(test::puma(), s, w, test::shippedMatrix());
  w.held_block = s.blockIndex("white");
  const CollisionChecker holding(test::puma(), s, w, test::shippedMatrix());
  CollisionOptions padding;
  padding.padding = 0.0025;
  const CollisionChecker padded_holding(test::puma(), s, w, test::shippedMatrix(), padding);
  const std::vector<JointVector> free = {degrees(0, 90, -90, 0, 0, 0), degrees(0, 0, 0, 0, 0, 0),
                                         {1.570880, 0.613891, -3.100223, 0.0, -0.655261, 0.0}};
  const std::vector<JointVector> colliding = {degrees(60, -30, -90, 0, 0, 0), degrees(100, 0, -90, 0, 0, 0),
                                              degrees(90, 10, -20, 0, 0, 0), degrees(0, 90, -90, 0, 99, 0),
                                              degrees(0, 90, -90, 45, 99, 90),
                                              degrees(0, 205, 40, 0, 0, 0)};
  for (const JointVector& q : free) ASSERT_TRUE(plain.isValid(q));
  for (const JointVector& q : colliding) ASSERT_FALSE(plain.isValid(q));
  for (const CollisionChecker* c : {&plain, &holding, &padded_holding}) {
    volatile bool sink = false;  // keeps the results observable
    EXPECT_EQ(allocationsDuring([&] { for (const JointVector& q : free) sink = c->isValid(q); }), 0);
    EXPECT_EQ(allocationsDuring([&] { for (const JointVector& q : colliding) sink = c->isValid(q); }), 0);
    // And over a spread of random configurations, about half of them colliding.
    std::mt19937_64 rng(1);
    std::vector<JointVector> qs(2000);
    for (JointVector& q : qs) q = test::randomConfiguration(*test::puma(), rng);
    EXPECT_EQ(allocationsDuring([&] { for (const JointVector& q : qs) sink = c->isValid(q); }), 0);
    // clearance() is allocation-free too (FCL's distance on stack shapes).
    EXPECT_EQ(allocationsDuring([&] { sink = c->clearance(free[0]) > 0.0; }), 0);
    // So are the distance bounds of conservative advancement.
    const JointVector dq = degrees(10, -5, 3, 20, 10, -30);
    EXPECT_EQ(allocationsDuring([&] {
                for (const JointVector& q : qs) sink = c->safeDisplacement(q) > 0.0 || c->safeMotionFraction(q, dq) > 0.0;
              }),
              0);
    // Capped, with the speeds read where the arm is.
    EXPECT_EQ(allocationsDuring([&] {
                for (const JointVector& q : qs) sink = c->safeMotionFraction(q, dq, 1.0) + c->safeMotionFraction(q, dq, 0.1) > 0.0;
              }),
              0);
  }
}

TEST(CollisionAllocation, TheSphereCheckerAllocatesNothing) {
  if (!PUMA_BLOCKS_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocations cannot be counted under a sanitizer";
  const Scenario s = test::seedFiveBlockScene();
  WorldState w = WorldState::initial(s);
  const CollisionChecker plain(test::puma(), s, w, test::shippedMatrix());
  w.held_block = s.blockIndex("white");
  CollisionOptions padding;
  padding.padding = 0.005;
  const CollisionChecker padded_holding(test::puma(), s, w, test::shippedMatrix(), padding);
  std::mt19937_64 rng(5);
  std::vector<JointVector> qs(2000);
  for (JointVector& q : qs) q = test::randomConfiguration(*test::puma(), rng);
  const std::unique_ptr<bool[]> valid(new bool[qs.size()]);
  for (const CollisionChecker* c : {&plain, &padded_holding}) {
    for (const auto kernel : {SphereChecker::Kernel::Scalar, SphereChecker::Kernel::Auto}) {
      const SphereChecker spheres(*c, kernel);
      volatile bool sink = false;
      EXPECT_EQ(allocationsDuring([&] { for (const JointVector& q : qs) sink = spheres.isValid(q); }), 0);
      EXPECT_EQ(allocationsDuring([&] { spheres.isValidBatch(qs.data(), qs.size(), valid.get()); }), 0);
      const std::unique_ptr<bool[]> certain(new bool[qs.size()]);
      EXPECT_EQ(allocationsDuring([&] {
                  for (std::size_t i = 0; i + 16 <= qs.size(); i += 16)
                    sink = spheres.findCollision(qs.data() + i, 16, valid.get() + i, certain.get() + i) < 16;
                }),
                0);
      const JointVector dq{0.4, -0.3, 0.5, 0.2, 1.5, 0.8};
      EXPECT_EQ(allocationsDuring([&] { spheres.coverBatch(qs.data(), qs.size(), dq, 0.05, valid.get()); }), 0);
    }
  }
}

}  // namespace
}  // namespace puma_blocks
