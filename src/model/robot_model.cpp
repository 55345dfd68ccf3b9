#include "puma_blocks/model/robot_model.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "puma_blocks/common/data_paths.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/common/text_file.h"

namespace puma_blocks {

namespace {

// urdfdom 3.0 hands some texts of the file (an unknown element's name, an attribute's value) to console_bridge as
// the printf format of its messages: a '%' there is read as a conversion, and "%n" writes through a stray pointer
// (tests/fuzz/corpus_urdf/regression-percent-in-element-name.urdf). So urdfdom must never see a '%'. A comment may
// hold one: every closed comment is blanked (each byte but the newlines made a space, so lines and columns stay) in
// the text urdfdom reads, and a '%' left anywhere else is refused. Blanking, rather than skipping comments while
// looking for '%', holds however the parser reads a "<!--" that is no comment: one inside an attribute value, left
// unclosed, once let the '%' after it through (regression-unclosed-comment-in-attribute.urdf).
std::string blankCommentsRefusingPercent(const std::string& xml, const std::string& source) {
  std::string text = xml;
  for (std::size_t i = text.find("<!--"); i != std::string::npos; i = text.find("<!--", i)) {
    const std::size_t end = text.find("-->", i + 4);
    if (end == std::string::npos) break;  // unclosed: left as it is for the parser to report
    for (std::size_t k = i; k < end + 3; ++k)
      if (text[k] != '\n') text[k] = ' ';
    i = end + 3;
  }
  const std::size_t at = text.find('%');
  if (at != std::string::npos) {
    const std::size_t line_start = at == 0 ? 0 : text.rfind('\n', at - 1) + 1;  // npos + 1 is 0
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
    throw InputError(source, "", "has a '%' at line " + std::to_string(line) + ", column " +
                                     std::to_string(at - line_start + 1) +
                                     ": expected none outside comments (urdfdom would read it as a printf format)");
  }
  return text;
}

Pose toPose(const urdf::Pose& p) {
  Pose t = Pose::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return t;
}

Geometry toGeometry(const urdf::GeometrySharedPtr& g, const urdf::Pose& origin, const std::string& source,
                    const std::string& where) {
  if (!g) throw InputError(source, where, "has no <geometry>");
  Geometry out;
  out.origin = toPose(origin);
  switch (g->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*g);
      out.type = Geometry::Type::Box;
      out.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(*g);
      out.type = Geometry::Type::Cylinder;
      out.size = Eigen::Vector3d(c.radius, c.length, 0.0);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(*g);
      out.type = Geometry::Type::Sphere;
      out.size = Eigen::Vector3d(s.radius, 0.0, 0.0);
      break;
    }
    default:
      throw InputError(source, where, "uses a mesh; only box, cylinder and sphere primitives are supported");
  }
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(out.size[i]) || out.size[i] < 0.0)
      throw InputError(source, where, "has a non-finite or negative size");
  }
  return out;
}

// urdfdom reports why it rejects a file only through console_bridge's log, not in its return value. This
// keeps the first error message for the InputError (and off stderr) and passes other messages on.
// console_bridge's handler is process-global, so parses are serialised by the caller.
class UrdfErrorCollector : public console_bridge::OutputHandler {
 public:
  UrdfErrorCollector() : previous_(console_bridge::getOutputHandler()) { console_bridge::useOutputHandler(this); }
  ~UrdfErrorCollector() override { console_bridge::useOutputHandler(previous_); }
  UrdfErrorCollector(const UrdfErrorCollector&) = delete;
  UrdfErrorCollector& operator=(const UrdfErrorCollector&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char* filename, int line) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      if (first_error_.empty()) first_error_ = text;
    } else if (previous_ != nullptr) {
      previous_->log(text, level, filename, line);
    }
  }
  const std::string& firstError() const { return first_error_; }

 private:
  console_bridge::OutputHandler* previous_;
  std::string first_error_;
};

