#pragma once
// Internal to the viewer: JSON text as a page embeds it in <script type="application/json">, where "</script>"
// or "<!--" would end or disturb the element. Every '<' is written \u003c, which JSON allows only in strings
// and where it means the same.

#include <string>
#include <string_view>

namespace puma_blocks::viewer {

/// Appends `text` to `out` as a JSON string literal, quotes included, with '<' as \u003c. Escapes as
/// nlohmann::json's dump does (ensure_ascii off: \", \\, \b \f \n \r \t, other control characters \u00xx,
/// UTF-8 as it is); text that is not valid UTF-8 gets U+FFFD in place of its bad bytes, as dump's replace
/// handler gives. Made for megabytes of script (three.js): it copies runs of plain bytes at once.
void appendScriptJsonString(std::string& out, std::string_view text);

/// A valid JSON document's text with every '<' as \u003c (each can only be inside a string), else unchanged.
std::string scriptJsonText(std::string_view json_text);

}  // namespace puma_blocks::viewer
