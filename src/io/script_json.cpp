#include "script_json.h"

#include <array>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <nlohmann/json.hpp>

namespace puma_blocks::viewer {

namespace {

// Bytes a JSON string cannot hold as they are (quote, backslash, control characters) and '<' for the page.
constexpr std::array<bool, 256> escapedBytes() {
  std::array<bool, 256> table{};
  for (int c = 0; c < 0x20; ++c) table[c] = true;
  table['"'] = table['\\'] = table['<'] = true;
  return table;
}
constexpr std::array<bool, 256> kEscaped = escapedBytes();

// The index of the first byte at or after `i` that is not plain ASCII, or text.size().
std::size_t skipAscii(std::string_view text, std::size_t i) {
#if defined(__SSE2__)
  for (; i + 16 <= text.size(); i += 16) {
    const __m128i block = _mm_loadu_si128(reinterpret_cast<const __m128i*>(text.data() + i));
    if (_mm_movemask_epi8(block) != 0) break;
  }
#endif
  while (i < text.size() && static_cast<unsigned char>(text[i]) < 0x80) ++i;
  return i;
}

#if defined(__SSE2__)
// Bit k set where text[k] (of the 16 at `text`) is one kEscaped marks.
unsigned escapedMask(const char* text) {
  const __m128i quote = _mm_set1_epi8('"'), backslash = _mm_set1_epi8('\\'), less = _mm_set1_epi8('<');
  const __m128i space = _mm_set1_epi8(0x20), sign = _mm_set1_epi8(static_cast<char>(0x80));
  const __m128i block = _mm_loadu_si128(reinterpret_cast<const __m128i*>(text));
  // Control bytes are those below 0x20 unsigned: compared signed after flipping the top bit.
  const __m128i control = _mm_cmplt_epi8(_mm_xor_si128(block, sign), _mm_xor_si128(space, sign));
  const __m128i hit = _mm_or_si128(_mm_or_si128(_mm_cmpeq_epi8(block, quote), _mm_cmpeq_epi8(block, backslash)),
                                   _mm_or_si128(_mm_cmpeq_epi8(block, less), control));
  return static_cast<unsigned>(_mm_movemask_epi8(hit));
}
#endif

// Well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF), the input that
// nlohmann's dump copies through unchanged.
bool validUtf8(std::string_view text) {
  const auto* const begin = reinterpret_cast<const unsigned char*>(text.data());
  const unsigned char* const end = begin + text.size();
  const unsigned char* p = begin;
  while (p < end) {
    p = begin + skipAscii(text, static_cast<std::size_t>(p - begin));
    if (p == end) break;
    const unsigned char c = *p;
    int follow = 0;
    unsigned char low = 0x80, high = 0xBF;  // the allowed range of the first continuation byte
    if (c >= 0xC2 && c <= 0xDF) {
      follow = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      follow = 2;
      if (c == 0xE0) low = 0xA0;
      if (c == 0xED) high = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      follow = 3;
      if (c == 0xF0) low = 0x90;
      if (c == 0xF4) high = 0x8F;
    } else {
      return false;
    }
    if (end - p <= follow) return false;
    if (p[1] < low || p[1] > high) return false;
    for (int k = 2; k <= follow; ++k)
      if (p[k] < 0x80 || p[k] > 0xBF) return false;
    p += follow + 1;
  }
  return true;
}

// Each byte as a JSON string holds it: \", \\, \b \f \n \r \t, other control characters and '<' as \u00xx, the
// rest as they are. Six bytes a row, so that a row is copied whole whatever its length.
struct EscapeTable {
  std::array<std::uint8_t, 256> length{};
  std::array<std::array<char, 6>, 256> text{};
};

constexpr EscapeTable escapeTable() {
  EscapeTable t;
  constexpr char kHex[] = "0123456789abcdef";
  for (int c = 0; c < 256; ++c) {
    auto& row = t.text[static_cast<std::size_t>(c)];
    std::uint8_t length = 1;
    row[0] = static_cast<char>(c);
    if (kEscaped[static_cast<std::size_t>(c)]) {
      char short_form = 0;
      switch (c) {
        case '"': short_form = '"'; break;
        case '\\': short_form = '\\'; break;
        case '\b': short_form = 'b'; break;
        case '\f': short_form = 'f'; break;
        case '\n': short_form = 'n'; break;
        case '\r': short_form = 'r'; break;
        case '\t': short_form = 't'; break;
        default: break;
      }
      row[0] = '\\';
      if (short_form != 0) {
        row[1] = short_form;
        length = 2;
      } else {
        row[1] = 'u';
        row[2] = row[3] = '0';
        row[4] = kHex[c >> 4];
        row[5] = kHex[c & 0xF];
        length = 6;
      }
    }
    t.length[static_cast<std::size_t>(c)] = length;
  }
  return t;
}
constexpr EscapeTable kEscapes = escapeTable();

// Bytes `text` takes escaped.
std::size_t escapedSize(std::string_view text) {
  std::size_t size = text.size(), i = 0;
#if defined(__SSE2__)
  for (; i + 16 <= text.size(); i += 16)
    for (unsigned mask = escapedMask(text.data() + i); mask != 0; mask &= mask - 1)
      size += kEscapes.length[static_cast<unsigned char>(text[i + static_cast<std::size_t>(__builtin_ctz(mask))])] - 1u;
#endif
  for (; i < text.size(); ++i) size += kEscapes.length[static_cast<unsigned char>(text[i])] - 1u;
  return size;
}

// Headroom past the escaped text: whole blocks of 16 and whole rows of 6 are stored without a bound check.
constexpr std::size_t kSlack = 16;

// 16 bytes from `from` to `to`, unaligned.
inline void copy16(char* to, const char* from) {
#if defined(__SSE2__)
  _mm_storeu_si128(reinterpret_cast<__m128i*>(to), _mm_loadu_si128(reinterpret_cast<const __m128i*>(from)));
#else
  std::memcpy(to, from, 16);
#endif
}

// Writes `text` escaped at `p`, which has escapedSize(text) + kSlack bytes; returns the end of what it wrote. Script
// (three.js) has an escaped byte (a tab, a newline) every dozen bytes: the plain bytes before each are stored as a
// whole 16 (the excess is overwritten next), not copied to their length. Blocks are read 16 bytes past where they
// start at most, so the scan stops 32 bytes before the end.
char* writeEscaped(std::string_view text, char* p) {
  const char* const in = text.data();
  std::size_t i = 0;
#if defined(__SSE2__)
  for (; i + 32 <= text.size(); i += 16) {
    unsigned mask = escapedMask(in + i);
    std::size_t next = 0;  // the block's first byte not yet written
    for (; mask != 0; mask &= mask - 1) {
      const auto k = static_cast<std::size_t>(__builtin_ctz(mask));
      copy16(p, in + i + next);
      p += k - next;
      const auto c = static_cast<unsigned char>(in[i + k]);
      std::memcpy(p, kEscapes.text[c].data(), 6);
      p += kEscapes.length[c];
      next = k + 1;
    }
    copy16(p, in + i + next);
    p += 16 - next;
  }
#endif
  for (; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(in[i]);
    std::memcpy(p, kEscapes.text[c].data(), 6);
    p += kEscapes.length[c];
  }
  return p;
}

}  // namespace

void appendScriptJsonString(std::string& out, std::string_view text) {
  if (!validUtf8(text)) {
    // Rare (scripts are UTF-8): leave the replacement of bad bytes to nlohmann, as before.
    const std::string dumped =
        nlohmann::json(std::string(text)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    out += scriptJsonText(dumped);
    return;
  }
  const std::size_t at = out.size(), size = escapedSize(text);
  out.resize(at + size + 2 + kSlack);
  char* p = out.data() + at;
  *p++ = '"';
  p = writeEscaped(text, p);
  *p++ = '"';
  out.resize(static_cast<std::size_t>(p - out.data()));
}

std::string scriptJsonText(std::string_view json_text) {
  std::string out;
  out.reserve(json_text.size() + json_text.size() / 64);
  std::size_t run = 0;
  for (std::size_t i = json_text.find('<'); i != std::string_view::npos; i = json_text.find('<', i + 1)) {
    out.append(json_text, run, i - run);
    out += "\\u003c";
    run = i + 1;
  }
  out.append(json_text, run, std::string_view::npos);
  return out;
}

}  // namespace puma_blocks::viewer