// Whether a URDF joint origin has the standard-DH form xyz = (a, 0, d), rpy = (alpha, 0, 0).
bool dhRowFromOrigin(const Pose& origin, DhRow& row) {
  const Eigen::Vector3d t = origin.translation();
  const Eigen::Matrix3d& r = origin.linear();
  const double alpha = std::atan2(r(2, 1), r(1, 1));
  const Eigen::Matrix3d rx = Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()).toRotationMatrix();
  if ((r - rx).cwiseAbs().maxCoeff() > 1e-12 || std::abs(t.y()) > 1e-12) return false;
  row.a = t.x();
  row.d = t.z();
  row.alpha = alpha;
  return true;
}

// cos and sin of a DH twist. Within 1e-15 of a multiple of pi/2 they are set to exact 0 and +/-1 (a twist
// written as 1.5707963267948966 means pi/2; its computed cosine, 6e-17, is rounding), which lets forward
// kinematics replace those rotations by axis permutations.
DhTwist twistOf(double alpha) {
  DhTwist t{std::cos(alpha), std::sin(alpha)};
  if (std::abs(t.cos_alpha) < 1e-15) t = DhTwist{0.0, t.sin_alpha > 0.0 ? 1.0 : -1.0};
  if (std::abs(t.sin_alpha) < 1e-15) t = DhTwist{t.cos_alpha > 0.0 ? 1.0 : -1.0, 0.0};
  return t;
}

}  // namespace

// Builds the model from urdfdom's parse tree; kept out of the header so urdfdom types stay private.
class RobotModelBuilder {
 public:
  RobotModelBuilder(const urdf::ModelInterface& urdf, const std::string& source) : urdf_(urdf), source_(source) {}

  RobotModel build() {
    model_.name_ = urdf_.getName();
    model_.source_ = source_;
    const urdf::LinkConstSharedPtr root = urdf_.getRoot();
    if (!root) throw InputError(source_, "robot", "has no root link");
    addLink(*root, -1, nullptr);
    findFrames();
    collectJoints();
    deriveDh();
    return std::move(model_);
  }

 private:
  // Snaps a rotation whose columns are signed unit axes (to 1e-12) to exactly that, and records it.
  static void classifyOriginRotation(Link& link) {
    const Eigen::Matrix3d r = link.joint_origin.linear();
    for (int c = 0; c < 3; ++c) {
      Eigen::Index axis = 0;
      const double largest = r.col(c).cwiseAbs().maxCoeff(&axis);
      if (std::abs(largest - 1.0) > 1e-12 || r.col(c).squaredNorm() - largest * largest > 1e-24) return;
      link.origin_axis[static_cast<std::size_t>(c)] = static_cast<int>(axis);
      link.origin_sign[static_cast<std::size_t>(c)] = r(axis, c) > 0.0 ? 1.0 : -1.0;
    }
    Eigen::Matrix3d exact = Eigen::Matrix3d::Zero();
    for (int c = 0; c < 3; ++c) exact(link.origin_axis[static_cast<std::size_t>(c)], c) = link.origin_sign[static_cast<std::size_t>(c)];
    if (std::abs(exact.determinant() - 1.0) > 1e-12) return;
    link.joint_origin.linear() = exact;
    link.origin_is_permutation = true;
  }

