#include "script_json.h"

#include <array>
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

// The index of the first byte at or after `i` that kEscaped marks, or text.size(). Script has a newline
// every few dozen bytes, so most blocks of 16 are passed whole.
std::size_t skipPlain(std::string_view text, std::size_t i) {
#if defined(__SSE2__)
  const __m128i quote = _mm_set1_epi8('"'), backslash = _mm_set1_epi8('\\'), less = _mm_set1_epi8('<');
  const __m128i space = _mm_set1_epi8(0x20), sign = _mm_set1_epi8(static_cast<char>(0x80));
  for (; i + 16 <= text.size(); i += 16) {
    const __m128i block = _mm_loadu_si128(reinterpret_cast<const __m128i*>(text.data() + i));
    // Control bytes are those below 0x20 unsigned: compared signed after flipping the top bit.
    const __m128i control = _mm_cmplt_epi8(_mm_xor_si128(block, sign), _mm_xor_si128(space, sign));
    const __m128i hit = _mm_or_si128(_mm_or_si128(_mm_cmpeq_epi8(block, quote), _mm_cmpeq_epi8(block, backslash)),
                                     _mm_or_si128(_mm_cmpeq_epi8(block, less), control));
    if (const int mask = _mm_movemask_epi8(hit); mask != 0) return i + static_cast<std::size_t>(__builtin_ctz(mask));
  }
#endif
  while (i < text.size() && !kEscaped[static_cast<unsigned char>(text[i])]) ++i;
  return i;
}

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

void appendEscape(std::string& out, unsigned char c) {
  switch (c) {
    case '"': out += "\\\""; return;
    case '\\': out += "\\\\"; return;
    case '\b': out += "\\b"; return;
    case '\f': out += "\\f"; return;
    case '\n': out += "\\n"; return;
    case '\r': out += "\\r"; return;
    case '\t': out += "\\t"; return;
    default: {
      static const char kHex[] = "0123456789abcdef";
      const char code[6] = {'\\', 'u', '0', '0', kHex[c >> 4], kHex[c & 0xF]};
      out.append(code, sizeof code);
    }
  }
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
  out.reserve(out.size() + text.size() + text.size() / 16 + 2);
  out += '"';
  std::size_t run = 0;  // start of the bytes not yet appended
  for (std::size_t i = skipPlain(text, 0); i < text.size(); i = skipPlain(text, i + 1)) {
    out.append(text, run, i - run);
    appendEscape(out, static_cast<unsigned char>(text[i]));
    run = i + 1;
  }
  out.append(text, run, std::string_view::npos);
  out += '"';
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
