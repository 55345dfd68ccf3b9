#pragma once
// The arm, as read once from its URDF: an immutable description shared by every algorithm
// (kinematics, collision, planning). Algorithms take it by const reference; it holds no scratch data.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "puma_blocks/common/types.h"

namespace puma_blocks {

/// \brief A primitive shape in a link's frame (URDF collision or visual element).
struct Geometry {
  enum class Type { Box, Cylinder, Sphere };
  Type type = Type::Box;
  /// Box: full edge lengths (x, y, z). Cylinder: (radius, length, 0), axis = local z. Sphere: (radius, 0, 0). Metres.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  /// Pose of the shape in the link frame.
  Pose origin = Pose::Identity();
  /// RGBA colour (visual geometry only).
  Eigen::Vector4d rgba = Eigen::Vector4d(0.7, 0.7, 0.7, 1.0);
};

/// \brief One link of the tree, in topological order (a parent comes before its children).
struct Link {
  std::string name;
  int parent = -1;                      ///< index of the parent link; -1 for the root
  Pose joint_origin = Pose::Identity(); ///< parent link frame -> joint frame (URDF joint origin)
  int joint = -1;                       ///< index 0..5 of the actuated joint moving this link; -1 if fixed
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< joint axis in the joint frame (unit)
  /// Whether joint_origin's rotation is a signed axis permutation (to within 1e-12: DH twists of 0 and
  /// +/-pi/2, as all of the Puma's): its column c is then origin_sign[c] times unit axis origin_axis[c], and
  /// forward kinematics permutes columns instead of multiplying matrices.
  bool origin_is_permutation = false;
  std::array<int, 3> origin_axis{0, 1, 2};         ///< see origin_is_permutation
  std::array<double, 3> origin_sign{1.0, 1.0, 1.0};  ///< see origin_is_permutation
  std::vector<Geometry> collisions;
  std::vector<Geometry> visuals;
};

/// \brief One actuated (revolute) joint.
struct Joint {
  std::string name;
  double lower = 0.0, upper = 0.0;  ///< position limits, rad
  double velocity = 0.0;            ///< URDF velocity limit, rad/s
  double effort = 0.0;              ///< URDF effort limit, N m
  int link = -1;                    ///< index of the link it moves
};

/// \brief One row of the standard DH table: A = Rz(q) Tz(d) Tx(a) Rx(alpha).
struct DhRow {
  double d = 0.0, a = 0.0, alpha = 0.0;
};

/// \brief cos and sin of one DH row's alpha, computed once on load so forward kinematics needs no trig for them.
struct DhTwist {
  double cos_alpha = 1.0, sin_alpha = 0.0;
};

/// \brief The arm's kinematic and geometric model, built once from a URDF.
///
/// Requirements checked on load: a tree rooted at one link, exactly six revolute joints with limits on the
/// path from the root to the link `flange`, every other joint fixed, and links `flange` and `tool`
/// (the grasp point) present. The joint origins must have the standard-DH form
/// (xyz = (a, 0, d), rpy = (alpha, 0, 0), axis z) so that the closed-form inverse kinematics applies;
/// the DH table is derived from them. Immutable after construction, safe to share between threads.
class RobotModel {
 public:
  /// Maximum number of links supported by the allocation-free kinematics.
  static constexpr int kMaxLinks = 24;

  /// \brief Reads and checks a URDF file. \throws InputError naming the file and the problem.
  static RobotModel fromUrdfFile(const std::string& path);
  /// \brief Parses URDF text; `source` names it in error messages. \throws InputError.
  static RobotModel fromUrdfString(const std::string& xml, const std::string& source);

  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }
  const std::vector<Link>& links() const { return links_; }
  const std::array<Joint, kDof>& joints() const { return joints_; }
  const std::array<DhRow, kDof>& dh() const { return dh_; }
  /// cos and sin of dh()[j].alpha, computed on load; exact 0 and +/-1 when alpha is within 1e-15 of a
  /// multiple of pi/2 (forward kinematics then permutes axes instead of multiplying).
  const std::array<DhTwist, kDof>& dhTwist() const { return dh_twist_; }
  /// Index of a link by name, or -1.
  int linkIndex(const std::string& name) const;
  int flangeLink() const { return flange_; }
  int toolLink() const { return tool_; }
  /// Flange -> tool transform (fixed).
  const Pose& toolOffset() const { return tool_offset_; }
  /// Joint limits as vectors.
  JointVector lowerLimits() const;
  JointVector upperLimits() const;
  /// True if every joint value is finite and inside its limits (with `tolerance` rad of slack).
  bool withinLimits(const JointVector& q, double tolerance = 0.0) const;
  /// The joint index (0..5) that moves link `link` (or any ancestor), i.e. the last actuated joint on its path.
  int drivingJoint(int link) const;

 private:
  RobotModel() = default;
  std::string name_;
  std::string source_;
  std::vector<Link> links_;
  std::array<Joint, kDof> joints_{};
  std::array<DhRow, kDof> dh_{};
  std::array<DhTwist, kDof> dh_twist_{};
  int flange_ = -1;
  int tool_ = -1;
  Pose tool_offset_ = Pose::Identity();
  friend class RobotModelBuilder;
};

/// Path of the URDF shipped with the project (`puma560/puma560.urdf` under the source tree or install prefix).
std::string defaultUrdfPath();

}  // namespace puma_blocks
