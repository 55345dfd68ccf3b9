// The sphere checker: the CollisionChecker's shapes and pairs, read once from its insides, turned into spheres
// and single-precision constants; each batch runs forward kinematics and the sphere tests in
// structure-of-arrays form (sphere_kernel.inc), compiled three times: plain floats, AVX2 and AVX-512, chosen at
// run time.

#include "puma_blocks/collision/sphere_checker.h"

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "../model/fast_math.h"
#include "checker_impl.h"
#include "joint_angle_table.h"
#include "revolution_sweep.h"
#include "sphere_model.h"

namespace puma_blocks {

namespace sphere_detail {

// A link frame of the forward kinematics (links 0 .. frame_count - 1 of the model), as constants.
struct SphereLink {
  int parent = -1;
  int joint = -1;
  float rotation[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // joint origin (the root: base * origin, world frame), row major
  float translation[3] = {0, 0, 0};
  bool permutation = false;  // rotation's column c is +/- column perm_axis[c] of the identity
  int perm_axis[3] = {0, 1, 2};
  bool perm_negate[3] = {false, false, false};
  bool z_axis = true;        // joint axis = local z; else Rodrigues: rotation A + cos B + sin C
  float axis_a[9] = {}, axis_b[9] = {}, axis_c[9] = {};
};

// A world object in the world frame: an axis-aligned box (half edges) or an upright cylinder (half = radius,
// radius, half length); padding = its padding plus SphereChecker::kMargin.
struct SphereObject {
  bool cylinder = false;
  bool clustered = false;  // a block: inside the cluster box of the shapes testing it (the blocks stand together)
  float centre[3] = {0, 0, 0};
  float half[3] = {0, 0, 0};
  float padding = 0.0f;
  float rounding = 0.0f;  // a sphere: a point (half 0) rounded by its radius
  bool robot = false;     // a shape of the arm no joint moves (the pedestal), standing in for its self pairs
};

struct Sphere {
  float centre[3] = {0, 0, 0};  // in the frame of its shape's link
  float radius = 0.0f;
};

// A run of consecutive spheres of a shape (neighbours in its grid) with a sphere holding them, tested first.
struct SphereGroup {
  float centre[3] = {0, 0, 0};  // in the frame of the shape's link
  float radius = 0.0f;
  std::uint32_t begin = 0, end = 0;
};
// Most spheres in one group.
constexpr std::uint32_t kGroupSize = 6;

struct SphereShape {
  int frame = 0;
  float centre[3] = {0, 0, 0};  // the primitive's centre in its frame
  float bound = 0.0f;           // holds all its spheres about the centre (plus a rounding allowance)
  std::uint32_t sphere_begin = 0, sphere_end = 0;
  std::uint32_t group_begin = 0, group_end = 0;  // SphereModel::groups[begin .. end); one group: no group test
  std::uint32_t world_begin = 0, world_end = 0;  // its world objects: SphereModel::world[begin .. end)
  bool has_cluster = false;
  SphereObject cluster;  // a box around its clustered objects, each grown by its padding
  SphereObject exact;    // the primitive itself, centred on its centre, in its own frame (self pairs)
  float box_half[3] = {0, 0, 0};  // half edges of the box holding the primitive (its frame), plus kRounding
  double reach[kDof] = {};  // per joint, how far its points move per radian of it (the checker's; coverBatch)
  bool turned = false;   // its own frame is turned from its link's: by `rotation` (row major)
  float rotation[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  // Three spheres inside the primitive, for SphereChecker::findCollision's `certain`: radius inner_radius, centred
  // on its centre and inner_offset either way along its own axis inner_axis (one when the offset is 0). Denser
  // spheres along the long links found no more certain contacts on seed-5.
  float inner_radius = 0.0f;
  float inner_offset = 0.0f;
  int inner_axis = 0;
};

// A self pair: the spheres of one shape against the exact other shape (the one with the smaller bound gives the
// spheres: the tighter test), so only one side's spheres stick out.
struct SelfPair {
  std::uint16_t spheres = 0, exact = 0;
  float padding = 0.0f;  // self padding plus kMargin
  // A pair that one joint alone turns: apart[JointAngleTable::cell(q[joint])] = 1 where it is certainly apart
  // (by at least the self padding plus kMargin), and the spheres are not asked. Null for the others.
  const std::uint8_t* apart = nullptr;
  // run[c]: how many cells from c upwards (wrapping at pi) are apart in a row, at most kCells (coverBatch).
  const std::uint16_t* run = nullptr;
  std::uint16_t joint = 0;
  // Per joint, how fast the pair can close per radian of it (the checker's SelfPairMotion; coverBatch).
  double reach[kDof] = {};
};

// Self pairs coverBatch can grow: a model with more is never called free by it.
constexpr std::size_t kMaxGrownPairs = 256;

// How far coverBatch grows the model: per shape, its tests against the world (metres); per self pair, its test
// (metres) and, for a pair with a table, the half width of the angles it must be apart over (radians).
struct Growth {
  float shape[checker_detail::kMaxMovingShapes];
  float pair[kMaxGrownPairs];
  double angle[kMaxGrownPairs];
};

struct SphereModel {
  std::vector<SphereLink> links;
  std::vector<SphereShape> shapes;
  std::vector<Sphere> spheres;
  std::vector<SphereGroup> groups;
  std::vector<SphereObject> objects;
  std::vector<std::uint16_t> world;  // object indices, grouped by shape
  // The shapes in the order their world tests run: the largest bounding sphere first. The long links (the upper
  // arm's and the forearm's boxes) are what meets the wall and the shelf most, so a search that stops at its first
  // contact stops sooner; a whole batch's answer does not depend on the order.
  std::vector<std::uint8_t> world_order;
  std::vector<SelfPair> self;
  std::vector<std::shared_ptr<const checker_detail::JointAngleTable>> tables;  // what SelfPair::apart, run point into
  float inflation = 0.0f;  // SphereChecker::inflated's delta: the paddings are grown by it
};

// The kernel skips a pair where its table says apart by the self padding plus the table's margin; the
// sphere tests would have added kMargin: the two must agree.
static_assert(checker_detail::kTableMargin == SphereChecker::kMargin, "table and sphere margins differ");

// Bit l set where configuration l's angle of the pair's joint falls in a cell where the pair is apart. Plain
// scalar code, the same for both kernels.
inline std::uint32_t apartLanes(const SelfPair& p, const double* q, std::size_t lanes) {
  std::uint32_t bits = 0;
  for (std::size_t l = 0; l < lanes; ++l)
    bits |= std::uint32_t{p.apart[checker_detail::JointAngleTable::cell(q[l])]} << l;
  return bits;
}

// Bit l set where every cell of the pair's joint angle within `half_width` of configuration l's is apart (the
// cells from the one of the lowest angle to the one of the highest, upwards, wrapping at pi).
inline std::uint32_t apartOverLanes(const SelfPair& p, const double* q, double half_width, std::size_t lanes) {
  using checker_detail::JointAngleTable;
  constexpr double kTwoPi = 6.28318530717958647692;
  std::uint32_t bits = 0;
  for (std::size_t l = 0; l < lanes; ++l) {
    const std::uint32_t lo = JointAngleTable::cell(q[l] - half_width), hi = JointAngleTable::cell(q[l] + half_width);
    // Within two cells of a whole turn the cells' order could wrap past lo: every cell is asked then.
    const std::uint32_t cells = 2.0 * half_width >= kTwoPi - 2.0 * (kTwoPi / JointAngleTable::kCells)
                                    ? JointAngleTable::kCells
                                    : (hi + JointAngleTable::kCells - lo) % JointAngleTable::kCells + 1;
    bits |= std::uint32_t{p.run[lo] >= cells} << l;
  }
  return bits;
}

// Configurations the kernel takes: finite, and small enough for its argument reduction; others are reported
// colliding (never wrongly free).
inline bool usable(const JointVector& q) {
  bool ok = true;
  for (const double v : q) ok &= std::abs(v) <= 1e4;  // false for NaN
  return ok;
}

#define KERNEL_INLINE inline __attribute__((always_inline))

// GCC 12 auto-vectorises the plain-float kernel and, in the instance that looks for certain contacts
// (collides<true, true>), emits an aligned SSE load (movaps) at an address 8 bytes off alignment inside the
// stack array of link frames: a crash on the first call (bench_sphere_checker's BM_SphereFind/0). One lane has
// nothing to gain from vectors, so this kernel is compiled without them.
#pragma GCC push_options
#pragma GCC optimize("no-tree-vectorize")
namespace scalar {
struct Ops {
  using F = float;
  using M = bool;
  static constexpr std::size_t kLanes = 1;
  static F set(float v) { return v; }
  static F add(F a, F b) { return a + b; }
  static F sub(F a, F b) { return a - b; }
  static F mul(F a, F b) { return a * b; }
  static F max(F a, F b) { return a < b ? b : a; }
  static F abs(F a) { return std::fabs(a); }
  static F neg(F a) { return -a; }
  static F sqrt(F a) { return std::sqrt(a); }
  static M le(F a, F b) { return a <= b; }
  static F select(M m, F a, F b) { return m ? a : b; }
  static M none() { return false; }
  static M all_lanes() { return true; }
  static M both(M a, M b) { return a && b; }
  static M either(M a, M b) { return a || b; }
  static M butNot(M a, M b) { return a && !b; }
  static bool any(M m) { return m; }
  static bool all(M m) { return m; }
  static bool lane(M m, std::size_t) { return m; }
  static M fromBits(std::uint32_t bits) { return bits != 0; }
  static void reduce(const double* q, F& r, M& swap, M& neg_s, M& neg_c) {
    // Rounds to the nearest integer, ties to even, as vroundpd does (|q| <= 1e4 here); std::nearbyint is a
    // libm call without SSE4.1.
    constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52
    const double k = (q[0] * 0.63661977236758134308 + kRound) - kRound;
    r = static_cast<float>(q[0] - k * 1.57079632679489661923);
    const int n = static_cast<int>(k);
    swap = (n & 1) != 0;
    neg_s = (n & 2) != 0;
    neg_c = ((n + 1) & 2) != 0;
  }
};
#include "sphere_kernel.inc"
}  // namespace scalar
#pragma GCC pop_options

#pragma GCC push_options
#pragma GCC target("avx2")
namespace avx2 {
struct Ops {
  using F = __m256;
  using M = __m256;
  static constexpr std::size_t kLanes = 8;
  static F set(float v) { return _mm256_set1_ps(v); }
  static F add(F a, F b) { return _mm256_add_ps(a, b); }
  static F sub(F a, F b) { return _mm256_sub_ps(a, b); }
  static F mul(F a, F b) { return _mm256_mul_ps(a, b); }
  // (a < b ? b : a), as the scalar max: vmaxps returns its second operand unless the first is larger.
  static F max(F a, F b) { return _mm256_max_ps(b, a); }
  static F abs(F a) { return _mm256_andnot_ps(_mm256_set1_ps(-0.0f), a); }
  static F neg(F a) { return _mm256_xor_ps(_mm256_set1_ps(-0.0f), a); }
  static F sqrt(F a) { return _mm256_sqrt_ps(a); }
  static M le(F a, F b) { return _mm256_cmp_ps(a, b, _CMP_LE_OQ); }
  static F select(M m, F a, F b) { return _mm256_blendv_ps(b, a, m); }
  static M none() { return _mm256_setzero_ps(); }
  static M all_lanes() { return _mm256_castsi256_ps(_mm256_set1_epi32(-1)); }
  static M both(M a, M b) { return _mm256_and_ps(a, b); }
  static M either(M a, M b) { return _mm256_or_ps(a, b); }
  static M butNot(M a, M b) { return _mm256_andnot_ps(b, a); }
  static bool any(M m) { return _mm256_movemask_ps(m) != 0; }
  static bool all(M m) { return _mm256_movemask_ps(m) == 0xff; }
  static bool lane(M m, std::size_t l) { return (_mm256_movemask_ps(m) >> l) & 1; }
  static M fromBits(std::uint32_t bits) {
    const __m256i lane_bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
    return _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(static_cast<int>(bits)), lane_bit), lane_bit));
  }
  static void reduce(const double* q, F& r, M& swap, M& neg_s, M& neg_c) {
    const __m256d two_over_pi = _mm256_set1_pd(0.63661977236758134308), half_pi = _mm256_set1_pd(1.57079632679489661923);
    __m128 rr[2];
    __m128i nn[2];
    for (int h = 0; h < 2; ++h) {
      const __m256d x = _mm256_loadu_pd(q + 4 * h);
      const __m256d k = _mm256_round_pd(_mm256_mul_pd(x, two_over_pi), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
      rr[h] = _mm256_cvtpd_ps(_mm256_sub_pd(x, _mm256_mul_pd(k, half_pi)));
      nn[h] = _mm256_cvtpd_epi32(k);
    }
    r = _mm256_set_m128(rr[1], rr[0]);
    const __m256i n = _mm256_set_m128i(nn[1], nn[0]);
    const __m256i one = _mm256_set1_epi32(1), two = _mm256_set1_epi32(2);
    swap = _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(n, one), one));
    neg_s = _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(n, two), two));
    neg_c = _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(_mm256_add_epi32(n, one), two), two));
  }
};
#include "sphere_kernel.inc"
}  // namespace avx2
#pragma GCC pop_options

