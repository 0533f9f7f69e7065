#include "script/detail/lexer.h"

#include <array>
#include <cctype>
#include <utility>

namespace adam::script::detail {

namespace {

constexpr std::array<std::pair<std::string_view, Tok>, 16> kKeywords = {{
    {"robot", Tok::kw_robot},
    {"part", Tok::kw_part},
    {"body", Tok::kw_body},
    {"control", Tok::kw_control},
    {"module", Tok::kw_module},
    {"use", Tok::kw_use},
    {"as", Tok::kw_as},
    {"angle", Tok::kw_angle},
    {"orient", Tok::kw_orient},
    {"default", Tok::kw_default},
    {"amplitude", Tok::kw_amplitude},
    {"frequency", Tok::kw_frequency},
    {"phase", Tok::kw_phase},
    {"rigid", Tok::kw_rigid},
    {"elastic", Tok::kw_elastic},
    {"powered", Tok::kw_powered},
}};

bool is_name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

bool is_face(std::string_view w) { return w.size() == 2 && w[0] == 'P' && is_digit(w[1]); }

// digits [. digits] [(e|E) [+|-] digits], after an optional sign
bool is_number(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  const auto digits = [&] {
    const std::size_t start = i;
    while (i < s.size() && is_digit(s[i])) ++i;
    return i > start;
  };
  if (!digits()) return false;
  if (i < s.size() && s[i] == '.') {
    ++i;
    if (!digits()) return false;
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == s.size();
}

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& file) : m_text(text), m_file(file) {}

  Lexed run() {
    while (true) {
      skip_space();
      if (m_pos >= m_text.size()) break;
      const char c = m_text[m_pos];
      if (c == '#') {
        comment();
      } else {
        token();
      }
    }
    push(Tok::end, m_pos, m_pos);
    return std::move(m_out);
  }

 private:
  void skip_space() {
    while (m_pos < m_text.size()) {
      const char c = m_text[m_pos];
      if (c == '\n') {
        ++m_pos;
        ++m_line;
        m_line_start = m_pos;
        if (m_line_has_item) m_line_has_item = false;
        else if (m_seen_item) m_blank = true;
      } else if (c == ' ' || c == '\t' || c == '\r') {
        ++m_pos;
      } else {
        break;
      }
    }
  }

  int column(std::size_t pos) const { return static_cast<int>(pos - m_line_start) + 1; }

  void comment() {
    const std::size_t start = m_pos;
    while (m_pos < m_text.size() && m_text[m_pos] != '\n') ++m_pos;
    std::size_t end = m_pos;
    while (end > start && (m_text[end - 1] == ' ' || m_text[end - 1] == '\t' || m_text[end - 1] == '\r')) --end;
    Comment c;
    c.text = std::string(m_text.substr(start, end - start));
    c.line = m_line;
    c.prev_token = static_cast<int>(m_out.tokens.size()) - 1;
    c.own_line = !m_line_has_item;
    c.blank_before = m_blank;
    m_out.comments.push_back(std::move(c));
    mark_item();
  }

  void mark_item() {
    m_line_has_item = true;
    m_seen_item = true;
    m_blank = false;
  }

  void push(Tok kind, std::size_t start, std::size_t end) {
    Token t;
    t.kind = kind;
    t.text = m_text.substr(start, end - start);
    t.line = m_line;
    t.column = column(start);
    t.blank_before = m_blank;
    m_out.tokens.push_back(t);
    if (kind != Tok::end) mark_item();
  }

