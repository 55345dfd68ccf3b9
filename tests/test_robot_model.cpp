// The shipped Puma 560 URDF loads into the documented model, and bad URDFs are rejected with a message that
// names the file and the problem. Bad URDFs are made by editing the shipped file's text.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "puma_blocks/common/input_error.h"
#include "puma_blocks/model/robot_model.h"
#include "urdf_text.h"

namespace puma_blocks {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// The table of docs/puma560-kinematics.md, typed in here independently of the URDF.
struct EngineeringRow {
  double d, a, alpha, lower_deg, upper_deg;
};
constexpr EngineeringRow kTable[6] = {
    {0.0, 0.0, kPi / 2, -160, 160},     {0.0, 0.4318, 0.0, -45, 225},      {0.15005, 0.0203, -kPi / 2, -225, 45},
    {0.4318, 0.0, kPi / 2, -110, 170},  {0.0, 0.0, -kPi / 2, -100, 100},  {0.0, 0.0, 0.0, -266, 266}};

using test::replaceOnce;

std::string shippedText() { return test::shippedUrdfText(); }

// The text of the element that starts with `opening` (e.g. `<joint name="j3"`) up to its closing tag.
std::string element(const std::string& text, const std::string& opening, const std::string& closing) {
  const std::size_t begin = text.find(opening);
  EXPECT_NE(begin, std::string::npos) << opening;
  const std::size_t end = text.find(closing, begin);
  EXPECT_NE(end, std::string::npos) << closing;
  return text.substr(begin, end + closing.size() - begin);
}

// Loads `xml` as source "edited.urdf" and returns the error message ("" if it loaded).
std::string rejection(const std::string& xml) {
  try {
    RobotModel::fromUrdfString(xml, "edited.urdf");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string tempPath(const std::string& name) {
  return (std::string(::testing::TempDir()) + "/puma_blocks_test_robot_model_" + name);
}

TEST(RobotModelShipped, HasSixJointsNamedJ1ToJ6WithTheEngineeringLimits) {
  const RobotModel model = RobotModel::fromUrdfFile(defaultUrdfPath());
  EXPECT_EQ(model.name(), "puma560");
  for (std::size_t j = 0; j < kDof; ++j) {
    const Joint& joint = model.joints()[j];
    EXPECT_EQ(joint.name, "j" + std::to_string(j + 1));
    EXPECT_NEAR(joint.lower / kDeg, kTable[j].lower_deg, 1e-9) << joint.name;
    EXPECT_NEAR(joint.upper / kDeg, kTable[j].upper_deg, 1e-9) << joint.name;
    EXPECT_GT(joint.velocity, 0.0) << joint.name;
    EXPECT_GT(joint.effort, 0.0) << joint.name;
    ASSERT_GE(joint.link, 0);
    EXPECT_EQ(model.links()[static_cast<std::size_t>(joint.link)].joint, static_cast<int>(j));
    EXPECT_FALSE(model.links()[static_cast<std::size_t>(joint.link)].collisions.empty()) << joint.name;
  }
  const JointVector lower = model.lowerLimits(), upper = model.upperLimits();
  for (std::size_t j = 0; j < kDof; ++j) {
    EXPECT_DOUBLE_EQ(lower[j], model.joints()[j].lower);
    EXPECT_DOUBLE_EQ(upper[j], model.joints()[j].upper);
  }
}

TEST(RobotModelShipped, DhTableEqualsTheEngineeringTable) {
  const RobotModel model = RobotModel::fromUrdfFile(defaultUrdfPath());
  for (std::size_t j = 0; j < kDof; ++j) {
    EXPECT_NEAR(model.dh()[j].d, kTable[j].d, 1e-12) << "row " << j + 1;
    EXPECT_NEAR(model.dh()[j].a, kTable[j].a, 1e-12) << "row " << j + 1;
    EXPECT_NEAR(model.dh()[j].alpha, kTable[j].alpha, 1e-12) << "row " << j + 1;
    EXPECT_NEAR(model.dhTwist()[j].cos_alpha, std::cos(kTable[j].alpha), 1e-12) << "row " << j + 1;
    EXPECT_NEAR(model.dhTwist()[j].sin_alpha, std::sin(kTable[j].alpha), 1e-12) << "row " << j + 1;
  }
}

TEST(RobotModelShipped, FlangeAndToolFramesWithToolOffsetAlongZ) {
  const RobotModel model = RobotModel::fromUrdfFile(defaultUrdfPath());
  ASSERT_GE(model.flangeLink(), 0);
  ASSERT_GE(model.toolLink(), 0);
  EXPECT_EQ(model.linkIndex("flange"), model.flangeLink());
  EXPECT_EQ(model.linkIndex("tool"), model.toolLink());
  EXPECT_EQ(model.linkIndex("no_such_link"), -1);
  EXPECT_TRUE(model.toolOffset().translation().isApprox(Eigen::Vector3d(0, 0, 0.175), 1e-15));
  EXPECT_TRUE(model.toolOffset().linear().isApprox(Eigen::Matrix3d::Identity(), 1e-15));
  EXPECT_EQ(model.drivingJoint(model.toolLink()), 5);
  EXPECT_EQ(model.drivingJoint(model.flangeLink()), 5);
  EXPECT_EQ(model.drivingJoint(0), -1);  // the root does not move
  // Parents come before children.
  for (std::size_t i = 0; i < model.links().size(); ++i) EXPECT_LT(model.links()[i].parent, static_cast<int>(i));
}

TEST(RobotModelShipped, WithinLimitsHonoursLimitsToleranceAndNan) {
  const RobotModel model = RobotModel::fromUrdfFile(defaultUrdfPath());
  JointVector q{0, 0, 0, 0, 0, 0};
  EXPECT_TRUE(model.withinLimits(q));
  q[1] = model.joints()[1].upper + 1e-6;
  EXPECT_FALSE(model.withinLimits(q));
  EXPECT_TRUE(model.withinLimits(q, 1e-5));
  q[1] = std::nan("");
  EXPECT_FALSE(model.withinLimits(q, 1.0));
}

TEST(RobotModelShipped, LoadsTheSameFromStringAndFile) {
  const RobotModel a = RobotModel::fromUrdfFile(defaultUrdfPath());
  const RobotModel b = RobotModel::fromUrdfString(shippedText(), "text");
  EXPECT_EQ(b.source(), "text");
  EXPECT_EQ(a.source(), defaultUrdfPath());
  ASSERT_EQ(a.links().size(), b.links().size());
  for (std::size_t j = 0; j < kDof; ++j) EXPECT_EQ(a.dh()[j].a, b.dh()[j].a);
}

TEST(RobotModelRejects, MissingFileNamingThePath) {
  const std::string path = tempPath("does_not_exist.urdf");
  try {
    RobotModel::fromUrdfFile(path);
    FAIL() << "loaded a missing file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot be opened"), std::string::npos) << e.what();
  }
}

TEST(RobotModelRejects, EmptyFileNamingThePath) {
  const std::string path = tempPath("empty.urdf");
  { std::ofstream(path) << "  \n"; }
  try {
    RobotModel::fromUrdfFile(path);
    FAIL() << "loaded an empty file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(RobotModelRejects, MalformedXmlNamingTheFile) {
  const std::string path = tempPath("malformed.urdf");
  { std::ofstream(path) << shippedText().substr(0, 900); }  // cut inside an element
  try {
    RobotModel::fromUrdfFile(path);
    FAIL() << "loaded truncated XML";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not a valid URDF"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

// TinyXML steps over a multi-byte character by its lead byte: one just before the end (fuzzing found
// "</" and 0xcf) made it read past the text. The text check refuses it first, by byte, line and column.
TEST(RobotModelRejects, BrokenUtf8BeforeTheParserSeesIt) {
  const std::string text = shippedText().substr(0, 900) + "</\xcf";
  try {
    RobotModel::fromUrdfString(text, "cut.urdf");
    FAIL() << "loaded a URDF ending in half a character";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.urdf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not a URDF text file: byte 0xcf at line"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(expected UTF-8 text)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RobotModel::fromUrdfString(shippedText() + std::string(1, '\0'), "nul.urdf"), InputError);
  // Real UTF-8 (a comment in another language) is text and loads.
  const std::string shipped = shippedText();
  const std::size_t robot = shipped.find("<robot");
  ASSERT_NE(robot, std::string::npos);
  const std::string commented = shipped.substr(0, robot) + "<!-- Gelenkw\xc3\xbcrfel \xe2\x80\x94 -->\n" +
                                shipped.substr(robot);
  EXPECT_NO_THROW(RobotModel::fromUrdfString(commented, "commented.urdf"));
}

// urdfdom passes an unknown element's name to printf as a format: "%n" in it crashed the fuzzer's URDF target.
// A '%' outside comments is refused first, by line and column; in a comment it is harmless and loads.
TEST(RobotModelRejects, APercentOutsideCommentsBeforeTheParserSeesIt) {
  const std::string shipped = shippedText();
  const std::size_t robot = shipped.find("<robot");
  ASSERT_NE(robot, std::string::npos);
  const std::size_t body = shipped.find('>', robot) + 1;
  const std::string bad = shipped.substr(0, body) + "\n<d%namirobot/>" + shipped.substr(body);
  try {
    RobotModel::fromUrdfString(bad, "percent.urdf");
    FAIL() << "handed a '%' to urdfdom";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("percent.urdf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("has a '%' at line"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("column 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RobotModel::fromUrdfString(shipped.substr(0, body) + "<link name=\"a%sb\"/>" + shipped.substr(body),
                                          "name.urdf"),
               InputError);
  const std::string commented = shipped.substr(0, robot) + "<!-- 100% of the Puma's links -->\n" + shipped.substr(robot);
  EXPECT_NO_THROW(RobotModel::fromUrdfString(commented, "commented.urdf"));
}

// A "<!--" that is no comment, inside an attribute value (the fuzzer's second crash): left unclosed it once hid the
// '%' after it, and closed there it is blanked like any comment, so urdfdom reads no '%' either way.
TEST(RobotModelRejects, APercentAfterACommentOpeningInsideAnAttribute) {
  const std::string shipped = shippedText();
  const std::size_t robot = shipped.find("<robot");
  ASSERT_NE(robot, std::string::npos);
  const std::size_t body = shipped.find('>', robot) + 1;
  // Last in the file, where no "-->" of a later comment closes it.
  const std::size_t end = shipped.rfind("</robot>");
  ASSERT_NE(end, std::string::npos);
  ASSERT_EQ(shipped.find("-->", end), std::string::npos);
  const std::string unclosed = shipped.substr(0, end) + "<link name=\"a <!--\n<d%namirobot\"/>\n" + shipped.substr(end);
  try {
    RobotModel::fromUrdfString(unclosed, "unclosed.urdf");
    FAIL() << "handed a '%' to urdfdom";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has a '%' at line"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("column 3"), std::string::npos) << e.what();
  }
  // Closed inside the value: blanked, so the '%' never reaches urdfdom (which then loads or refuses the rest).
  const std::string closed = shipped.substr(0, body) + "\n<link name=\"a<!-- %n%n%n -->b\"/>" + shipped.substr(body);
  try {
    RobotModel::fromUrdfString(closed, "closed.urdf");
  } catch (const InputError&) {
  }
  // The fuzzer's input itself is replayed with the corpus (FuzzCorpusReplay.UrdfsLoadOrAreRefused).
}

TEST(RobotModelRejects, RevoluteJointWithoutLimit) {
  const std::string text = shippedText();
  const std::string j3 = element(text, "<joint name=\"j3\"", "</joint>");
  const std::string limit = element(j3, "<limit", "/>");
  const std::string message = rejection(replaceOnce(text, j3, replaceOnce(j3, limit, "")));
  EXPECT_NE(message.find("edited.urdf"), std::string::npos) << message;
  EXPECT_NE(message.find("j3"), std::string::npos) << message;
  EXPECT_NE(message.find("limit"), std::string::npos) << message;
}

TEST(RobotModelRejects, FiveRevoluteJoints) {
  const std::string text = shippedText();
  const std::string j6 = element(text, "<joint name=\"j6\"", "</joint>");
  const std::string message =
      rejection(replaceOnce(text, j6, replaceOnce(j6, "type=\"revolute\"", "type=\"fixed\"")));
  EXPECT_NE(message.find("edited.urdf"), std::string::npos) << message;
  EXPECT_NE(message.find("5 revolute joints"), std::string::npos) << message;
}

TEST(RobotModelRejects, SevenRevoluteJoints) {
  const std::string text = shippedText();
  const std::string gripper = element(text, "<joint name=\"gripper_joint\"", "</joint>");
  std::string moving = replaceOnce(gripper, "type=\"fixed\"", "type=\"revolute\"");
  moving = replaceOnce(moving, "</joint>",
                       "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>");
  const std::string message = rejection(replaceOnce(text, gripper, moving));
  EXPECT_NE(message.find("edited.urdf"), std::string::npos) << message;
  EXPECT_NE(message.find("7 revolute joints"), std::string::npos) << message;
}

TEST(RobotModelRejects, PrismaticJoint) {
  const std::string text = shippedText();
  const std::string j6 = element(text, "<joint name=\"j6\"", "</joint>");
  const std::string message =
      rejection(replaceOnce(text, j6, replaceOnce(j6, "type=\"revolute\"", "type=\"prismatic\"")));
  EXPECT_NE(message.find("edited.urdf"), std::string::npos) << message;
  EXPECT_NE(message.find("j6"), std::string::npos) << message;
  EXPECT_NE(message.find("unsupported type"), std::string::npos) << message;
}

TEST(RobotModelRejects, MovingLinkWithoutCollisionGeometry) {
  const std::string text = shippedText();
  const std::string link4 = element(text, "<link name=\"link4\"", "</link>");
  const std::string collision = element(link4, "<collision>", "</collision>");
  const std::string message = rejection(replaceOnce(text, link4, replaceOnce(link4, collision, "")));
  EXPECT_NE(message.find("edited.urdf"), std::string::npos) << message;
  EXPECT_NE(message.find("link4"), std::string::npos) << message;
  EXPECT_NE(message.find("no <collision>"), std::string::npos) << message;
}

TEST(RobotModelRejects, NoToolLink) {
  const std::string text = shippedText();
  std::string edited = replaceOnce(text, "<link name=\"tool\"/>", "");
  edited = replaceOnce(edited, element(edited, "<joint name=\"tool_joint\"", "</joint>"), "");
  const std::string message = rejection(edited);
  EXPECT_NE(message.find("edited.urdf"), std::string::npos) << message;
  EXPECT_NE(message.find("'tool'"), std::string::npos) << message;
}

TEST(RobotModelRejects, JointOriginNotInDhForm) {
  const std::string text = shippedText();
  const std::string j3 = element(text, "<joint name=\"j3\"", "</joint>");
  const std::string message =
      rejection(replaceOnce(text, j3, replaceOnce(j3, "xyz=\"0.4318 0 0\"", "xyz=\"0.4318 0.01 0\"")));
  EXPECT_NE(message.find("edited.urdf"), std::string::npos) << message;
  EXPECT_NE(message.find("standard-DH form"), std::string::npos) << message;
}

}  // namespace
}  // namespace puma_blocks
