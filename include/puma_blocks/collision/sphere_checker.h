#pragma once
// A vectorised, conservative validity check: the arm (and a held block) as spheres, tested W configurations at a
// time in structure-of-arrays form (8 floats per AVX2 register, 16 per AVX-512 one) against the world's boxes
// and cylinders and against each other. "Free" here implies free for the CollisionChecker it is built from; "colliding" may be a
// false alarm where the spheres stick out of a shape (callers confirm those with the exact checker).

#include <cstddef>
#include <memory>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/common/types.h"

namespace puma_blocks {

/// \brief Sphere-model validity checker built from a CollisionChecker. Immutable after construction.
///
/// It tests what the checker tests: the same robot, world objects (table, obstacles, blocks), held block, the
/// self pairs its SelfCollisionMatrix leaves enabled, minus its allowed contacts, with its paddings (each world
/// object's own, and the self padding). Every collision primitive is covered by spheres holding it
/// (collision_detail::sphereCover); a sphere is tested against the world objects exactly (sphere-box and
/// sphere-cylinder distance). A self pair tests the spheres of one shape (the one with the smaller bound)
/// against the other shape itself, exactly, in that shape's frame: only one side's spheres stick out, which
/// matters for the pairs that stay millimetres apart. Cheaper tests go first and gate the exact ones: a box
/// around the blocks; each shape's bounding sphere, then its box on the world's and on its own axes, against
/// each object's box; for a self pair, the bounding spheres, then the two boxes on their face normals; a
/// sphere per run of up to six neighbouring spheres. A self pair that one joint alone turns against each other
/// (the tool disc against the wrist housing) is answered from the CollisionChecker's table over that joint's
/// angle wherever the table calls the cell apart.
/// A self pair whose first side touches is tested the other way round too (the other shape's spheres against
/// the first shape): each test holds every real contact, so a pair collides only when both say so.
/// Computed in single precision with a margin (kMargin) added to every test, so that rounding never turns a
/// colliding configuration into a free one. World objects must be axis-aligned boxes or upright cylinders in
/// the world frame (as scenarios have them); other scenes throw InputError at construction.
///
/// Thread safety: const members may be called concurrently. isValid, isValidBatch, findCollision and coverBatch
/// allocate nothing.
class SphereChecker {
 public:
  /// Which kernel runs the batches.
  enum class Kernel {
    Auto,    ///< the widest the CPU has (checked once): Avx512, else Avx2, else Scalar
    Scalar,  ///< one configuration at a time, plain float arithmetic
    Avx2,    ///< eight configurations at a time; \throws InputError at construction when the CPU lacks AVX2
    /// sixteen at a time where a batch holds more than eight, the rest and the searches (findCollision) eight
    /// at a time as Avx2; \throws InputError at construction when the CPU lacks AVX-512 F and DQ
    Avx512
  };
  /// Added to every distance threshold, metres: covers float rounding of the forward kinematics and tests
  /// (well under 1e-5 m for the Puma's reach) and libccd's tolerance in the exact checker.
  static constexpr double kMargin = 5e-5;
  /// How deep an inner sphere must reach into a padded world object for findCollision to call the contact
  /// certain, metres: far beyond float rounding and libccd's tolerance, so that the exact checker agrees.
  static constexpr double kCertainDepth = 1e-3;

  explicit SphereChecker(const CollisionChecker& checker, Kernel kernel = Kernel::Auto);
  ~SphereChecker();
  SphereChecker(SphereChecker&&) noexcept;
  SphereChecker& operator=(SphereChecker&&) noexcept;

  /// False when some sphere touches something it is checked against (or the checker's fixed links collide
  /// with the world, or q is not finite, or some |q_j| > 1e4 rad); true implies CollisionChecker::isValid(q).
  /// Joint limits are not checked here, as in CollisionChecker::isValid. Allocation-free.
  bool isValid(const JointVector& q) const;
  /// valid[i] = isValid(qs[i]) for i < count, computed in batches of lanes() configurations. The answers do
  /// not depend on the kernel or on the batch a configuration shares. Allocation-free.
  void isValidBatch(const JointVector* qs, std::size_t count, bool* valid) const;

  /// A search for a colliding configuration that stops at the first it finds: batches of lanes() run in order,
  /// and the first with a colliding lane ends the search (and is itself cut short once one lane collides).
  /// Returns count when isValid(qs[i]) holds for every i. Otherwise returns b, the start of that batch (a
  /// multiple of lanes()): isValid holds for qs[0 .. b); for i in [b, min(b + lanes(), count)), colliding[i] is
  /// true for at least one i, and only where isValid(qs[i]) is false (the others of the batch are undecided).
  /// colliding[] is written in that range only. When `certain` is given, it is written in the same range: true
  /// only where CollisionChecker::isValid(qs[i]) is false too, because a sphere inside one of the arm's shapes
  /// (or the held block) reaches kCertainDepth into a world object grown by its padding; so a caller needs no
  /// exact check to reject those. Allocation-free.
  std::size_t findCollision(const JointVector* qs, std::size_t count, bool* colliding, bool* certain = nullptr) const;
  /// certain[i] (i < count): as findCollision's `certain` (a sphere inside one of the arm's shapes or the held block
  /// reaches kCertainDepth into a world object), but for every configuration: a screen of many candidates rejects
  /// those with a certain contact at one state without an exact check. False for a configuration that is not
  /// finite or too large. Computed in batches of lanes(); allocation-free.
  void certainBatch(const JointVector* qs, std::size_t count, bool* certain) const;
  /// This checker with every object's padding grown by `delta` metres and the self padding by 2 delta (the
  /// joint-angle tables left out): where it calls a configuration free, every configuration at which no point
  /// of the arm or the held block lies more than `delta` from where it is here is free.
  SphereChecker inflated(double delta) const;
  /// Whole stretches of one motion at once: free[i] true (i < count) only where every configuration
  /// qs[i] + t dq with |t| <= fraction is free as isValid judges it. Each shape's tests against the world are grown
  /// by how far such a stretch can move it (fraction times the sum over joints of |dq_j| times its reach from
  /// joint j's axis, the CollisionChecker's), each self pair's by how far it can close (the same over the joints
  /// turning one shape against the other), and a pair that one joint alone turns counts as apart only where its
  /// table calls apart every cell the stretch's angles of that joint fall in. Computed in batches of lanes();
  /// all false for non-finite input or a model with more than 256 self pairs. Allocation-free.
  void coverBatch(const JointVector* qs, std::size_t count, const JointVector& dq, double fraction, bool* free) const;
  /// The kernel in use (Scalar, Avx2 or Avx512).
  Kernel kernel() const;
  /// Configurations per batch of findCollision: 8 (AVX2 and AVX-512) or 1.
  std::size_t lanes() const;
  /// Whether this CPU runs the AVX2 kernel.
  static bool avx2Supported();
  /// Whether this CPU runs the AVX-512 kernel (AVX-512 F and DQ).
  static bool avx512Supported();
  /// The kernel Kernel::Auto picks on this CPU.
  static Kernel autoKernel();
  /// Spheres covering the arm and the held block (the bounding spheres not counted).
  std::size_t sphereCount() const;

 private:
  struct Impl;
  explicit SphereChecker(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace puma_blocks
