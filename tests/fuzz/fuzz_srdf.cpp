// libFuzzer target: SRDF XML text -> SelfCollisionMatrix::fromSrdfString (TinyXML parse + the matrix's checks). The
// one allowed failure is InputError; any other exception, crash or sanitizer report is a bug.

#include <cstddef>
#include <cstdint>
#include <string>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/common/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)puma_blocks::SelfCollisionMatrix::fromSrdfString(text, "fuzz.srdf");
  } catch (const puma_blocks::InputError&) {
  }
  return 0;
}