#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq")
// GCC 12's AVX-512 headers start some intrinsics from a deliberately uninitialised vector (_mm512_undefined_ps).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
namespace avx512 {
// Sixteen lanes, masks in mask registers. The same operations as the AVX2 kernel's, lane by lane.
struct Ops {
  using F = __m512;
  using M = __mmask16;
  static constexpr std::size_t kLanes = 16;
  static F set(float v) { return _mm512_set1_ps(v); }
  static F add(F a, F b) { return _mm512_add_ps(a, b); }
  static F sub(F a, F b) { return _mm512_sub_ps(a, b); }
  static F mul(F a, F b) { return _mm512_mul_ps(a, b); }
  // (a < b ? b : a), as the scalar max: vmaxps returns its second operand unless the first is larger.
  static F max(F a, F b) { return _mm512_max_ps(b, a); }
  static F abs(F a) { return _mm512_andnot_ps(_mm512_set1_ps(-0.0f), a); }
  static F neg(F a) { return _mm512_xor_ps(_mm512_set1_ps(-0.0f), a); }
  static F sqrt(F a) { return _mm512_sqrt_ps(a); }
  static M le(F a, F b) { return _mm512_cmp_ps_mask(a, b, _CMP_LE_OQ); }
  static F select(M m, F a, F b) { return _mm512_mask_blend_ps(m, b, a); }
  static M none() { return 0; }
  static M all_lanes() { return 0xffff; }
  static M both(M a, M b) { return static_cast<M>(a & b); }
  static M either(M a, M b) { return static_cast<M>(a | b); }
  static M butNot(M a, M b) { return static_cast<M>(a & ~b); }
  static bool any(M m) { return m != 0; }
  static bool all(M m) { return m == 0xffff; }
  static bool lane(M m, std::size_t l) { return (m >> l) & 1; }
  static M fromBits(std::uint32_t bits) { return static_cast<M>(bits); }
  static void reduce(const double* q, F& r, M& swap, M& neg_s, M& neg_c) {
    const __m512d two_over_pi = _mm512_set1_pd(0.63661977236758134308), half_pi = _mm512_set1_pd(1.57079632679489661923);
    __m256 rr[2];
    __m256i nn[2];
    for (int h = 0; h < 2; ++h) {
      const __m512d x = _mm512_loadu_pd(q + 8 * h);
      const __m512d k = _mm512_roundscale_pd(_mm512_mul_pd(x, two_over_pi), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
      rr[h] = _mm512_cvtpd_ps(_mm512_sub_pd(x, _mm512_mul_pd(k, half_pi)));
      nn[h] = _mm512_cvtpd_epi32(k);
    }
    r = _mm512_insertf32x8(_mm512_castps256_ps512(rr[0]), rr[1], 1);
    const __m512i n = _mm512_inserti64x4(_mm512_castsi256_si512(nn[0]), nn[1], 1);
    const __m512i one = _mm512_set1_epi32(1), two = _mm512_set1_epi32(2);
    swap = _mm512_test_epi32_mask(n, one);
    neg_s = _mm512_test_epi32_mask(n, two);
    neg_c = _mm512_test_epi32_mask(_mm512_add_epi32(n, one), two);
  }
};
#include "sphere_kernel.inc"
}  // namespace avx512
#pragma GCC diagnostic pop
#pragma GCC pop_options

// The AVX-512 kernel's entry points: sixteen lanes pay only where a batch fills most of them. Measured
// (bench_sphere_checker, seed-5): a full batch costs 37 against 63 ns a free state on AVX2, but 16 lanes cost
// 1.2 times what 8 do, so a rest of 8 or fewer runs on the AVX2 kernel; and a search (findCollision), which stops
// at its first colliding batch and mostly holds 8 states or fewer in the planner, stays on AVX2 entirely
// (bench_planning's across-the-wall RRTConnect took 0.37 against 0.35 ms with every batch on 16 lanes).
namespace avx512 {
// How many of `count` configurations the 16-lane batches take: all but a rest of at most 8.
inline std::size_t wideCount(std::size_t count) {
  const std::size_t full = count / W * W;
  return count - full > avx2::W ? count : full;
}
inline void validBatchWide(const SphereModel& m, const JointVector* qs, std::size_t count, bool* valid) {
  const std::size_t wide = wideCount(count);
  validBatch(m, qs, wide, valid);
  avx2::validBatch(m, qs + wide, count - wide, valid + wide);
}
inline void certainBatchWide(const SphereModel& m, const JointVector* qs, std::size_t count, bool* certain) {
  const std::size_t wide = wideCount(count);
  certainBatch(m, qs, wide, certain);
  avx2::certainBatch(m, qs + wide, count - wide, certain + wide);
}
inline void grownBatchWide(const SphereModel& m, const JointVector* qs, std::size_t count, const Growth& grow,
                           bool* free) {
  const std::size_t wide = wideCount(count);
  grownBatch(m, qs, wide, grow, free);
  avx2::grownBatch(m, qs + wide, count - wide, grow, free + wide);
}
}  // namespace avx512

using BatchKernel = void (*)(const SphereModel&, const JointVector*, std::size_t, bool*);
using GrownKernel = void (*)(const SphereModel&, const JointVector*, std::size_t, const Growth&, bool*);
using FindKernel = std::size_t (*)(const SphereModel&, const JointVector*, std::size_t, bool*, bool*);
using CertainKernel = void (*)(const SphereModel&, const JointVector*, std::size_t, bool*);

void storeMatrix(const Eigen::Matrix3d& r, float* out) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[3 * i + j] = static_cast<float>(r(i, j));
}
void storeVector(const Eigen::Vector3d& v, float* out) {
  for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(v[i]);
}

