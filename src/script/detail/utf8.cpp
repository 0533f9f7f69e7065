#include "script/detail/utf8.h"

#include <array>
#include <cstdio>
#include <utility>

namespace adam::script::detail {

namespace {

using Range = std::pair<char32_t, char32_t>;

// letters of the main scripts after ASCII, as whole Unicode blocks (x and ÷ excepted)
constexpr std::array<Range, 17> kForeignLetters = {{
    {0x00C0, 0x00D6}, {0x00D8, 0x00F6}, {0x00F8, 0x024F},  // Latin-1 letters, Latin Extended
    {0x0370, 0x03FF}, {0x0400, 0x052F}, {0x0531, 0x0587},  // Greek, Cyrillic, Armenian
    {0x05D0, 0x05EA}, {0x0620, 0x064A}, {0x0900, 0x0DFF},  // Hebrew, Arabic, Indic
    {0x0E00, 0x0E7F}, {0x10A0, 0x10FF}, {0x1E00, 0x1FFF},  // Thai, Georgian, Latin and Greek Extended
    {0x3040, 0x30FF}, {0x3400, 0x4DBF}, {0x4E00, 0x9FFF},  // kana, CJK
    {0xAC00, 0xD7A3}, {0x20000, 0x2FA1F},                  // Hangul, CJK Extension B-F
}};

// characters a terminal shows as nothing, as space, or that change how it shows what
// follows (controls, format and bidirectional marks, combining marks, private use)
constexpr std::array<Range, 23> kInvisible = {{
    {0x0080, 0x00A0}, {0x00AD, 0x00AD}, {0x0300, 0x036F}, {0x061C, 0x061C}, {0x115F, 0x1160},
    {0x1680, 0x1680}, {0x180B, 0x180E}, {0x2000, 0x200F}, {0x2028, 0x202F}, {0x205F, 0x206F},
    {0x20D0, 0x20FF}, {0x2800, 0x2800}, {0x3000, 0x3000}, {0x3164, 0x3164}, {0xE000, 0xF8FF},
    {0xFE00, 0xFE0F}, {0xFE20, 0xFE2F}, {0xFEFF, 0xFEFF}, {0xFFA0, 0xFFA0}, {0xFFF0, 0xFFFF},
    {0x1D173, 0x1D17A}, {0xE0000, 0xE0FFF}, {0xF0000, 0x10FFFF},
}};

template <std::size_t N>
bool in(const std::array<Range, N>& ranges, char32_t code) {
  for (const auto& [lo, hi] : ranges)
    if (code >= lo && code <= hi) return true;
  return false;
}

std::string hex(const char* format, unsigned value) {
  char buf[16];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

}  // namespace

Utf8Char utf8_char_at(std::string_view text, std::size_t pos) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(pos);
  const Utf8Char stray{1, lead, false};
  if (lead < 0x80) return {1, lead, true};
  std::size_t size = 0;
  char32_t code = 0;
  char32_t smallest = 0;  // below it the sequence is an overlong spelling
  if ((lead & 0xE0) == 0xC0) {
    size = 2;
    code = lead & 0x1Fu;
    smallest = 0x80;
  } else if ((lead & 0xF0) == 0xE0) {
    size = 3;
    code = lead & 0x0Fu;
    smallest = 0x800;
  } else if ((lead & 0xF8) == 0xF0) {
    size = 4;
    code = lead & 0x07u;
    smallest = 0x10000;
  } else {
    return stray;
  }
  if (size > text.size() - pos) return stray;
  for (std::size_t k = 1; k < size; ++k) {
    const unsigned char next = byte(pos + k);
    if ((next & 0xC0) != 0x80) return stray;
    code = (code << 6) | (next & 0x3Fu);
  }
  if (code < smallest || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return stray;
  return {size, code, true};
}

bool is_foreign_letter(char32_t code) { return in(kForeignLetters, code); }

std::string quote_char(const Utf8Char& c, std::string_view bytes) {
  const auto code = static_cast<unsigned>(c.code);
  if (!c.valid || code < 0x20 || code == 0x7F) return hex("'\\x%02x'", code);
  if (code < 0x80) return "'" + std::string(1, static_cast<char>(code)) + "'";
  const std::string u = hex("U+%04X", code);
  if (in(kInvisible, c.code)) return u;
  return "'" + std::string(bytes.substr(0, c.size)) + "' (" + u + ")";
}

}  // namespace adam::script::detail
