// The self-collision matrix: reading the file (and its errors), and deriving it by sampling.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <set>

#include "puma_blocks/collision/self_collision_analysis.h"
#include "puma_blocks/common/input_error.h"
#include "scratch_dir.h"
#include "test_collision_support.h"

namespace puma_blocks {
namespace {

using Reason = SelfCollisionPairResult::Reason;

std::string writeTemp(const std::string& name, const std::string& text) {
  static const testing_support::ScratchDir scratch("self_matrix");
  const std::string path = (scratch / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::string& path) {
  try {
    SelfCollisionMatrix::load(path, *test::puma());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::set<std::pair<std::string, std::string>> asSet(const SelfCollisionMatrix& m) {
  std::set<std::pair<std::string, std::string>> s;
  for (const auto& p : m.disabled) s.insert(p);
  return s;
}

TEST(SelfCollisionMatrix, ShippedFileLoadsAndNamesRealLinks) {
  const SelfCollisionMatrix m = SelfCollisionMatrix::load(SelfCollisionMatrix::defaultPath(), *test::puma());
  EXPECT_EQ(m.source, SelfCollisionMatrix::defaultPath());
  EXPECT_FALSE(m.disabled.empty());
  EXPECT_TRUE(asSet(m).count({"base_link", "link1"}));
  EXPECT_TRUE(asSet(m).count({"base_link", "link2"}));  // always in contact
  EXPECT_FALSE(asSet(m).count({"link4", "link6"}));      // touch only with the wrist bent
}

TEST(SelfCollisionMatrix, ReadsTheSameFromTextAsFromTheFile) {
  const SelfCollisionMatrix file = SelfCollisionMatrix::load(SelfCollisionMatrix::defaultPath());
  std::ifstream in(SelfCollisionMatrix::defaultPath());
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const SelfCollisionMatrix parsed = SelfCollisionMatrix::fromSrdfString(text, "text.srdf");
  EXPECT_EQ(parsed.disabled, file.disabled);
  EXPECT_EQ(parsed.robot, file.robot);
  EXPECT_EQ(parsed.source, "text.srdf");
  try {
    SelfCollisionMatrix::fromSrdfString(text.substr(0, text.size() / 2), "half.srdf");
    ADD_FAILURE() << "read half a file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("half.srdf: is not valid XML"), std::string::npos) << e.what();
  }
}

std::string srdf(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"puma560\">\n" + body + "</robot>\n";
}

// MoveIt Setup Assistant's output: other SRDF elements beside the pairs, reasons optional.
TEST(SelfCollisionMatrix, ReadsTheDisabledPairsOfAMoveItSrdf) {
  const std::string path = writeTemp("scm_ok.srdf", srdf(
      "  <!-- a comment -->\n"
      "  <group name=\"arm\"><chain base_link=\"base_link\" tip_link=\"tool\"/></group>\n"
      "  <virtual_joint name=\"fixed\" type=\"fixed\" parent_frame=\"world\" child_link=\"base_link\"/>\n"
      "  <disable_collisions link1=\"link1\" link2=\"link2\"/>\n"
      "  <disable_collisions link1=\"link2\" link2=\"link3\" reason=\"Never\"/>\n"
      "  <disable_collisions link1=\"link3\" link2=\"link4\" reason=\"User\"/>\n"));
  const SelfCollisionMatrix m = SelfCollisionMatrix::load(path, *test::puma());
  ASSERT_EQ(m.disabled.size(), 3u);
  EXPECT_EQ(m.disabled[1], (std::pair<std::string, std::string>{"link2", "link3"}));
  EXPECT_EQ(m.robot, "puma560");
}

TEST(SelfCollisionMatrix, BadFilesNameTheFileTheElementAndItsLine) {
  const std::string unknown = writeTemp("scm_unknown.srdf", srdf(
      "  <disable_collisions link1=\"link1\" link2=\"link2\"/>\n"
      "  <disable_collisions link1=\"link2\" link2=\"elbow\" reason=\"Never\"/>\n"));
  EXPECT_NE(errorOf(unknown).find(unknown + ": disable_collisions[1]: unknown link 'elbow'"), std::string::npos)
      << errorOf(unknown);
  const std::string reason = writeTemp("scm_reason.srdf", srdf(
      "  <disable_collisions link1=\"link1\" link2=\"link2\" reason=\"Sometimes\"/>\n"));
  EXPECT_NE(errorOf(reason).find("disable_collisions[0].reason: is 'Sometimes' (line 3); expected one of Adjacent"),
            std::string::npos) << errorOf(reason);
  const std::string missing = writeTemp("scm_missing.srdf", srdf("  <disable_collisions link1=\"link1\"/>\n"));
  EXPECT_NE(errorOf(missing).find("disable_collisions[0]: expected attribute link2="), std::string::npos)
      << errorOf(missing);
  const std::string element = writeTemp("scm_element.srdf", srdf("  <disable_colisions link1=\"a\" link2=\"b\"/>\n"));
  EXPECT_NE(errorOf(element).find("disable_colisions: unknown SRDF element (line 3)"), std::string::npos)
      << errorOf(element);
  const std::string twice = writeTemp("scm_twice.srdf", srdf("  <disable_collisions link1=\"link1\" link2=\"link1\"/>\n"));
  EXPECT_NE(errorOf(twice).find("twice"), std::string::npos) << errorOf(twice);
  const std::string xml = writeTemp("scm_xml.srdf", "<robot name=\"puma560\">\n  <disable_collisions link1=\"a\"\n");
  EXPECT_NE(errorOf(xml).find("is not valid XML"), std::string::npos) << errorOf(xml);
  const std::string utf8 = writeTemp("scm_utf8.srdf", srdf("  <disable_collisions link1=\"link1\" link2=\"\xcf"));
  EXPECT_NE(errorOf(utf8).find(utf8 + ": not an SRDF text file: byte 0xcf at line 3"), std::string::npos)
      << errorOf(utf8);
  const std::string root = writeTemp("scm_root.srdf", "<?xml version=\"1.0\"?>\n<disabled/>\n");
  EXPECT_NE(errorOf(root).find("expected an SRDF"), std::string::npos) << errorOf(root);
  const std::string other = writeTemp("scm_other.srdf", "<robot name=\"panda\"/>\n");
  EXPECT_NE(errorOf(other).find("robot: is named 'panda'; the URDF's robot is 'puma560'"), std::string::npos)
      << errorOf(other);
  EXPECT_NE(errorOf("/nonexistent/scm.srdf").find("/nonexistent/scm.srdf: cannot be opened"), std::string::npos);
  // Without a robot only the structure is checked; validate() then finds the name.
  const SelfCollisionMatrix m = SelfCollisionMatrix::load(unknown);
  EXPECT_THROW(m.validate(*test::puma()), InputError);
}

TEST(SelfCollisionAnalysis, ClassifiesAdjacentAlwaysNeverAndChecked) {
  SelfCollisionSampling sampling;
  sampling.samples = 3000;
  sampling.seed = 4;
  const SelfCollisionAnalysis a = analyzeSelfCollision(*test::puma(), sampling);
  const auto reasonOf = [&](const std::string& x, const std::string& y) {
    for (const SelfCollisionPairResult& r : a.pairs)
      if ((r.first == x && r.second == y) || (r.first == y && r.second == x)) return r.reason;
    ADD_FAILURE() << "no pair " << x << " - " << y;
    return Reason::Checked;
  };
  // Joined by a joint; rigidly attached; bodies joined by one joint (link5 carries the rigid hand).
  EXPECT_EQ(reasonOf("base_link", "link1"), Reason::Adjacent);
  EXPECT_EQ(reasonOf("gripper", "finger_left"), Reason::Adjacent);
  EXPECT_EQ(reasonOf("link6", "finger_right"), Reason::Adjacent);
  EXPECT_EQ(reasonOf("link5", "gripper"), Reason::Adjacent);
  // The shoulder cylinder dips below the column top whatever the joints: always.
  EXPECT_EQ(reasonOf("base_link", "link2"), Reason::Always);
  // The trunk is far from everything beyond the elbow.
  EXPECT_EQ(reasonOf("link1", "gripper"), Reason::Never);
  // Depend on the configuration.
  EXPECT_EQ(reasonOf("link4", "link6"), Reason::Checked);
  EXPECT_EQ(reasonOf("base_link", "link5"), Reason::Checked);
  // Links without geometry (flange, tool) are not listed.
  for (const SelfCollisionPairResult& r : a.pairs) {
    EXPECT_NE(r.first, "flange");
    EXPECT_NE(r.second, "tool");
  }
  // Deterministic for a seed.
  const SelfCollisionAnalysis b = analyzeSelfCollision(*test::puma(), sampling);
  ASSERT_EQ(a.pairs.size(), b.pairs.size());
  for (std::size_t i = 0; i < a.pairs.size(); ++i) EXPECT_EQ(a.pairs[i].contacts, b.pairs[i].contacts);
}

TEST(SelfCollisionAnalysis, SrdfRoundTripsThroughLoad) {
  SelfCollisionSampling sampling;
  sampling.samples = 500;
  const SelfCollisionAnalysis a = analyzeSelfCollision(*test::puma(), sampling);
  const std::string text = a.toSrdf("puma560", "first line\nthe option --out");
  EXPECT_NE(text.find("<!--\n  first line\n  the option - -out\n-->\n<robot name=\"puma560\">\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("reason=\"Adjacent\"/>"), std::string::npos) << text;
  const SelfCollisionMatrix m = SelfCollisionMatrix::load(writeTemp("scm_roundtrip.srdf", text), *test::puma());
  EXPECT_EQ(asSet(m), asSet(a.matrix()));
}

// The committed file is what its header says produced it (200000 samples, seed 1, padding 0.01).
TEST(SelfCollisionAnalysis, ShippedFileIsReproducible) {
  SelfCollisionSampling sampling;
  sampling.samples = 200000;
  sampling.seed = 1;
  sampling.padding = 0.01;
  std::ifstream in(SelfCollisionMatrix::defaultPath());
  std::string header;
  for (int line = 0; line < 4; ++line) std::getline(in, header);
  EXPECT_NE(header.find("options samples 200000, seed 1, padding 0.01"), std::string::npos) << header;
  const SelfCollisionAnalysis a = analyzeSelfCollision(*test::puma(), sampling);
  EXPECT_EQ(asSet(a.matrix()), asSet(test::shippedMatrix()));
}

TEST(SelfCollisionAnalysis, RejectsBadSettings) {
  SelfCollisionSampling sampling;
  sampling.samples = 0;
  EXPECT_THROW(analyzeSelfCollision(*test::puma(), sampling), InputError);
  sampling.samples = 10;
  sampling.padding = -1.0;
  EXPECT_THROW(analyzeSelfCollision(*test::puma(), sampling), InputError);
}

}  // namespace
}  // namespace puma_blocks