// The sweep of shape ms's bounding ball (radius `bound` about its centre) where only the first joint moves it,
// about a vertical axis from a fixed root (the Puma's trunk); nullopt for any other shape.
std::optional<collision_detail::RevolutionSweep> trunkSweep(const std::vector<Link>& links, const Pose& base,
                                                           const MovingShape& ms, float bound) {
  const Link& l = links[static_cast<std::size_t>(ms.frame)];
  if (l.joint < 0 || l.parent < 0) return std::nullopt;
  const Link& root = links[static_cast<std::size_t>(l.parent)];
  if (root.parent >= 0 || root.joint >= 0) return std::nullopt;
  const Pose joint = base * root.joint_origin * l.joint_origin;  // the joint's frame at angle 0, world
  const Eigen::Vector3d axis = l.axis.normalized();
  const Eigen::Vector3d world_axis = joint.linear() * axis;
  if (std::abs(std::abs(world_axis.z()) - 1.0) > 1e-9) return std::nullopt;
  const Eigen::Vector3d centre = ms.origin.translation();  // turns with the joint, in its frame
  const double along = centre.dot(axis);
  const Eigen::Vector3d on_axis = joint * Eigen::Vector3d(along * axis);
  collision_detail::RevolutionSweep s;
  s.axis_x = on_axis.x();
  s.axis_y = on_axis.y();
  s.z = on_axis.z();
  s.rho = (centre - along * axis).norm();
  s.radius = bound;
  return s;
}

}  // namespace sphere_detail

