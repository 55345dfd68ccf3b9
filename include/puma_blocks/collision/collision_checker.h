#pragma once
// Collision checking of the arm (and a held block) against itself and the world, with FCL underneath.
// FCL types stay in the .cpp files (pimpl), so this header is cheap to include and FCL-free.

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "puma_blocks/common/types.h"
#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/scenario/scenario.h"

namespace puma_blocks {

/// \brief Names one collision object: a robot link, the table, an obstacle, a block, or the held block.
struct ObjectId {
  enum class Kind { Link, Table, Obstacle, Block, HeldBlock };
  Kind kind = Kind::Link;
  int index = 0;  ///< link index, obstacle index or block index (unused for Table / HeldBlock)
  bool operator==(const ObjectId& o) const { return kind == o.kind && index == o.index; }
};

/// \brief The movable part of the world for one motion: where the blocks are and what is held.
struct WorldState {
  /// World positions of the block centres, indexed like Scenario::blocks. The held block's entry is ignored.
  std::vector<Eigen::Vector3d> block_positions;
  /// Index of the block attached to the tool, or -1. It is checked against the world and the arm,
  /// never against the fingers and gripper palm holding it.
  int held_block = -1;
  /// Pose of the held block's centre in the `tool` frame.
  Pose held_in_tool = Pose::Identity();
  /// Pairs allowed to touch in this motion (e.g. the fingers with the block being grasped, the held block with
  /// the block or table it is set down on). Order within a pair does not matter.
  std::vector<std::pair<ObjectId, ObjectId>> allowed_contacts;

  /// The blocks where the scenario has them, nothing held, no allowed contacts.
  static WorldState initial(const Scenario& scenario);
};

/// \brief One colliding pair, named for reports ("link3", "wall", "table", "block:red", "held:red").
struct CollisionPair {
  std::string first, second;
};

/// \brief Full report of one configuration (for `check` and failure messages; allocates).
struct CollisionReport {
  bool valid = true;              ///< no collision (self or world) and within joint limits
  bool within_limits = true;
  std::vector<CollisionPair> pairs;
  double clearance = 0.0;         ///< min distance arm+held block to world objects, metres (0 if colliding)
  std::string nearest_robot, nearest_world;  ///< the pair realising the clearance
};

/// \brief Which link pairs are never checked against each other (adjacent, or never in contact within limits).
struct SelfCollisionMatrix {
  std::vector<std::pair<std::string, std::string>> disabled;  ///< link names
  /// Where the matrix was read from ("" when built in code); names it in error messages.
  std::string source;
  /// The robot the file is for (the SRDF's `<robot name>`; "" when built in code or not named).
  std::string robot;
  /// Reads an SRDF (MoveIt's semantic robot description): its `<disable_collisions link1= link2= reason=/>`
  /// elements, reason one of Adjacent, Never, Always, Default, User; the other SRDF elements are left alone.
  /// \throws InputError naming the file, the element (`disable_collisions[3]`, with its line) and what was expected.
  static SelfCollisionMatrix load(const std::string& path);
  /// As load(path), from the text of an SRDF; `source` names it in error messages.
  static SelfCollisionMatrix fromSrdfString(const std::string& text, const std::string& source);
  /// As load(path), then validate(robot).
  static SelfCollisionMatrix load(const std::string& path, const RobotModel& robot);
  /// The shipped matrix for the Puma 560 (config/puma560.srdf).
  static std::string defaultPath();
  /// Checks that the file is for `robot` (its name) and that every link named exists in it.
  /// \throws InputError (`SOURCE: disable_collisions[i]: unknown link`).
  void validate(const RobotModel& robot) const;
};

/// \brief One primitive pair as the checker hands it to FCL's narrow phase (benchmarks and tests; allocates).
struct PrimitivePair {
  Geometry first, second;            ///< type and size of each primitive; `origin` = its pose in the world frame
  std::string first_name, second_name;  ///< object names as in CollisionPair
  bool intersecting = false;         ///< the narrow phase's answer
};

/// \brief How a CollisionChecker tests its pairs.
struct CollisionOptions {
  /// Safety margin, metres (finite, >= 0). Every checked pair counts as colliding when its shapes come closer
  /// than this: each world object is inflated by `padding` against the arm and the held block, and one shape
  /// of each self pair is inflated by `padding` (boxes grow by 2*padding per edge, cylinders by padding in
  /// radius and 2*padding in length, spheres by padding; a box's corners make this slightly conservative).
  /// Allowed contacts stay allowed. 0 tests the shapes as they are.
  double padding = 0.0;
  /// World objects padded by another amount than `padding` (finite, >= 0): e.g. the block a transfer ends
  /// above, which the fingers come closer to than a safety margin would allow.
  std::vector<std::pair<ObjectId, double>> object_padding;
  /// Padding of the self pairs instead of `padding` (finite, >= 0); negative: `padding`.
  double self_padding = -1.0;
};

/// \brief What the checker needs of a scene: where the arm stands, and the shapes of the table, the obstacles and
/// the blocks (where the blocks are is the WorldState's). Nothing of the task (goal, planning settings, queries).
struct SceneGeometry {
  Pose base = Pose::Identity();  ///< the arm's base frame in the world (Scenario::basePose)
  Box table;                     ///< the table top; a zero size: no table
  std::vector<Obstacle> obstacles;               ///< fixed obstacles, world frame
  double block_radius = 0.0;                      ///< m, every block alike (upright cylinders)
  double block_height = 0.0;                      ///< m
  std::vector<std::string> block_names;           ///< indexed like WorldState::block_positions

