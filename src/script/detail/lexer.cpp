#include "script/detail/lexer.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>

#include "script/detail/utf8.h"

namespace adam::script::detail {

namespace {

// sorted by length, so that a word is only compared with the keywords of its own length
constexpr std::array<std::pair<std::string_view, Tok>, 16> kKeywords = {{
    {"as", Tok::kw_as},
    {"use", Tok::kw_use},
    {"part", Tok::kw_part},
    {"body", Tok::kw_body},
    {"robot", Tok::kw_robot},
    {"angle", Tok::kw_angle},
    {"phase", Tok::kw_phase},
    {"rigid", Tok::kw_rigid},
    {"module", Tok::kw_module},
    {"orient", Tok::kw_orient},
    {"control", Tok::kw_control},
    {"default", Tok::kw_default},
    {"elastic", Tok::kw_elastic},
    {"powered", Tok::kw_powered},
    {"amplitude", Tok::kw_amplitude},
    {"frequency", Tok::kw_frequency},
}};
constexpr std::size_t kLongestKeyword = 9;

// kByLength[n] is the first keyword of length n or more
constexpr std::array<std::size_t, kLongestKeyword + 2> kByLength = [] {
  std::array<std::size_t, kLongestKeyword + 2> first{};
  for (std::size_t n = 0; n < first.size(); ++n) {
    first[n] = kKeywords.size();
    for (std::size_t k = kKeywords.size(); k-- > 0;)
      if (kKeywords[k].first.size() >= n) first[n] = k;
  }
  return first;
}();

// classes of ASCII characters, whatever the locale; one look-up per character
constexpr std::uint8_t kSpace = 1, kNameStart = 2, kNameChar = 4;
constexpr std::array<std::uint8_t, 256> kClasses = [] {
  std::array<std::uint8_t, 256> t{};
  const auto set = [&t](char c, int classes) { t[static_cast<unsigned char>(c)] = static_cast<std::uint8_t>(classes); };
  for (char c = 'a'; c <= 'z'; ++c) set(c, kNameStart | kNameChar);
  for (char c = 'A'; c <= 'Z'; ++c) set(c, kNameStart | kNameChar);
  for (char c = '0'; c <= '9'; ++c) set(c, kNameChar);
  set('_', kNameStart | kNameChar);
  for (char c : {' ', '\t', '\r'}) set(c, kSpace);
  return t;
}();

bool is(char c, std::uint8_t cls) { return (kClasses[static_cast<unsigned char>(c)] & cls) != 0; }
bool is_name_start(char c) { return is(c, kNameStart); }
bool is_name_char(char c) { return is(c, kNameChar); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

bool is_face(std::string_view w) { return w.size() == 2 && w[0] == 'P' && is_digit(w[1]); }

Tok word_kind(std::string_view word) {
  if (is_face(word)) return Tok::face;
  if (word.size() > kLongestKeyword) return Tok::name;
  for (std::size_t k = kByLength[word.size()]; k < kByLength[word.size() + 1]; ++k)
    if (kKeywords[k].first == word) return kKeywords[k].second;
  return Tok::name;
}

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
  Lexer(std::string_view text, const std::string& file, int max_errors)
      : m_text(text), m_file(file), m_max_errors(max_errors) {}

  Lexed run() {
    m_out.tokens.reserve(m_text.size() / 4 + 1);  // a token and its space take about four bytes
    // a byte order mark may open the file; columns count from after it
    if (m_text.substr(0, kBom.size()) == kBom) m_pos = m_line_start = kBom.size();
    while (static_cast<int>(m_out.diagnostics.size()) < m_max_errors) {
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
  static constexpr std::string_view kBom = "\xEF\xBB\xBF";

  void skip_space() {
    while (m_pos < m_text.size()) {
      const char c = m_text[m_pos];
      if (c == '\n') {
        ++m_pos;
        ++m_line;
        m_line_start = m_pos;
        m_extra = 0;
        if (m_line_has_item) m_line_has_item = false;
        else if (m_seen_item) m_blank = true;
      } else if (is(c, kSpace)) {
        ++m_pos;
      } else {
        break;
      }
    }
  }

  // in characters, not bytes: m_extra counts the bytes of this line, before the position
  // being read, that are not the first of their character
  int column(std::size_t pos) const { return static_cast<int>(pos - m_line_start - m_extra) + 1; }
  void passed(const Utf8Char& c) { m_extra += c.size - 1; }

  void error(std::size_t at, std::string message) {
    if (m_out.diagnostics.empty()) m_out.diagnostics.reserve(static_cast<std::size_t>(m_max_errors) + 1);
    m_out.diagnostics.push_back(core::error_at(m_file, m_line, column(at), std::move(message)));
  }

  void comment() {
    const std::size_t start = m_pos;
    m_pos = std::min(m_text.find('\n', m_pos), m_text.size());
    // only the end of the file can follow a comment on its line and need a column
    if (m_pos == m_text.size())
      for (std::size_t i = start; i < m_pos;) {
        const Utf8Char c = utf8_char_at(m_text, i);
        passed(c);
        i += c.size;
      }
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

  // a letter of another script, which makes a bad name rather than a stray character
  bool foreign_letter_at(std::size_t pos) const {
    if (static_cast<unsigned char>(m_text[pos]) < 0x80) return false;
    const Utf8Char c = utf8_char_at(m_text, pos);
    return c.valid && is_foreign_letter(c.code);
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
    } else if (is_name_start(c) || foreign_letter_at(m_pos)) {
      word();
    } else if (c == '{' || c == '}' || c == ':' || c == '.' || c == '*') {
      ++m_pos;
      const Tok kind = c == '{' ? Tok::lbrace : c == '}' ? Tok::rbrace : c == ':' ? Tok::colon
                       : c == '.' ? Tok::dot : Tok::star;
      push(kind, start, m_pos);
    } else {
      bad_character(start);
    }
  }

  // a name, keyword or face; letters of other scripts glued to it make one bad name
  void word() {
    const std::size_t start = m_pos;
    std::size_t foreign = std::string_view::npos;  // its first character that is not ASCII
    std::size_t extra = 0;  // for m_extra, once the word's own column is taken
    while (m_pos < m_text.size()) {
      if (is_name_char(m_text[m_pos])) {
        ++m_pos;
      } else if (foreign_letter_at(m_pos)) {
        if (foreign == std::string_view::npos) foreign = m_pos;
        const std::size_t size = utf8_char_at(m_text, m_pos).size;
        extra += size - 1;
        m_pos += size;
      } else {
        break;
      }
    }
    const std::string_view word = m_text.substr(start, m_pos - start);
    if (foreign != std::string_view::npos) {
      push(Tok::name, start, m_pos);
      m_out.tokens.back().malformed = true;
      const std::string letter = quote_char(utf8_char_at(m_text, foreign), m_text.substr(foreign));
      error(start, "invalid name '" + std::string(word) + "': names are ASCII letters, digits and '_', not " + letter);
      m_extra += extra;
      return;
    }
    push(word_kind(word), start, m_pos);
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
      error(start, "malformed number '" + std::string(word) + "'");
      m_out.tokens.back().malformed = true;
    }
  }

  // one whole UTF-8 character or one stray byte, never echoed raw (quote_char)
  void bad_character(std::size_t start) {
    const Utf8Char c = utf8_char_at(m_text, start);
    const std::string shown = quote_char(c, m_text.substr(start));
    if (!c.valid)
      error(start, "unexpected byte " + shown + ": the file is not UTF-8 text");
    else if (c.code == 0xFEFF)
      error(start, "unexpected byte order mark U+FEFF: it may only open the file");
    else
      error(start, "unexpected character " + shown);
    passed(c);
    m_pos = start + c.size;
    mark_item();
  }

  std::string_view m_text;
  const std::string& m_file;
  int m_max_errors;
  std::size_t m_pos = 0;
  std::size_t m_line_start = 0;
  std::size_t m_extra = 0;  // bytes on this line after the first of each character read
  int m_line = 1;
  bool m_line_has_item = false;  // a token or comment already stands on this line
  bool m_seen_item = false;
  bool m_blank = false;          // an empty line since the last item
  Lexed m_out;
};

}  // namespace

Lexed lex(std::string_view text, const std::string& file, int max_errors) {
  return Lexer(text, file, max_errors).run();
}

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

bool is_reserved(std::string_view word) { return word_kind(word) != Tok::name; }

}  // namespace adam::script::detail
