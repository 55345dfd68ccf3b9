// Closed-form inverse kinematics of the Puma 560, after Paul and Zhang (IJRR 5(2), 1986), derived here
// for the standard-DH table A_j = Rz(q_j) Tz(d_j) Tx(a_j) Rx(alpha_j) with
// alpha = (pi/2, 0, -pi/2, pi/2, -pi/2, 0) and a1 = d2 = a4 = d5 = a5 = a6 = 0.
//
// With that table the wrist centre (origin of frames 4 and 5; the flange is d6 further along its z) depends
// on q1..q3 only:
//   px = c1 x + s1 d3,  py = s1 x - c1 d3,  pz = d1 + y,
//   x = a2 c2 + a3 c23 - d4 s23,  y = a2 s2 + a3 s23 + d4 c23,
// and the wrist rotation is R36 = R03^T R = Rz(q4) Ry(-q5) Rz(q6).
// Branch conventions follow Corke's ikine560: "right" is x > 0 (q1 = atan2(py, px) + asin(d3 / r)),
// "up" puts the elbow above the shoulder-wrist line (q2 = atan2(pz, x) + psi for the right shoulder,
// - psi for the left), "noflip" is q4 = atan2(R36(1,2), R36(0,2)), which gives sin q5 <= 0.
// Every candidate is checked against the pose with flangePose before it is returned.

#include "puma_blocks/model/inverse_kinematics.h"

#include <algorithm>
#include <cmath>

#include "puma_blocks/common/input_error.h"
#include "puma_blocks/model/forward_kinematics.h"
#include "fast_math.h"