  void addLink(const urdf::Link& link, int parent, const urdf::Joint* joint) {
    if (static_cast<int>(model_.links_.size()) >= RobotModel::kMaxLinks)
      throw InputError(source_, "robot", "has more than " + std::to_string(RobotModel::kMaxLinks) + " links");
    Link out;
    out.name = link.name;
    out.parent = parent;
    if (joint != nullptr) {
      out.joint_origin = toPose(joint->parent_to_joint_origin_transform);
      classifyOriginRotation(out);
      const std::string where = "joint '" + joint->name + "'";
      switch (joint->type) {
        case urdf::Joint::FIXED:
          break;
        case urdf::Joint::REVOLUTE: {
          if (!joint->limits) throw InputError(source_, where, "is revolute but has no <limit>");
          Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
          if (!(axis.norm() > 1e-9)) throw InputError(source_, where, "has a zero axis");
          out.axis = axis.normalized();
          out.joint = revolute_++;
          revolute_names_.push_back(joint->name);
          revolute_limits_.push_back(*joint->limits);
          break;
        }
        default:
          throw InputError(source_, where,
                           "has an unsupported type; expected only revolute joints (with limits) and fixed joints");
      }
    }
    for (const auto& c : link.collision_array) {
      out.collisions.push_back(toGeometry(c->geometry, c->origin, source_, "link '" + link.name + "' <collision>"));
    }
    for (const auto& v : link.visual_array) {
      Geometry g = toGeometry(v->geometry, v->origin, source_, "link '" + link.name + "' <visual>");
      if (v->material) g.rgba = Eigen::Vector4d(v->material->color.r, v->material->color.g, v->material->color.b,
                                                 v->material->color.a);
      out.visuals.push_back(g);
    }
    const int index = static_cast<int>(model_.links_.size());
    model_.links_.push_back(std::move(out));
    for (const auto& child_joint : link.child_joints) {
      const urdf::LinkConstSharedPtr child = urdf_.getLink(child_joint->child_link_name);
      addLink(*child, index, child_joint.get());
    }
  }

  void findFrames() {
    model_.flange_ = model_.linkIndex("flange");
    model_.tool_ = model_.linkIndex("tool");
    if (model_.flange_ < 0) throw InputError(source_, "robot", "has no link named 'flange' (DH frame 6)");
    if (model_.tool_ < 0) throw InputError(source_, "robot", "has no link named 'tool' (the grasp point)");
    // The tool must hang rigidly below the flange.
    Pose offset = Pose::Identity();
    int l = model_.tool_;
    while (l != model_.flange_) {
      if (l < 0) throw InputError(source_, "link 'tool'", "is not a descendant of link 'flange'");
      if (model_.links_[l].joint >= 0)
        throw InputError(source_, "link 'tool'", "must be fixed to 'flange' (a movable joint lies between them)");
      offset = model_.links_[l].joint_origin * offset;
      l = model_.links_[l].parent;
    }
    model_.tool_offset_ = offset;
  }

  void collectJoints() {
    if (revolute_ != static_cast<int>(kDof))
      throw InputError(source_, "robot",
                       "has " + std::to_string(revolute_) + " revolute joints; expected a serial chain of 6");
    // All six must lie on the path root -> flange, in order.
    std::vector<int> on_path;
    for (int l = model_.flange_; l >= 0; l = model_.links_[l].parent) {
      if (model_.links_[l].joint >= 0) on_path.insert(on_path.begin(), l);
    }
    if (on_path.size() != kDof)
      throw InputError(source_, "robot",
                       "has only " + std::to_string(on_path.size()) +
                           " revolute joints between the root and 'flange'; expected a serial chain of 6");
    for (std::size_t j = 0; j < kDof; ++j) {
      const int l = on_path[j];
      const int idx = model_.links_[l].joint;
      if (idx != static_cast<int>(j)) throw InputError(source_, "robot", "revolute joints are not in chain order");
      const urdf::JointLimits& lim = revolute_limits_[j];
      Joint& out = model_.joints_[j];
      out.name = revolute_names_[j];
      out.lower = lim.lower;
      out.upper = lim.upper;
      out.velocity = lim.velocity;
      out.effort = lim.effort;
      out.link = l;
      if (!(std::isfinite(out.lower) && std::isfinite(out.upper) && out.lower < out.upper))
        throw InputError(source_, "joint '" + out.name + "' <limit>", "needs finite lower < upper");
      if (model_.links_[l].collisions.empty())
        throw InputError(source_, "link '" + model_.links_[l].name + "'",
                         "has no <collision> geometry; every link moved by a joint needs one");
    }
  }

