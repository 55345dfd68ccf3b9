// Reading and checking the self-collision matrix, kept as MoveIt keeps it: the <disable_collisions> elements of an
// SRDF (config/puma560.srdf), as MoveIt Setup Assistant writes them.

#include <algorithm>
#include <array>
#include <string_view>

#include <tinyxml.h>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/common/data_paths.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/common/text_file.h"

namespace puma_blocks {

namespace {

// The elements an SRDF may hold (MoveIt's srdfdom); only disable_collisions is read, the others are left alone.
constexpr std::array<std::string_view, 10> kSrdfElements{
    "group",         "group_state",        "end_effector", "virtual_joint",          "passive_joint",
    "disable_collisions", "disable_default_collisions", "enable_collisions", "link_sphere_approximation",
    "joint_property"};

// The reasons MoveIt Setup Assistant writes.
constexpr std::array<std::string_view, 5> kReasons{"Adjacent", "Never", "Always", "Default", "User"};

template <std::size_t N>
std::string joined(const std::array<std::string_view, N>& names) {
  std::string out;
  for (std::string_view n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

std::string linkAttribute(const TiXmlElement& e, const char* name, const std::string& path, const std::string& field) {
  const char* value = e.Attribute(name);
  if (!value || !*value)
    throw InputError(path, field, std::string("expected attribute ") + name + "=\"LINK\" naming a link (line " +
                                      std::to_string(e.Row()) + ")");
  return value;
}

}  // namespace

SelfCollisionMatrix SelfCollisionMatrix::load(const std::string& path) {
  return fromSrdfString(readTextFile(path, "missing or unreadable self-collision matrix"), path);
}

SelfCollisionMatrix SelfCollisionMatrix::fromSrdfString(const std::string& text, const std::string& path) {
  requireText(text, path, "an SRDF text file");
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error())
    throw InputError(path, "", std::string("is not valid XML: ") + doc.ErrorDesc() + " (line " +
                                   std::to_string(doc.ErrorRow()) + ", column " + std::to_string(doc.ErrorCol()) + ")");
  const TiXmlElement* root = doc.RootElement();
  if (!root || root->ValueStr() != "robot")
    throw InputError(path, root ? root->ValueStr() : "", "expected an SRDF: a <robot name=\"...\"> root element");
  SelfCollisionMatrix m;
  m.source = path;
  if (const char* name = root->Attribute("name")) m.robot = name;
  int index = 0;
  for (const TiXmlElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string& element = e->ValueStr();
    if (std::find(kSrdfElements.begin(), kSrdfElements.end(), element) == kSrdfElements.end())
      throw InputError(path, element, "unknown SRDF element (line " + std::to_string(e->Row()) + "); expected one of " +
                                          joined(kSrdfElements));
    if (element != "disable_collisions") continue;
    const std::string field = "disable_collisions[" + std::to_string(index++) + "]";
    std::string a = linkAttribute(*e, "link1", path, field);
    std::string b = linkAttribute(*e, "link2", path, field);
    if (a == b)
      throw InputError(path, field, "names link '" + a + "' twice (line " + std::to_string(e->Row()) +
                                        "); expected two different links");
    if (const char* reason = e->Attribute("reason"))
      if (std::find(kReasons.begin(), kReasons.end(), std::string_view(reason)) == kReasons.end())
        throw InputError(path, field + ".reason", "is '" + std::string(reason) + "' (line " +
                                                       std::to_string(e->Row()) + "); expected one of " +
                                                       joined(kReasons));
    m.disabled.emplace_back(std::move(a), std::move(b));
  }
  return m;
}

SelfCollisionMatrix SelfCollisionMatrix::load(const std::string& path, const RobotModel& robot) {
  SelfCollisionMatrix m = load(path);
  m.validate(robot);
  return m;
}

std::string SelfCollisionMatrix::defaultPath() { return dataPath("config/puma560.srdf"); }

void SelfCollisionMatrix::validate(const RobotModel& robot) const {
  const std::string where = source.empty() ? "self-collision matrix" : source;
  if (!this->robot.empty() && this->robot != robot.name())
    throw InputError(where, "robot", "is named '" + this->robot + "'; the URDF's robot is '" + robot.name() + "'");
  for (std::size_t i = 0; i < disabled.size(); ++i) {
    for (const std::string* name : {&disabled[i].first, &disabled[i].second}) {
      if (robot.linkIndex(*name) < 0)
        throw InputError(where, "disable_collisions[" + std::to_string(i) + "]",
                         "unknown link '" + *name + "' (not in robot '" + robot.name() + "')");
    }
  }
}

}  // namespace puma_blocks
