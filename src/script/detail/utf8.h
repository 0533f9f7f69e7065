#pragma once
// UTF-8 as the lexer needs it: whole characters for columns and messages, and a safe
// spelling of any character or stray byte for the terminal.

#include <cstddef>
#include <string>
#include <string_view>

namespace adam::script::detail {

/// One character of the text: a valid UTF-8 sequence, or one byte that is not part of one.
struct Utf8Char {
  std::size_t size = 1;   ///< bytes, in [1, 4]
  char32_t code = 0;      ///< the code point; the byte itself when !valid
  bool valid = true;
};

/// The character starting at byte `pos` (< text.size()).
Utf8Char utf8_char_at(std::string_view text, std::size_t pos);

/// Whether a code point is a letter of a script other than ASCII's (Latin with accents,
/// Greek, Cyrillic, CJK, ...): such a character glued to a name makes one bad name.
bool is_foreign_letter(char32_t code);

/// How a message shows a character: 'a', '\x00' (controls), 'ö' (U+00F6) and U+200B alone
/// for characters that would not show or would change the terminal; stray bytes as '\xff'.
std::string quote_char(const Utf8Char& c, std::string_view bytes);

}  // namespace adam::script::detail
