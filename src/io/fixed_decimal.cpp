#include "fixed_decimal.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace puma_blocks::detail {

namespace {

__extension__ using U128 = unsigned __int128;  // GCC's and Clang's; -Wpedantic would name it non-ISO

constexpr std::uint64_t kPowersOfTen[19] = {1ull,
                                            10ull,
                                            100ull,
                                            1000ull,
                                            10000ull,
                                            100000ull,
                                            1000000ull,
                                            10000000ull,
                                            100000000ull,
                                            1000000000ull,
                                            10000000000ull,
                                            100000000000ull,
                                            1000000000000ull,
                                            10000000000000ull,
                                            100000000000000ull,
                                            1000000000000000ull,
                                            10000000000000000ull,
                                            100000000000000000ull,
                                            1000000000000000000ull};

// round(|v| * 10^precision), ties to even, exactly: |v| = m 2^-s with an integer m < 2^53, so the product
// m 10^precision (< 2^110) is an exact 128-bit integer and the rounding is a shift with its remainder.
// Returns false when the result would not fit 63 bits.
bool scaledMagnitude(double v, int precision, std::uint64_t& scaled) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  std::uint64_t mantissa = bits & ((std::uint64_t{1} << 52) - 1);
  if (biased != 0) mantissa |= std::uint64_t{1} << 52;
  const int shift = 1075 - (biased != 0 ? biased : 1);  // |v| = mantissa * 2^-shift
  if (shift <= 0) return false;                          // |v| >= 2^52: not for the fast path
  const U128 product = static_cast<U128>(mantissa) * kPowersOfTen[precision];
  if (shift >= 128) {  // |v| 10^precision < 2^110 2^-128: rounds to zero
    scaled = 0;
    return true;
  }
  const U128 one = 1;
  U128 quotient = product >> shift;
  const U128 remainder = product & ((one << shift) - 1);
  const U128 half = one << (shift - 1);
  if (remainder > half || (remainder == half && (quotient & 1))) ++quotient;
  if (quotient >> 63) return false;
  scaled = static_cast<std::uint64_t>(quotient);
  return true;
}

// "00" to "99": two digits a division.
struct DigitPairs {
  char text[200];
  constexpr DigitPairs() : text() {
    for (int i = 0; i < 100; ++i) {
      text[2 * i] = static_cast<char>('0' + i / 10);
      text[2 * i + 1] = static_cast<char>('0' + i % 10);
    }
  }
};
constexpr DigitPairs kPairs;

// The decimal digits of x, at least `width` of them (zero-padded on the left), ending at `end`; returns their
// first character.
char* writeDigits(std::uint64_t x, int width, char* end) {
  char* p = end;
  while (x >= 100 || width > 2) {
    p -= 2;
    std::memcpy(p, kPairs.text + 2 * (x % 100), 2);
    x /= 100;
    width -= 2;
  }
  if (x >= 10 || width == 2) {
    p -= 2;
    std::memcpy(p, kPairs.text + 2 * x, 2);
  } else if (x != 0 || width == 1) {
    *--p = static_cast<char>('0' + x);
  }
  return p;
}

}  // namespace

char* writeFixed(char* out, double v, int precision) {
  std::uint64_t scaled = 0;
  if (precision < 0 || precision > 17 || !std::isfinite(v) || !scaledMagnitude(v, precision, scaled))
    return std::to_chars(out, out + kFixedTextMax, v, std::chars_format::fixed, precision).ptr;
  const std::uint64_t unit = kPowersOfTen[precision];
  const std::uint64_t whole = scaled / unit;
  int whole_digits = 1;
  while (whole_digits < 19 && whole >= kPowersOfTen[whole_digits]) ++whole_digits;
  if (std::signbit(v)) *out++ = '-';
  // Written from the end backwards, straight into place.
  char* const end = out + whole_digits + (precision > 0 ? 1 + precision : 0);
  char* p = writeDigits(scaled % unit, precision, end);
  if (precision > 0) *--p = '.';
  writeDigits(whole, 1, p);
  return end;
}

void appendFixed(std::string& out, double v, int precision) {
  char text[kFixedTextMax];
  out.append(text, writeFixed(text, v, precision));
}

}  // namespace puma_blocks::detail