using namespace sphere_detail;

struct SphereChecker::Impl {
  SphereModel model;
  bool static_collision = false;
  Kernel kernel = Kernel::Scalar;
  BatchKernel run = nullptr;
  FindKernel find = nullptr;
  CertainKernel certain = nullptr;
  GrownKernel grown = nullptr;
  std::size_t lanes = 1;
};


bool SphereChecker::avx2Supported() {
  static const bool supported = __builtin_cpu_supports("avx2");
  return supported;
}

bool SphereChecker::avx512Supported() {
  static const bool supported = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
  return supported;
}

SphereChecker::Kernel SphereChecker::autoKernel() {
  if (avx512Supported()) return Kernel::Avx512;
  return avx2Supported() ? Kernel::Avx2 : Kernel::Scalar;
}


SphereChecker::SphereChecker(const CollisionChecker& checker, Kernel kernel) : impl_(std::make_unique<Impl>()) {
  const CollisionChecker::Impl& c = *checker.impl_;
  SphereModel& m = impl_->model;
  const RobotModel& robot = *c.robot;
  impl_->static_collision = !c.static_collisions.empty();
  // Coordinates rounded to float are off by about 1e-7 m here; the bounds take 1e-5 m more to be safe.
  constexpr double kRounding = 1e-5;

  // Room for what the model holds, known from the checker (the spheres: at most kMaxSpheresPerShape a shape).
  m.links.reserve(c.frame_count);
  m.objects.reserve(c.fixed_world.size() + c.moving.size());  // the world, and the arm's fixed shapes
  m.shapes.reserve(c.moving.size());
  m.spheres.reserve(c.moving.size() * collision_detail::kMaxSpheresPerShape);
  m.groups.reserve(c.moving.size() * (collision_detail::kMaxSpheresPerShape + kGroupSize - 1) / kGroupSize);
  m.self.reserve(c.self_pairs.size());
  for (std::size_t i = 0; i < c.frame_count; ++i) {
    const Link& l = robot.links()[i];
    SphereLink s;
    s.parent = l.parent;
    s.joint = l.joint;
    const Pose origin = l.parent < 0 ? Pose(c.base * l.joint_origin) : l.joint_origin;
    storeMatrix(origin.linear(), s.rotation);
    storeVector(origin.translation(), s.translation);
    s.permutation = l.parent >= 0 && l.origin_is_permutation;
    for (int k = 0; k < 3; ++k) {
      s.perm_axis[k] = l.origin_axis[static_cast<std::size_t>(k)];
      s.perm_negate[k] = l.origin_sign[static_cast<std::size_t>(k)] < 0.0;
    }
    s.z_axis = l.axis.z() == 1.0;
    if (!s.z_axis) {
      const Eigen::Vector3d a = l.axis.normalized();
      const Eigen::Matrix3d aa = a * a.transpose();
      Eigen::Matrix3d cross;
      cross << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
      storeMatrix(aa, s.axis_a);
      storeMatrix(Eigen::Matrix3d(Eigen::Matrix3d::Identity() - aa), s.axis_b);
      storeMatrix(cross, s.axis_c);
    }
    m.links.push_back(s);
  }

  for (const WorldShape& w : c.fixed_world) {
    const Pose pose = c.base * w.pose;
    if (!pose.linear().isIdentity(1e-9))
      throw InputError("SphereChecker", w.name, "is turned in the world frame; only axis-aligned objects are supported");
    SphereObject o;
    o.cylinder = w.primitive.type == Geometry::Type::Cylinder;
    if (w.primitive.type == Geometry::Type::Sphere)
      throw InputError("SphereChecker", w.name, "is a sphere; world objects must be boxes or cylinders");
    o.clustered = w.id.kind == ObjectId::Kind::Block;
    storeVector(pose.translation(), o.centre);
    storeVector(halfExtent(w.primitive), o.half);
    o.padding = static_cast<float>(w.padding + kMargin);
    m.objects.push_back(o);
  }

  // A shape of the arm no joint moves (the pedestal) stands where the world does: its self pairs are tested as
  // world pairs, the moving shape's spheres against it exactly, where it is an axis-aligned box, an upright
  // cylinder or a sphere in the world frame. A self pair tests both shapes' spheres, the world pair one side's,
  // at a fraction of the cost: the pedestal's pairs were over half of the self tests of a free state.
  std::vector<int> fixed_object(c.moving.size(), -1);  // the object standing for moving[i], if any
  for (std::size_t i = 0; i < c.moving.size(); ++i) {
    const MovingShape& ms = c.moving[i];
    const Link& l = robot.links()[static_cast<std::size_t>(ms.frame)];
    if (!ms.fixed || l.parent >= 0 || l.joint >= 0) continue;
    const Pose pose = c.base * l.joint_origin * ms.origin;
    const bool sphere = ms.primitive.type == Geometry::Type::Sphere;
    const bool cylinder = ms.primitive.type == Geometry::Type::Cylinder;
    const bool aligned = sphere || pose.linear().isIdentity(1e-9) ||
                         (cylinder && std::abs(std::abs(pose.linear()(2, 2)) - 1.0) <= 1e-9);
    if (!aligned) continue;
    SphereObject o;
    o.cylinder = cylinder;
    o.robot = true;
    storeVector(pose.translation(), o.centre);
    if (sphere) o.rounding = static_cast<float>(ms.primitive.size.x());
    else storeVector(halfExtent(ms.primitive), o.half);
    o.padding = static_cast<float>(c.self_padding + kMargin);
    fixed_object[i] = static_cast<int>(m.objects.size());
    m.objects.push_back(o);
  }
  const auto standsFor = [&](const ShapePair& p) { return fixed_object[p.a] >= 0 || fixed_object[p.b] >= 0; };

  std::size_t pair = 0;
  for (std::size_t i = 0; i < c.moving.size(); ++i) {
    const MovingShape& ms = c.moving[i];
    SphereShape s;
    s.frame = ms.frame;
    storeVector(ms.origin.translation(), s.centre);
    s.sphere_begin = static_cast<std::uint32_t>(m.spheres.size());
    const std::vector<collision_detail::CoverSphere> cover = collision_detail::sphereCover(ms.primitive);
    for (const collision_detail::CoverSphere& b : cover) {
      Sphere sp;
      storeVector(Eigen::Vector3d(ms.origin * b.centre), sp.centre);
      sp.radius = static_cast<float>(b.radius);
      m.spheres.push_back(sp);
    }
    s.sphere_end = static_cast<std::uint32_t>(m.spheres.size());
    s.group_begin = static_cast<std::uint32_t>(m.groups.size());
    {
      const std::uint32_t n = s.sphere_end - s.sphere_begin, count = (n + kGroupSize - 1) / kGroupSize;
      for (std::uint32_t g = 0; g < count; ++g) {
        SphereGroup group;
        group.begin = s.sphere_begin + g * n / count;
        group.end = s.sphere_begin + (g + 1) * n / count;
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
        for (std::uint32_t i = group.begin; i < group.end; ++i) {
          const Eigen::Vector3d c = ms.origin * cover[i - s.sphere_begin].centre;
          lo = lo.cwiseMin(c);
          hi = hi.cwiseMax(c);
        }
        const Eigen::Vector3d centre = 0.5 * (lo + hi);
        double radius = 0.0;
        for (std::uint32_t i = group.begin; i < group.end; ++i)
          radius = std::max(radius, (ms.origin * cover[i - s.sphere_begin].centre - centre).norm() +
                                        cover[i - s.sphere_begin].radius);
        storeVector(centre, group.centre);
        group.radius = static_cast<float>(radius + kRounding);
        m.groups.push_back(group);
      }
    }
    s.group_end = static_cast<std::uint32_t>(m.groups.size());
    s.bound = static_cast<float>(collision_detail::coverBound(cover) + kRounding);
    s.exact.cylinder = ms.primitive.type == Geometry::Type::Cylinder;
    if (ms.primitive.type == Geometry::Type::Sphere) s.exact.rounding = static_cast<float>(ms.primitive.size.x());
    else storeVector(halfExtent(ms.primitive), s.exact.half);
    storeVector(halfExtent(ms.primitive) + Eigen::Vector3d::Constant(kRounding), s.box_half);
    {
      // The thinnest half edge is the radius; slid along the longest axis to its ends less that radius, the
      // sphere stays inside a box, and inside a cylinder either way up (halfExtent gives it radius, radius,
      // half length).
      const Eigen::Vector3d half = halfExtent(ms.primitive);
      Eigen::Index longest = 0;
      half.maxCoeff(&longest);
      s.inner_radius = static_cast<float>(half.minCoeff());
      s.inner_offset = static_cast<float>(half[longest] - half.minCoeff());
      s.inner_axis = static_cast<int>(longest);
    }
    for (std::size_t j = 0; j < kDof; ++j) s.reach[j] = ms.reach[j];
    s.turned = ms.origin_turned;
    storeMatrix(ms.origin.linear(), s.rotation);
    s.world_begin = static_cast<std::uint32_t>(m.world.size());
    for (const ShapePair& p : c.self_pairs) {  // first: the blocks, clustered, must come last
      if (p.a == i && fixed_object[p.b] >= 0) m.world.push_back(static_cast<std::uint16_t>(fixed_object[p.b]));
      if (p.b == i && fixed_object[p.a] >= 0) m.world.push_back(static_cast<std::uint16_t>(fixed_object[p.a]));
    }
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    const std::optional<collision_detail::RevolutionSweep> sweep = trunkSweep(robot.links(), c.base, ms, s.bound);
    for (; pair < c.world_pairs.size() && c.world_pairs[pair].a == i; ++pair) {
      const std::uint16_t k = c.world_pairs[pair].b;
      const WorldShape& w = c.fixed_world[k];
      // A pair the shape cannot reach at any angle of its one joint: no sphere of it could ever touch the object.
      if (sweep && collision_detail::sweepApart(*sweep, m.objects[k].cylinder, (c.base * w.pose).translation(),
                                                halfExtent(w.primitive), w.padding + kMargin + kRounding))
        continue;
      m.world.push_back(k);
      if (!m.objects[k].clustered) continue;
      const Eigen::Vector3d centre = (c.base * w.pose).translation();
      const Eigen::Vector3d half = halfExtent(w.primitive) + Eigen::Vector3d::Constant(w.padding + kMargin + kRounding);
      lo = lo.cwiseMin(centre - half);
      hi = hi.cwiseMax(centre + half);
      s.has_cluster = true;
    }
    s.world_end = static_cast<std::uint32_t>(m.world.size());
    if (s.has_cluster) {
      storeVector(Eigen::Vector3d(0.5 * (lo + hi)), s.cluster.centre);
      storeVector(Eigen::Vector3d(0.5 * (hi - lo)), s.cluster.half);
    }
    m.shapes.push_back(s);
  }
  if (pair != c.world_pairs.size()) throw InputError("SphereChecker", "world pairs", "are not grouped by shape");
  m.world_order.resize(m.shapes.size());
  std::iota(m.world_order.begin(), m.world_order.end(), std::uint8_t{0});
  std::stable_sort(m.world_order.begin(), m.world_order.end(),
                   [&](std::uint8_t a, std::uint8_t b) { return m.shapes[a].bound > m.shapes[b].bound; });
  // The kernel stops at a shape's first clustered object its cluster rules out: those must come last.
  for (const SphereShape& s : m.shapes)
    for (std::uint32_t k = s.world_begin; k + 1 < s.world_end; ++k)
      if (m.objects[m.world[k]].clustered && !m.objects[m.world[k + 1]].clustered)
        throw std::logic_error("SphereChecker: the blocks must be the last world objects of each shape");
  for (const ShapePair& p : c.self_pairs) {
    if (standsFor(p)) continue;
    SelfPair s;
    const bool a_spheres = m.shapes[p.a].bound <= m.shapes[p.b].bound;
    s.spheres = a_spheres ? p.a : p.b;
    s.exact = a_spheres ? p.b : p.a;
    s.padding = static_cast<float>(c.self_padding + kMargin);
    // A pair that one joint alone turns is decided by its table wherever it calls the cell apart.
    const checker_detail::SelfPairTable& table = c.self_tables[static_cast<std::size_t>(&p - c.self_pairs.data())];
    if (table.table) {
      s.apart = table.table->apart.data();
      s.joint = static_cast<std::uint16_t>(table.joint);
      m.tables.push_back(table.table);
      s.run = table.table->run.data();
    }
    const checker_detail::SelfPairMotion& motion = c.self_motion[static_cast<std::size_t>(&p - c.self_pairs.data())];
    for (std::size_t j = 0; j < kDof; ++j) s.reach[j] = motion.reach[j];
    m.self.push_back(s);
  }

  if (kernel == Kernel::Auto) kernel = autoKernel();
  if (kernel == Kernel::Avx2 && !avx2Supported())
    throw InputError("SphereChecker", "kernel", "is AVX2, which this CPU does not support");
  if (kernel == Kernel::Avx512 && !avx512Supported())
    throw InputError("SphereChecker", "kernel", "is AVX-512, which this CPU does not support");
  impl_->kernel = kernel;
  const auto use = [this](std::size_t lanes, BatchKernel run, FindKernel find, CertainKernel certain, GrownKernel grown) {
    impl_->lanes = lanes;
    impl_->run = run;
    impl_->find = find;
    impl_->certain = certain;
    impl_->grown = grown;
  };
  if (kernel == Kernel::Avx512)
    use(avx2::W, &avx512::validBatchWide, &avx2::findCollision, &avx512::certainBatchWide, &avx512::grownBatchWide);
  else if (kernel == Kernel::Avx2)
    use(avx2::W, &avx2::validBatch, &avx2::findCollision, &avx2::certainBatch, &avx2::grownBatch);
  else
    use(scalar::W, &scalar::validBatch, &scalar::findCollision, &scalar::certainBatch, &scalar::grownBatch);
}

