#pragma once
// Self pairs that one joint alone turns against each other, answered by a table over that joint's angle.
//
// Along the Puma's wrist a pair of shapes often moves relative to each other with one joint only: the tool disc
// (link 6) against the wrist housing (link 4) turns with joint 5 alone, since joint 6 spins the disc about its
// own axis and leaves the space it fills unchanged. Their distance is then a function of one angle, and since
// no point of the moving shape runs faster than its reach from that joint's axis, the distance at two angles
// bounds it everywhere between them. A table of the cells of that angle over which the pair is certainly apart
// replaces the sphere test there: it costs a lookup, and it is exact to within a cell where the spheres
// (sticking out of the disc) raise false alarms.
// Private to src/collision.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "checker_impl.h"

namespace puma_blocks::checker_detail {

/// Added to the self padding where a table decides a pair: covers libccd's tolerance (1e-6 m) in the narrow
/// phase it stands in for, and equals SphereChecker::kMargin.
constexpr double kTableMargin = 5e-5;

/// The angles of one joint, -pi .. pi, cut into kCells equal cells, and the cells over which a pair of shapes is
/// certainly farther apart than a clearance.
struct JointAngleTable {
  static constexpr std::uint32_t kCells = 2048;
  /// apart[c] = 1: over the whole of cell c (its ends included) the pair is farther apart than the clearance.
  std::vector<std::uint8_t> apart;
  /// run[c]: how many cells in a row from c upwards (wrapping at pi) are apart; kCells when all are.
  std::vector<std::uint16_t> run;
  /// Distance computations it took (FCL's).
  std::size_t evaluations = 0;

  /// The cell of angle q (any finite q with |q| <= 1e4: turns are taken off in double precision). A q within
  /// 1e-12 rad of a cell's end may land in the neighbouring cell: the table's clearance covers that.
  static std::uint32_t cell(double q) {
    // Nearest whole turn by the 1.5 * 2^52 rounding trick (exact for |q| <= 1e4): plain double arithmetic, so
    // that both sphere kernels compute the same cell, without a libm call.
    constexpr double kPi = 3.14159265358979323846, kTwoPi = 2.0 * kPi, kRound = 6755399441055744.0;
    const double turns = (q * (1.0 / kTwoPi) + kRound) - kRound;
    const double t = (q - turns * kTwoPi + kPi) * (kCells / kTwoPi);
    if (!(t > 0.0)) return 0;
    const auto c = static_cast<std::uint32_t>(t);
    return c < kCells ? c : kCells - 1;
  }
  /// Whether every cell is apart (the pair never comes near).
  bool always_apart = false;
};

/// What turns shape `b` against shape `a` (shapes of one arm, both moved by joints or fixed).
struct PairMotion {
  enum class Kind {
    Fixed,     ///< no joint: their relative pose never changes
    OneJoint,  ///< joint `joint` alone
    Several    ///< more than one joint, or shapes on different branches
  };
  Kind kind = Kind::Several;
  int joint = -1;
};

/// Bit j set when joint j changes where the two shapes are relative to each other: the joints between their
/// frames, less the last joint before a shape that it only spins about the shape's own axis of symmetry (a
/// cylinder on that axis, or a sphere centred on it), which leaves the space the shape fills as it is. Shapes
/// on different branches: every joint moving one and not the other.
unsigned turningJoints(const RobotModel& robot, const MovingShape& a, const MovingShape& b);

/// turningJoints as a PairMotion (Several for shapes on different branches).
PairMotion pairMotion(const RobotModel& robot, const MovingShape& a, const MovingShape& b);

/// The table of the pair's OneJoint motion: the cells where the distance between the shapes stays above
/// `clearance` (metres). Computed with FCL's distance at the cells' ends, refined from 32 cells down to kCells
/// only where the distance bound cannot yet decide; beyond the joint's limits (which planners do not sample) an
/// interval with an end in contact is not refined, and stays with the spheres. Tables are kept
/// for the process, keyed by what they depend on (the shapes, their relative pose at two angles, the limits and
/// the clearance), so checkers of the same arm share them; computing one takes under a millisecond. Thread safe.
std::shared_ptr<const JointAngleTable> jointAngleTable(const RobotModel& robot, const MovingShape& a,
                                                       const MovingShape& b, int joint, double clearance);

/// Whether a Fixed pair stays farther apart than `clearance` (one distance computation).
bool fixedPairApart(const RobotModel& robot, const MovingShape& a, const MovingShape& b, double clearance);

}  // namespace puma_blocks::checker_detail
