#pragma once
// The shipped URDF as text, and one-place edits of it, for the tests that load broken or altered robots.

#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "puma_blocks/model/robot_model.h"

namespace puma_blocks::test {

inline std::string shippedUrdfText() {
  std::ifstream in(defaultUrdfPath());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Replaces the one occurrence of `from` (the test fails if it is missing or not unique).
inline std::string replaceOnce(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "edit target not found: " << from;
  if (at == std::string::npos) return text;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "edit target not unique: " << from;
  return text.replace(at, from.size(), to);
}

}  // namespace puma_blocks::test