  /// The geometry of `scenario`.
  static SceneGeometry of(const Scenario& scenario);
};

/// \brief Collision checker for one scene and one WorldState. Immutable after construction.
///
/// Thread safety: all const member functions may be called concurrently from several threads
/// (per-call scratch lives on the stack). isValid() performs no heap allocation.
class CollisionChecker {
 public:
  /// \throws InputError when `world` does not fit `scene` (block count, held block) or options are out of range
  /// (a negative or non-finite padding).
  CollisionChecker(std::shared_ptr<const RobotModel> robot, SceneGeometry scene, const WorldState& world,
                   const SelfCollisionMatrix& self_collision, const CollisionOptions& options = {});
  /// The same on the geometry of `scenario` (SceneGeometry::of).
  CollisionChecker(std::shared_ptr<const RobotModel> robot, const Scenario& scenario, const WorldState& world,
                   const SelfCollisionMatrix& self_collision);
  /// As above, with options (padding).
  CollisionChecker(std::shared_ptr<const RobotModel> robot, const Scenario& scenario, const WorldState& world,
                   const SelfCollisionMatrix& self_collision, const CollisionOptions& options);
  ~CollisionChecker();
  CollisionChecker(CollisionChecker&&) noexcept;
  CollisionChecker& operator=(CollisionChecker&&) noexcept;

