#include "puma_blocks/model/forward_kinematics.h"

#include <algorithm>
#include <cmath>

#include "fast_math.h"

namespace puma_blocks {

namespace {

// Rotation about z applied on the right: R * Rz(q), without forming Rz.
template <typename Block>
inline void rotateAboutZ(Block&& r, double c, double s) {
  const Eigen::Vector3d x = r.col(0);
  const Eigen::Vector3d y = r.col(1);
  r.col(0) = c * x + s * y;
  r.col(1) = c * y - s * x;
}

// A1(q1)...A6(q6) with A_j = Rz(q_j) Tz(d_j) Tx(a_j) Rx(alpha_j), kept as the three axes and origin of the
// running frame: each step turns x, y about z, moves along the old z and the new x, then turns y, z about
// x. About 60 multiplications and six inline sin/cos pairs; no 3x3 products: out-of-line sincos calls and 3x3
// products made the straightforward version several times slower (benchmarks/README.md, tuning history).
Pose chainProduct(const std::array<DhRow, kDof>& dh, const std::array<DhTwist, kDof>& twist, const JointVector& q) {
  Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  double sq[kDof], cq[kDof];
  detail::fastSinCosN<kDof>(q.data(), sq, cq);
  for (std::size_t j = 0; j < kDof; ++j) {
    const double st = sq[j], ct = cq[j];
    const double ca = twist[j].cos_alpha, sa = twist[j].sin_alpha;
    const Eigen::Vector3d xr = ct * x + st * y;
    const Eigen::Vector3d yr = ct * y - st * x;
    p += dh[j].d * z + dh[j].a * xr;
    x = xr;
    // The product is a chain of dependent steps, so its latency is the cost: twists of 0 and +/-pi/2 (all of
    // the Puma's; RobotModel stores them exactly) only permute axes, which saves a multiply-add per step.
    if (ca == 0.0 && sa == 1.0) {
      y = z;
      z = -yr;
    } else if (ca == 0.0 && sa == -1.0) {
      y = -z;
      z = yr;
    } else if (ca == 1.0 && sa == 0.0) {
      y = yr;
    } else {
      const Eigen::Vector3d z_old = z;
      y = ca * yr + sa * z_old;
      z = ca * z_old - sa * yr;
    }
  }
  Pose t;
  t.matrix() << x.x(), y.x(), z.x(), p.x(),
                x.y(), y.y(), z.y(), p.y(),
                x.z(), y.z(), z.z(), p.z(),
                0.0, 0.0, 0.0, 1.0;
  return t;
}

}  // namespace

void computeLinkPoses(const RobotModel& model, const JointVector& q, LinkPoses& out) {
  computeLinkPoses(model, q, out, model.links().size());
}

void computeLinkPoses(const RobotModel& model, const JointVector& q, LinkPoses& out, std::size_t link_count) {
  computeLinkPoses(model, q, out.pose.data(), link_count);
}

void computeLinkPoses(const RobotModel& model, const JointVector& q, Pose* poses, std::size_t link_count) {
  const auto& links = model.links();
  const std::size_t n = std::min(link_count, links.size());
  // All six sin/cos at once (vectorised), off the chain's critical path.
  double sq[kDof], cq[kDof];
  detail::fastSinCosN<kDof>(q.data(), sq, cq);
  for (std::size_t i = 0; i < n; ++i) {
    const Link& link = links[i];
    Pose& pose = poses[i];
    if (link.parent < 0) {
      pose = link.joint_origin;
    } else if (link.origin_is_permutation) {
      const Pose& parent = poses[static_cast<std::size_t>(link.parent)];
      pose.translation() = parent.translation() + parent.linear() * link.joint_origin.translation();
      for (int c = 0; c < 3; ++c)
        pose.linear().col(c) = link.origin_sign[static_cast<std::size_t>(c)] *
                               parent.linear().col(link.origin_axis[static_cast<std::size_t>(c)]);
    } else {
      pose = poses[static_cast<std::size_t>(link.parent)] * link.joint_origin;
    }
    if (link.joint < 0) continue;
    const auto j = static_cast<std::size_t>(link.joint);
    if (link.axis.z() == 1.0) {
      rotateAboutZ(pose.linear(), cq[j], sq[j]);
    } else {
      pose.linear() = pose.linear() * Eigen::AngleAxisd(q[j], link.axis).toRotationMatrix();
    }
  }
}

Pose dhProduct(const std::array<DhRow, kDof>& dh, const JointVector& q) {
  std::array<DhTwist, kDof> twist;
  for (std::size_t j = 0; j < kDof; ++j) twist[j] = DhTwist{std::cos(dh[j].alpha), std::sin(dh[j].alpha)};
  return chainProduct(dh, twist, q);
}

Pose flangePose(const RobotModel& model, const JointVector& q) { return chainProduct(model.dh(), model.dhTwist(), q); }

}  // namespace puma_blocks
