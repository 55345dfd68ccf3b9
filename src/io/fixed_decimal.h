#pragma once
// Fixed-point decimal text of a double, as printf("%.*f") and std::to_chars(fixed, precision) write it, without
// their general machinery: trajectory.csv holds some 60,000 such numbers for a five-block task, and libstdc++'s
// to_chars spent about 550 instructions on each of them.

#include <cstddef>
#include <string>

namespace puma_blocks::detail {

/// Room for any text writeFixed() writes (1.8e308 with 17 decimals, with its sign).
constexpr std::size_t kFixedTextMax = 330;

/// \brief Writes `v` with `precision` decimals at `out` (room for kFixedTextMax characters) and returns the end;
/// the characters appendFixed() appends.
char* writeFixed(char* out, double v, int precision);

/// \brief Appends `v` with `precision` decimals (0 to 17) to `out`: the same characters as
/// std::to_chars(first, last, v, std::chars_format::fixed, precision), i.e. the decimal nearest to the binary
/// value, ties to even, '-' for every negative sign bit (also -0.0 and what rounds to zero). The fast path takes
/// |v| < 2^52 with |v| 10^precision < 2^63 (about 9.2e6 at 12 decimals); other values, infinities and NaN go
/// to to_chars.
void appendFixed(std::string& out, double v, int precision);

}  // namespace puma_blocks::detail