  // The DH row of joint j is stored in the origin of joint j+1 (and of the flange for joint 6).
  void deriveDh() {
    const auto& links = model_.links_;
    for (std::size_t j = 0; j < kDof; ++j) {
      const Link& moving = links[model_.joints_[j].link];
      if ((moving.axis - Eigen::Vector3d::UnitZ()).norm() > 1e-12)
        throw InputError(source_, "joint '" + model_.joints_[j].name + "'", "axis must be z (0 0 1) in standard-DH form");
    }
    if (!links[model_.joints_[0].link].joint_origin.isApprox(Pose::Identity(), 1e-12))
      throw InputError(source_, "joint '" + model_.joints_[0].name + "'", "origin must be identity (base = DH frame 0)");
    for (std::size_t j = 0; j < kDof; ++j) {
      Pose next = Pose::Identity();
      if (j + 1 < kDof) {
        next = links[model_.joints_[j + 1].link].joint_origin;
        if (links[model_.joints_[j + 1].link].parent != model_.joints_[j].link)
          throw InputError(source_, "joint '" + model_.joints_[j + 1].name + "'", "must follow the previous joint directly");
      } else {
        for (int l = model_.flange_; l != model_.joints_[j].link; l = links[l].parent) next = links[l].joint_origin * next;
      }
      if (!dhRowFromOrigin(next, model_.dh_[j]))
        throw InputError(source_, "joint after '" + model_.joints_[j].name + "'",
                         "origin is not in standard-DH form: expected xyz=\"a 0 d\" rpy=\"alpha 0 0\"");
      model_.dh_twist_[j] = twistOf(model_.dh_[j].alpha);
    }
  }

  const urdf::ModelInterface& urdf_;
  std::string source_;
  RobotModel model_;
  int revolute_ = 0;
  std::vector<std::string> revolute_names_;
  std::vector<urdf::JointLimits> revolute_limits_;
};

RobotModel RobotModel::fromUrdfString(const std::string& xml, const std::string& source) {
  if (xml.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(source, "", "is empty; expected URDF XML");
  requireText(xml, source, "a URDF text file");
  const std::string text = blankCommentsRefusingPercent(xml, source);
  urdf::ModelInterfaceSharedPtr urdf;
  std::string reason;
  {
    static std::mutex parse_mutex;
    const std::lock_guard<std::mutex> lock(parse_mutex);
    UrdfErrorCollector errors;
    urdf = urdf::parseURDF(text);
    reason = errors.firstError();
  }
  if (!urdf)
    throw InputError(source, "", "is not a valid URDF (XML or URDF structure rejected by urdfdom" +
                                     (reason.empty() ? std::string() : ": " + reason) + ")");
  return RobotModelBuilder(*urdf, source).build();
}

RobotModel RobotModel::fromUrdfFile(const std::string& path) {
  return fromUrdfString(readTextFile(path, "missing or unreadable URDF file"), path);
}

int RobotModel::linkIndex(const std::string& name) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return -1;
}

JointVector RobotModel::lowerLimits() const {
  JointVector v{};
  for (std::size_t j = 0; j < kDof; ++j) v[j] = joints_[j].lower;
  return v;
}

JointVector RobotModel::upperLimits() const {
  JointVector v{};
  for (std::size_t j = 0; j < kDof; ++j) v[j] = joints_[j].upper;
  return v;
}

bool RobotModel::withinLimits(const JointVector& q, double tolerance) const {
  for (std::size_t j = 0; j < kDof; ++j) {
    if (!std::isfinite(q[j]) || q[j] < joints_[j].lower - tolerance || q[j] > joints_[j].upper + tolerance) return false;
  }
  return true;
}

int RobotModel::drivingJoint(int link) const {
  for (int l = link; l >= 0; l = links_[l].parent)
    if (links_[l].joint >= 0) return links_[l].joint;
  return -1;
}

std::string defaultUrdfPath() { return dataPath("puma560/puma560.urdf"); }

}  // namespace puma_blocks
