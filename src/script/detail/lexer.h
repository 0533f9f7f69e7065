#pragma once
// Tokens and comments of an Adam script. The lexer keeps comments (with the tokens they
// follow) and blank lines so that `adam fmt` can put them back. The text is UTF-8 (a byte
// order mark may open it); outside comments only ASCII is allowed.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/diagnostic.h"

namespace adam::script::detail {

enum class Tok : std::uint8_t {
  end,
  name,
  number,
  face,
  // punctuation
  lbrace,
  rbrace,
  arrow,
  colon,
  dot,
  star,
  // keywords
  kw_robot,
  kw_part,
  kw_body,
  kw_control,
  kw_module,
  kw_use,
  kw_as,
  kw_angle,
  kw_orient,
  kw_default,
  kw_amplitude,
  kw_frequency,
  kw_phase,
  kw_rigid,
  kw_elastic,
  kw_powered,
};

struct Token {
  std::string_view text;
  int line = 1;
  int column = 1;             ///< in characters (UTF-8 code points), not bytes
  Tok kind = Tok::end;
  bool blank_before = false;  ///< an empty line separates it from what came before
  bool malformed = false;     ///< a bad number or name, already reported by the lexer
};

struct Comment {
  std::string text;           ///< from '#' to the end of the line, trailing spaces cut
  int line = 1;
  int prev_token = -1;        ///< index of the token before it, -1 at the start of the file
  bool own_line = false;      ///< nothing but the comment on its line
  bool blank_before = false;
};

struct Lexed {
  std::vector<Token> tokens;  ///< always ends with Tok::end
  std::vector<Comment> comments;
  core::Diagnostics diagnostics;
};

/// Stops after `max_errors` diagnostics, the end token where it stopped.
Lexed lex(std::string_view text, const std::string& file, int max_errors);

/// "'{'", "name 'leg'", "number 1.5", "end of file", ... for error messages.
std::string describe(const Token& token);

/// The spelling of a token kind for "expected ..." messages: "'{'", "a name", ...
std::string spelling(Tok kind);

bool is_reserved(std::string_view word);

}  // namespace adam::script::detail