SphereChecker::SphereChecker(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

SphereChecker SphereChecker::inflated(double delta) const {
  auto impl = std::make_unique<Impl>(*impl_);
  SphereModel& m = impl->model;
  if (!(std::isfinite(delta) && delta >= 0.0))
    throw InputError("SphereChecker", "inflated", "delta is " + std::to_string(delta) + "; expected a distance >= 0");
  // Rounded up, so that the float paddings grow by no less than delta.
  const float d = std::nextafter(static_cast<float>(delta), std::numeric_limits<float>::infinity());
  m.inflation += d;
  for (SphereObject& o : m.objects) o.padding += o.robot ? 2.0f * d : d;  // the pedestal grows as the arm does
  for (SphereShape& s : m.shapes)
    for (float& h : s.cluster.half) h += d;
  for (SelfPair& p : m.self) {
    p.padding += 2.0f * d;
    p.apart = nullptr;
    p.run = nullptr;
  }
  return SphereChecker(std::move(impl));
}

void SphereChecker::coverBatch(const JointVector* qs, std::size_t count, const JointVector& dq, double fraction,
                               bool* free) const {
  const SphereModel& m = impl_->model;
  bool usable = !impl_->static_collision && m.self.size() <= kMaxGrownPairs && std::isfinite(fraction) &&
                fraction >= 0.0;
  for (const double v : dq) usable &= std::isfinite(v);
  if (!usable) {
    std::fill(free, free + count, false);
    return;
  }
  // How far a stretch of `fraction` of dq can move each shape, and close each pair: rounded up into floats.
  const auto reach = [&](const double* per_joint) {
    double r = 0.0;
    for (std::size_t j = 0; j < kDof; ++j) r += std::abs(dq[j]) * per_joint[j];
    // Inline, not std::nextafter: one a shape and a self pair each batch, and the libm call was 1.7 % of a planner
    // run's instructions.
    return detail::nextFloatUp(static_cast<float>(r * fraction));
  };
  Growth grow;
  for (std::size_t i = 0; i < m.shapes.size(); ++i) grow.shape[i] = reach(m.shapes[i].reach);
  for (std::size_t k = 0; k < m.self.size(); ++k) {
    grow.pair[k] = reach(m.self[k].reach);
    grow.angle[k] = std::abs(dq[m.self[k].joint]) * fraction;
  }
  impl_->grown(m, qs, count, grow, free);
}

SphereChecker::~SphereChecker() = default;
SphereChecker::SphereChecker(SphereChecker&&) noexcept = default;
SphereChecker& SphereChecker::operator=(SphereChecker&&) noexcept = default;

bool SphereChecker::isValid(const JointVector& q) const {
  bool valid = false;
  isValidBatch(&q, 1, &valid);
  return valid;
}

void SphereChecker::isValidBatch(const JointVector* qs, std::size_t count, bool* valid) const {
  if (impl_->static_collision) {
    std::fill(valid, valid + count, false);
    return;
  }
  impl_->run(impl_->model, qs, count, valid);
}

std::size_t SphereChecker::findCollision(const JointVector* qs, std::size_t count, bool* colliding,
                                        bool* certain) const {
  if (impl_->static_collision) {
    // The CollisionChecker calls every configuration colliding then.
    std::fill(colliding, colliding + std::min(count, lanes()), true);
    if (certain) std::fill(certain, certain + std::min(count, lanes()), true);
    return 0;
  }
  // An inflated model's contacts are not the checker's: none is certain.
  if (certain && impl_->model.inflation > 0.0f) {
    const std::size_t b = impl_->find(impl_->model, qs, count, colliding, nullptr);
    std::fill(certain + b, certain + std::min(b + lanes(), count), false);
    return b;
  }
  return impl_->find(impl_->model, qs, count, colliding, certain);
}

void SphereChecker::certainBatch(const JointVector* qs, std::size_t count, bool* certain) const {
  if (impl_->static_collision) {
    std::fill(certain, certain + count, true);  // the CollisionChecker calls every configuration colliding
    return;
  }
  // An inflated model's contacts are not the checker's: none is certain.
  if (impl_->model.inflation > 0.0f) {
    std::fill(certain, certain + count, false);
    return;
  }
  impl_->certain(impl_->model, qs, count, certain);
}

SphereChecker::Kernel SphereChecker::kernel() const { return impl_->kernel; }
std::size_t SphereChecker::lanes() const { return impl_->lanes; }
std::size_t SphereChecker::sphereCount() const { return impl_->model.spheres.size(); }

}  // namespace puma_blocks