  /// True when the configuration is free of self and world collisions (joint limits are not checked here;
  /// a non-finite q is invalid). Tests the link pairs the SelfCollisionMatrix leaves enabled and every moving
  /// primitive against every world object, minus WorldState::allowed_contacts; the held block is not tested
  /// against the links fixed at or below the flange (gripper, fingers). Self pairs that no joint or one joint
  /// alone turns against each other, and that provably never come within the self padding over a whole turn of
  /// it (distances at the ends of 2048 cells of the angle, bounded between them by the farthest point's speed),
  /// are left out: the wrist cylinder against the forearm. Thread safe; no heap allocation.
  bool isValid(const JointVector& q) const;
  /// Smallest distance between the arm (and held block) and the world objects (table, obstacles, blocks),
  /// metres, computed with FCL's GST_INDEP solver, less the padding; 0 when in collision (isValid(q) false). Pairs in
  /// WorldState::allowed_contacts are left out, and so are links no joint moves (the pedestal: a constant);
  /// +infinity when the world is empty. Thread safe; allocation-free.
  double clearance(const JointVector& q) const;
  /// min(clearance(q), at_most), faster when the clearance is larger (pairs that cannot come below `at_most`
  /// are not measured): for a running minimum over many configurations.
  double clearance(const JointVector& q, double at_most) const;
  /// A distance D (metres) such that, if no point of the arm or held block moves more than D from where it is
  /// at q, the configuration stays valid (as isValid() judges it, padding included). A cheap lower bound, not
  /// the clearance: each robot shape is covered by a few balls (a chain along its longest axis) whose distance
  /// to the exact (padded) world shapes bounds the world pairs, and half of the gap between the balls of a self
  /// pair bounds that pair (both sides move). 0 when q is invalid, not finite, or the bound cannot tell.
  /// Pairs not checked (self-collision matrix, allowed contacts) do not count. Thread safe; no heap allocation.
  double safeDisplacement(const JointVector& q) const;
  /// For the straight joint motion q + s * dq: a fraction S such that every configuration with
  /// -S <= s <= S is valid as isValid() judges it (padding included; the bound depends on |dq| only, so it holds
  /// both ways); +infinity when nothing moves toward anything checked; 0 when q is invalid, not finite, or the
  /// bound cannot tell. `enough`: a bound this large is all the caller needs; the result is then min(S, enough),
  /// found faster (pairs that cannot bring it below `enough` are not refined). Sharper than
  /// safeDisplacement() for a given motion: each shape's speed is bounded by its own joint reach (a link is
  /// moved only by the joints before it), and a self pair closes only as fast as the joints that move one of
  /// the two shapes relative to the other (wrist links barely approach each other while the shoulder turns).
  /// The motion validator's conservative advancement uses it. Thread safe; no heap allocation.
  double safeMotionFraction(const JointVector& q, const JointVector& dq,
                            double enough = std::numeric_limits<double>::infinity()) const;
  /// Everything about one configuration: every colliding pair (one entry per pair of objects), clearance,
  /// limits. When the arm touches the world the nearest pair is its first world collision. Allocates.
  CollisionReport report(const JointVector& q) const;

  /// For each joint j, an upper bound (metres) on the distance from joint j's axis to any point of the
  /// geometry it moves (links beyond it and the held block). A joint step dq moves no point more than
  /// sum_j |dq_j| * reach[j]; the motion validator derives its resolution from this.
  /// Computed from the geometry, for any values of the later joints (limits ignored): each primitive's
  /// bounding ball is carried up the chain; a fixed joint moves it rigidly, a revolute joint's full turn
  /// replaces it by the ball about the foot of its centre on that joint's axis, radius grown by the centre's
  /// distance from the axis; at joint j the reach is the centre's distance from j's axis plus the radius.
  const std::array<double, kDof>& jointReach() const;

  const RobotModel& robot() const;
  const SceneGeometry& scene() const;
  const WorldState& world() const;
  /// The padding this checker tests with, metres.
  double padding() const;
  /// World pose of the base frame.
  const Pose& basePose() const;

  /// Which primitive pairs reach the narrow phase.
  enum class PairSelection {
    AsIsValid,  ///< exactly the pairs isValid(q) tests with FCL, in its order, up to its first hit
    All         ///< every pair the checker is set up to test (after the self-collision matrix and allowed
                ///< contacts, before the bounding-sphere broad phase), each tested
  };
  /// The primitive pairs tested with FCL for `q`, with their world poses and answers (for benchmarks
  /// comparing the checker with bare FCL calls, and tests). Allocates.
  std::vector<PrimitivePair> narrowPhasePairs(const JointVector& q, PairSelection selection) const;

 private:
  friend class SphereChecker;  // builds its sphere model from the same scene (sphere_checker.h)
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace puma_blocks