namespace puma_blocks {

std::string armName(int arm) {
  if (arm < 0 || arm > 3) return "";
  return std::string(arm & 1 ? "right" : "left") + (arm & 2 ? "-down" : "-up");
}

std::string IkBranch::name() const {
  std::string s = right_shoulder ? "right" : "left";
  s += elbow_down ? "-down" : "-up";
  s += wrist_flip ? "-flip" : "-noflip";
  return s;
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
// A pose this close (m) outside the reach of the shoulder or elbow is solved at the boundary; the
// final pose check decides whether the result is good enough.
constexpr double kReachSlack = 1e-10;
// |sin q5| below this is the wrist singularity: q4 and q6 are no longer separately determined.
// Fixing q5 = 0 there moves the flange orientation by at most this angle (rad).
constexpr double kWristSingular = 1e-10;
// Angles this close (rad) outside a joint limit (rounding of a value on the limit) are clamped onto it.
constexpr double kLimitSlack = 1e-10;
// A solution must reproduce the pose to this (m and rad); the math keeps errors near 1e-15.
constexpr double kPoseTolerance = 1e-9;
// The most 2*pi-equivalents kept for one joint angle (joint limits spanning more than four turns are cut).
constexpr int kMaxEquivalents = 4;

// The lengths the closed form needs, read from (and checked against) the model's DH table.
struct PumaDimensions {
  double d1, a2, a3, d3, d4, d6;
  double forearm;  // |(a3, d4)|: elbow axis to wrist centre
};

PumaDimensions pumaDimensions(const RobotModel& model) {
  static constexpr double kAlpha[kDof] = {kPi / 2, 0.0, -kPi / 2, kPi / 2, -kPi / 2, 0.0};
  const auto& dh = model.dh();
  for (std::size_t j = 0; j < kDof; ++j) {
    if (std::abs(dh[j].alpha - kAlpha[j]) > 1e-9)
      throw InputError(model.source(), "dh[" + std::to_string(j + 1) + "].alpha",
                       "is " + std::to_string(dh[j].alpha) + "; the closed-form inverse kinematics needs the Puma 560 "
                       "structure alpha = (pi/2, 0, -pi/2, pi/2, -pi/2, 0)");
  }
  const struct {
    const char* field;
    double value;
  } must_be_zero[] = {{"dh[1].a", dh[0].a}, {"dh[2].d", dh[1].d}, {"dh[4].a", dh[3].a},
                      {"dh[5].d", dh[4].d}, {"dh[5].a", dh[4].a}, {"dh[6].a", dh[5].a}};
  for (const auto& z : must_be_zero) {
    if (std::abs(z.value) > 1e-12)
      throw InputError(model.source(), z.field,
                       "is " + std::to_string(z.value) + "; the Puma 560 closed form needs it to be 0 (spherical wrist)");
  }
  PumaDimensions p{};
  p.d1 = dh[0].d;
  p.a2 = dh[1].a;
  p.a3 = dh[2].a;
  p.d3 = dh[2].d;
  p.d4 = dh[3].d;
  p.d6 = dh[5].d;
  p.forearm = std::sqrt(p.a3 * p.a3 + p.d4 * p.d4);
  if (!(p.a2 > 1e-9) || !(p.forearm > 1e-9))
    throw InputError(model.source(), "dh", "upper arm a2 and forearm (a3, d4) must have non-zero length");
  return p;
}

// Into [-pi, pi] for the sums of two angles in [-pi, pi] that occur here. Written as arithmetic on the
// comparisons: as branches they were mispredicted (the signs vary from pose to pose).
double wrapAngle(double a) {
  a -= kTwoPi * static_cast<double>(a > kPi);
  a += kTwoPi * static_cast<double>(a < -kPi);
  return a;
}

// One solution of joints 1..3 (the arm) with the cos/sin the wrist needs.
struct Arm {
  bool valid = false;
  double q1 = 0, q2 = 0, q3 = 0;
  double c1 = 1, s1 = 0, c23 = 1, s23 = 0;
};

// The four arm solutions for a wrist centre (px, py, pz) in the shoulder frame (pz measured from d1),
// indexed by shoulder | elbow << 1 like IkBranch::index(). Returns false if the centre is out of reach.
//
// Shoulder: px = c1 x + s1 d3, py = s1 x - c1 d3 with x = +/- sqrt(px^2 + py^2 - d3^2) (right: x > 0),
// so q1 = atan2(py, px) + atan2(d3, x). Arm plane: the wrist is at (x, pz) from the shoulder, at distance
// rho; the law of cosines gives K = rho cos(psi) = (rho^2 + a2^2 - L^2) / (2 a2), with psi the angle between
// the wrist line and the upper arm (L = |(a3, d4)|). Elbow up turns the upper arm by +psi for the right
// shoulder, -psi for the left. In the upper arm's frame the forearm is then (K - a2, -/+ rho sin(psi)):
// for the right shoulder up and the left shoulder down the minus sign, for the other two the plus.
bool solveArms(const PumaDimensions& dim, double px, double py, double pz, unsigned mask,
               const std::optional<JointVector>& ref, Arm (&arms)[4]) {
  const double r2 = px * px + py * py;
  double disc = r2 - dim.d3 * dim.d3;
  if (disc < 0.0) {
    if (std::sqrt(r2) < std::abs(dim.d3) - kReachSlack) return false;
    disc = 0.0;
  }
  const double rho2 = disc + pz * pz, rho = std::sqrt(rho2);
  if (rho > dim.a2 + dim.forearm + kReachSlack || rho < std::abs(dim.a2 - dim.forearm) - kReachSlack || rho < 1e-12)
    return false;
  const double sx = std::sqrt(disc);
  const double k = std::clamp((rho2 + dim.a2 * dim.a2 - dim.forearm * dim.forearm) / (2.0 * dim.a2), -rho, rho);
  const double h = std::sqrt(std::max(0.0, rho2 - k * k));  // rho sin(psi) >= 0
  const double psi = detail::fastAtan2(h, k);
  // The forearm (u, v) = (k - a2, -h) seen from the upper arm equals Rz(q3) (a3, d4).
  const double u = k - dim.a2;
  const double uv = std::sqrt(u * u + h * h) * dim.forearm;
  const double c3_minus = (u * dim.a3 - h * dim.d4) / uv, s3_minus = (-h * dim.a3 - u * dim.d4) / uv;
  const double q3_minus = detail::fastAtan2(s3_minus, c3_minus);
  const double c3_plus = (u * dim.a3 + h * dim.d4) / uv, s3_plus = (h * dim.a3 - u * dim.d4) / uv;
  const double q3_plus = detail::fastAtan2(s3_plus, c3_plus);
  const double phi = detail::fastAtan2(py, px);
  const double delta = detail::fastAtan2(dim.d3, sx);  // the left shoulder's is pi - delta
  const double beta_right = detail::fastAtan2(pz, sx);
  const double cos_psi = k / rho, sin_psi = h / rho;
  for (int shoulder = 0; shoulder < 2; ++shoulder) {
    const double x = shoulder == 1 ? sx : -sx;
    double q1, c1, s1;
    if (r2 < 1e-24) {
      // Wrist centre on the joint-1 axis (only possible with d3 = 0): q1 is free, keep the reference.
      q1 = ref && std::isfinite((*ref)[0]) ? std::remainder((*ref)[0], kTwoPi) : 0.0;
      detail::fastSinCos(q1, s1, c1);
    } else {
      q1 = wrapAngle(phi + (shoulder == 1 ? delta : kPi - delta));
      // (c1, s1) solves px = c1 x + s1 d3, py = s1 x - c1 d3; its norm is r2 (up to the reach slack).
      const double cn = x * px - dim.d3 * py, sn = dim.d3 * px + x * py;
      const double norm = std::sqrt(cn * cn + sn * sn);
      c1 = cn / norm;
      s1 = sn / norm;
    }
    // atan2(pz, -sx) = +/-pi - atan2(pz, sx).
    const double beta = shoulder == 1 ? beta_right : (std::signbit(pz) ? -kPi : kPi) - beta_right;
    const double cb = x / rho, sb = pz / rho;
    for (int elbow = 0; elbow < 2; ++elbow) {
      const int index = shoulder | (elbow << 1);
      if (!(mask & (0x11u << index))) continue;  // neither wrist of this arm is wanted
      const double sign = ((shoulder == 1) == (elbow == 0)) ? 1.0 : -1.0;
      Arm& arm = arms[index];
      arm.valid = true;
      arm.q1 = q1;
      arm.c1 = c1;
      arm.s1 = s1;
      arm.q2 = wrapAngle(beta + sign * psi);
      const double c2 = cb * cos_psi - sb * sign * sin_psi, s2 = sb * cos_psi + cb * sign * sin_psi;
      const double c3 = sign > 0 ? c3_minus : c3_plus, s3 = sign > 0 ? s3_minus : s3_plus;
      arm.q3 = sign > 0 ? q3_minus : q3_plus;
      arm.c23 = c2 * c3 - s2 * s3;
      arm.s23 = s2 * c3 + c2 * s3;
    }
  }
  return true;
}

// The wrist joints for one arm. With R36 = R03^T R = Rz(q4) Ry(-q5) Rz(q6), R36's third column is
// (-c4 s5, -s4 s5, c5). No flip (Corke's n4 = +1): q4 = atan2(R36(1,2), R36(0,2)), so sin q5 <= 0. q6 comes
// from Rz(q6) = Ry(q5) Rz(-q4) R36 applied to R36's first column, so it absorbs any rounding in q4 (which is
// ill-conditioned near the singularity) and the pose stays exact. `singular` is set when |sin q5| is below
// kWristSingular: then q4 is the reference's (inside joint 4's limits) or 0, and q5 = 0 (or pi).
void solveWrist(const Arm& arm, const Eigen::Matrix3d& r, const std::optional<JointVector>& ref, const Joint& joint4,
                double& q4, double& q5, double& q6, bool& singular) {
  // R36 = R03^T R with R03's columns x3 = (c1 c23, s1 c23, s23), y3 = (-s1, c1, 0), z3 = (-c1 s23, -s1 s23, c23).
  const auto column36 = [&](int c, double& x, double& y, double& z) {
    const double in_plane = arm.c1 * r(0, c) + arm.s1 * r(1, c);
    x = arm.c23 * in_plane + arm.s23 * r(2, c);
    y = -arm.s1 * r(0, c) + arm.c1 * r(1, c);
    z = -arm.s23 * in_plane + arm.c23 * r(2, c);
  };
  double ax, ay, az, nx, ny, nz;
  column36(2, ax, ay, az);
  column36(0, nx, ny, nz);
  const double s5_abs = std::sqrt(ax * ax + ay * ay);
  singular = s5_abs < kWristSingular;
  if (singular) {
    q4 = ref && std::isfinite((*ref)[3]) ? std::clamp((*ref)[3], joint4.lower, joint4.upper) : 0.0;
    double c4, s4;
    detail::fastSinCos(q4, s4, c4);
    const double c5 = az >= 0.0 ? 1.0 : -1.0;
    q5 = c5 > 0.0 ? 0.0 : kPi;
    q6 = detail::fastAtan2(-s4 * nx + c4 * ny, c5 * (c4 * nx + s4 * ny));
    return;
  }
  q4 = detail::fastAtan2(ay, ax);
  q5 = detail::fastAtan2(-s5_abs, az);
  // (c4, s4) = (ax, ay) / s5_abs and sin q5 = -s5_abs; both atan2 arguments are scaled by s5_abs.
  q6 = detail::fastAtan2(-ay * nx + ax * ny, az * (ax * nx + ay * ny) - s5_abs * s5_abs * nz);
}

// Position and orientation error of the flange at q against the target (m, rad).
bool reproduces(const RobotModel& model, const JointVector& q, const Pose& target) {
  const Pose fk = flangePose(model, q);
  if (!((fk.translation() - target.translation()).squaredNorm() <= kPoseTolerance * kPoseTolerance)) return false;
  // ||R1 - R2||_F = 2 sqrt(2) sin(theta / 2) for the angle theta of R1^T R2, so this bound allows
  // theta <= 2 asin(kPoseTolerance / 2), which is kPoseTolerance to within 1e-28 rad.
  constexpr double kMaxChord2 = 2.0 * kPoseTolerance * kPoseTolerance;
  return (fk.linear() - target.linear()).squaredNorm() <= kMaxChord2;
}

// The 2*pi-equivalents of `angle` inside the joint's limits (with kLimitSlack, clamped onto them),
// ascending; returns how many (at most kMaxEquivalents). This runs for every joint of every seed, so it is
// written without data-dependent branches for the usual case (angle in [-pi, pi], lower limit above -3 pi,
// at most two equivalents); library ceil/floor calls and 2 pi stepping loops cost several times more.
int equivalentsInLimits(double angle, const Joint& joint, double (&out)[kMaxEquivalents]) {
  if (!(std::abs(angle) <= kPi)) {
    if (!std::isfinite(angle)) return 0;
    angle = std::remainder(angle, kTwoPi);  // only a reference angle (singular cases) comes here
  }
  const double lower = joint.lower - kLimitSlack, upper = joint.upper + kLimitSlack;
  double v = angle;
  if (lower < -3.0 * kPi) {
    while (v - kTwoPi >= lower) v -= kTwoPi;  // limits of more than a turn below -pi
  } else {
    v -= kTwoPi * static_cast<double>(v - kTwoPi >= lower);
  }
  v += kTwoPi * static_cast<double>(v < lower);
  out[0] = std::min(std::max(v, joint.lower), joint.upper);
  out[1] = std::min(std::max(v + kTwoPi, joint.lower), joint.upper);
  int n = static_cast<int>(v <= upper) + static_cast<int>(v + kTwoPi <= upper);
  for (v += 2.0 * kTwoPi; n >= 2 && n < kMaxEquivalents && v <= upper; v += kTwoPi) {
    out[n++] = std::min(std::max(v, joint.lower), joint.upper);  // joints spanning more than 4 pi
  }
  return n;
}

// The 2*pi-equivalents of every joint of a seed inside its limits.
struct Equivalents {
  double values[kDof][kMaxEquivalents];
  int count[kDof];
};

// False if some joint has no equivalent inside its limits (then the seed yields no solution).
bool equivalentsOf(const RobotModel& model, const JointVector& seed, Equivalents& eq) {
  for (std::size_t j = 0; j < kDof; ++j) {
    eq.count[j] = equivalentsInLimits(seed[j], model.joints()[j], eq.values[j]);
    if (eq.count[j] == 0) return false;
  }
  return true;
}

// Pushes every combination of the equivalents, in lexicographic order.
void pushCombinations(int index, const Equivalents& eq, IkSolutions& out) {
  // The branch flags are written first: copying a solution right after byte-wide stores to it stalls
  // store forwarding, which cost ~10 % of a solve.
  IkSolution s;
  s.branch.right_shoulder = (index & 1) != 0;
  s.branch.elbow_down = (index & 2) != 0;
  s.branch.wrist_flip = (index & 4) != 0;
  int pick[kDof] = {0, 0, 0, 0, 0, 0};
  while (true) {
    for (std::size_t j = 0; j < kDof; ++j) s.q[j] = eq.values[j][pick[j]];
    if (!out.push(s)) return;
    // Odometer over the choices, last joint fastest, so the output is sorted.
    int j = static_cast<int>(kDof) - 1;
    while (j >= 0 && ++pick[j] == eq.count[j]) pick[j--] = 0;
    if (j < 0) return;
  }
}

// Solves the branches whose bit (1 << IkBranch::index()) is set in `mask`.
void solveBranches(const RobotModel& model, const Pose& flange, unsigned mask,
                   const std::optional<JointVector>& ref, IkSolutions& out) {
  out.clear();
  const PumaDimensions dim = pumaDimensions(model);
  if (!flange.matrix().allFinite()) return;
  const Eigen::Matrix3d& r = flange.linear();
  const Eigen::Vector3d centre = flange.translation() - dim.d6 * r.col(2);
  Arm arms[4];
  if (!solveArms(dim, centre.x(), centre.y(), centre.z() - dim.d1, mask, ref, arms)) return;

  JointVector seeds[8];
  bool valid[8] = {false, false, false, false, false, false, false, false};
  for (int a = 0; a < 4; ++a) {
    if (!arms[a].valid) continue;
    const Arm& arm = arms[a];
    double q4, q5, q6;
    bool singular;
    solveWrist(arm, r, ref, model.joints()[3], q4, q5, q6, singular);
    if (mask & (1u << a)) {
      valid[a] = true;
      seeds[a] = {arm.q1, arm.q2, arm.q3, q4, q5, q6};
    }
    if (mask & (1u << (a | 4))) {
      // The flipped wrist: Rz(q4 + pi) Ry(q5) Rz(q6 + pi) = Rz(q4) Ry(-q5) Rz(q6). At the singularity both
      // wrists are the same configuration (q4 stays the reference).
      valid[a | 4] = true;
      seeds[a | 4] = singular ? JointVector{arm.q1, arm.q2, arm.q3, q4, q5, q6}
                              : JointVector{arm.q1, arm.q2, arm.q3, wrapAngle(q4 + kPi), -q5, wrapAngle(q6 + kPi)};
    }
  }
  Equivalents eq;
  for (int index = 0; index < 8; ++index) {
    // The limits first: they are cheaper than the pose check and rule out about a third of the seeds.
    if (!valid[index] || !equivalentsOf(model, seeds[index], eq)) continue;
    // 2*pi shifts (and the clamping onto a limit, at most kLimitSlack) change the pose only by rounding,
    // so checking the seed covers its equivalents.
    if (reproduces(model, seeds[index], flange)) pushCombinations(index, eq, out);
  }
}

}  // namespace

void solveIkFlange(const RobotModel& model, const Pose& flange, IkSolutions& out,
                   const std::optional<JointVector>& reference) {
  solveBranches(model, flange, 0xFFu, reference, out);
}

void solveIkTool(const RobotModel& model, const Pose& tool, IkSolutions& out,
                 const std::optional<JointVector>& reference) {
  solveIkFlange(model, tool * model.toolOffset().inverse(), out, reference);
}

void solveIkFlangeBranch(const RobotModel& model, const Pose& flange, const IkBranch& branch, IkSolutions& out,
                         const std::optional<JointVector>& reference) {
  solveBranches(model, flange, 1u << branch.index(), reference, out);
}

}  // namespace puma_blocks