  void token() {
    const std::size_t start = m_pos;
    const char c = m_text[m_pos];
    const char next = m_pos + 1 < m_text.size() ? m_text[m_pos + 1] : '\0';
    if (c == '-' && next == '>') {
      m_pos += 2;
      push(Tok::arrow, start, m_pos);
    } else if (is_digit(c) || ((c == '-' || c == '+' || c == '.') && (is_digit(next) || c != '.'))) {
      number();
    } else if (is_name_start(c)) {
      while (m_pos < m_text.size() && is_name_char(m_text[m_pos])) ++m_pos;
      const std::string_view word = m_text.substr(start, m_pos - start);
      Tok kind = is_face(word) ? Tok::face : Tok::name;
      for (const auto& [kw, tok] : kKeywords)
        if (kw == word) kind = tok;
      push(kind, start, m_pos);
    } else if (c == '{' || c == '}' || c == ':' || c == '.' || c == '*') {
      ++m_pos;
      const Tok kind = c == '{' ? Tok::lbrace : c == '}' ? Tok::rbrace : c == ':' ? Tok::colon
                       : c == '.' ? Tok::dot : Tok::star;
      push(kind, start, m_pos);
    } else {
      bad_character(start);
    }
  }

  void number() {
    // take the whole word so that "30abc" or "1.2.3" is one bad number, not three tokens
    const std::size_t start = m_pos;
    ++m_pos;
    while (m_pos < m_text.size()) {
      const char c = m_text[m_pos];
      const char prev = m_text[m_pos - 1];
      if (is_name_char(c) || c == '.' || ((c == '+' || c == '-') && (prev == 'e' || prev == 'E')))
        ++m_pos;
      else
        break;
    }
    const std::string_view word = m_text.substr(start, m_pos - start);
    if (word.size() == 1 && (word[0] == '-' || word[0] == '+')) {
      bad_character(start);
      return;
    }
    push(Tok::number, start, m_pos);
    if (!is_number(word)) {
      m_out.diagnostics.push_back(core::error_at(
          m_file, m_line, column(start), "malformed number '" + std::string(word) + "'"));
      m_out.tokens.back().malformed = true;
    }
  }

  void bad_character(std::size_t start) {
    // one whole UTF-8 sequence, so the message shows the character
    std::size_t end = start + 1;
    while (end < m_text.size() && (static_cast<unsigned char>(m_text[end]) & 0xC0) == 0x80) ++end;
    m_out.diagnostics.push_back(core::error_at(
        m_file, m_line, column(start),
        "unexpected character '" + std::string(m_text.substr(start, end - start)) + "'"));
    m_pos = end;
    mark_item();
  }

  std::string_view m_text;
  const std::string& m_file;
  std::size_t m_pos = 0;
  std::size_t m_line_start = 0;
  int m_line = 1;
  bool m_line_has_item = false;  // a token or comment already stands on this line
  bool m_seen_item = false;
  bool m_blank = false;          // an empty line since the last item
  Lexed m_out;
};

}  // namespace

Lexed lex(std::string_view text, const std::string& file) { return Lexer(text, file).run(); }

std::string spelling(Tok kind) {
  switch (kind) {
    case Tok::end: return "end of file";
    case Tok::name: return "a name";
    case Tok::number: return "a number";
    case Tok::face: return "a face P0-P9";
    case Tok::lbrace: return "'{'";
    case Tok::rbrace: return "'}'";
    case Tok::arrow: return "'->'";
    case Tok::colon: return "':'";
    case Tok::dot: return "'.'";
    case Tok::star: return "'*'";
    default: break;
  }
  for (const auto& [kw, tok] : kKeywords)
    if (tok == kind) return "'" + std::string(kw) + "'";
  return "?";
}

std::string describe(const Token& token) {
  switch (token.kind) {
    case Tok::end: return "end of file";
    case Tok::name: return "name '" + std::string(token.text) + "'";
    case Tok::number: return "number " + std::string(token.text);
    case Tok::face: return "face " + std::string(token.text);
    case Tok::lbrace:
    case Tok::rbrace:
    case Tok::arrow:
    case Tok::colon:
    case Tok::dot:
    case Tok::star: return "'" + std::string(token.text) + "'";
    default: return "keyword '" + std::string(token.text) + "'";
  }
}

bool is_reserved(std::string_view word) {
  if (is_face(word)) return true;
  for (const auto& [kw, tok] : kKeywords)
    if (kw == word) return true;
  return false;
}

}  // namespace adam::script::detail
