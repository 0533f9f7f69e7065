#include "script/parser.h"

#include <cmath>

#include "core/numbers.h"

namespace adam::script {

using detail::Tok;
using detail::Token;

namespace {

// one more module encloses what is read while it lives
struct Deeper {
  int& depth;
  explicit Deeper(int& d) : depth(++d) {}
  ~Deeper() { --depth; }
  Deeper(const Deeper&) = delete;
  Deeper& operator=(const Deeper&) = delete;
};

bool is_top_keyword(Tok k) { return k == Tok::kw_part || k == Tok::kw_body || k == Tok::kw_control; }
bool is_field(Tok k) { return k == Tok::kw_amplitude || k == Tok::kw_frequency || k == Tok::kw_phase; }

// Recursive descent without exceptions: a syntax error sets m_failed and every rule
// returns at once (!ok()) up to the nearest recovery point, which clears it and skips to
// a place where reading can go on. m_stop (too many errors, too deep) returns to the top.
class Parser {
 public:
  Parser(detail::Lexed lexed, const std::string& file)
      : m_tokens(std::move(lexed.tokens)), m_file(file), m_diags(std::move(lexed.diagnostics)) {
    m_doc.comments = std::move(lexed.comments);
    m_doc.blank_before_token.reserve(m_tokens.size());
    for (const auto& t : m_tokens) m_doc.blank_before_token.push_back(t.blank_before);
    m_errors = static_cast<int>(m_diags.size());
  }

  Document run(core::Diagnostics& diagnostics) {
    if (m_errors >= kMaxErrors) {
      m_pos = m_tokens.size() - 1;  // where the lexer stopped
      stop(true);
    } else {
      file();
    }
    if (m_stop && m_too_many)
      m_diags.push_back(core::error_at(m_file, m_stop_loc.line, m_stop_loc.column,
                                       "too many errors (" + std::to_string(kMaxErrors) + "), stopping"));
    diagnostics = std::move(m_diags);
    return std::move(m_doc);
  }

 private:
  // [tokens]
  const Token& peek(std::size_t ahead = 0) const {
    return m_tokens[std::min(m_pos + ahead, m_tokens.size() - 1)];
  }
  int index() const { return static_cast<int>(m_pos); }
  bool at(Tok k) const { return peek().kind == k; }
  const Token& take() {
    const Token& t = m_tokens[m_pos];
    if (m_pos + 1 < m_tokens.size()) ++m_pos;
    return t;
  }
  static Loc loc(const Token& t) { return {t.line, t.column}; }

  // [errors]
  bool ok() const { return !m_failed && !m_stop; }
  void stop(bool too_many) {
    m_stop = true;
    m_too_many = too_many;
    m_stop_loc = loc(peek());
  }
  void report(const Token& t, std::string message) { report_at(loc(t), std::move(message)); }
  void report_at(Loc where, std::string message) {
    if (m_stop) return;
    if (m_diags.empty()) m_diags.reserve(static_cast<std::size_t>(kMaxErrors) + 1);  // and the last line
    m_diags.push_back(core::error_at(m_file, where.line, where.column, std::move(message)));
    if (++m_errors >= kMaxErrors) stop(true);
  }
  void fail(const std::string& expected) {
    // one syntax error per token: the recovery that follows may meet it again, and the
    // lexer has already reported a malformed one
    if (m_pos != m_last_error_pos) {
      m_last_error_pos = m_pos;
      if (!peek().malformed) report(peek(), "expected " + expected + ", found " + detail::describe(peek()));
    }
    m_failed = true;
  }
  // whether a rule failed; if so it is forgotten, and the caller recovers
  bool recovered() {
    const bool failed = m_failed;
    m_failed = false;
    return failed;
  }
  void expect(Tok k) {
    if (!at(k)) return fail(detail::spelling(k));
    take();
  }

  std::string name(const char* what) {
    if (at(Tok::name)) return std::string(take().text);
    std::string expected = std::string("a name for the ") + what;
    if (peek().kind == Tok::face) expected += " (face names are reserved)";
    else if (peek().kind >= Tok::kw_robot) expected += " (keywords are reserved)";
    fail(expected);
    return {};
  }

  double number(const char* what) {
    if (!at(Tok::number)) {
      fail(std::string("a number for ") + what);
      return 0.0;
    }
    const Token& t = take();
    if (t.malformed) return 0.0;  // the lexer has said so
    const auto value = core::parse_double(t.text);
    if (!value) {
      report(t, std::string(what) + " " + std::string(t.text) + " is too large for a number");
      return 0.0;
    }
    return *value;
  }

  // [recovery]
  // skips the rest of a broken attachment: to the next face or '}' of this block
  void sync_block() {
    int depth = 0;
    while (!at(Tok::end) && !is_top_keyword(peek().kind)) {
      const Tok k = peek().kind;
      // an attachment starts at a face that is not the child face after '->'
      const bool starts_attach = k == Tok::face && m_pos != m_last_error_pos && m_tokens[m_pos - 1].kind != Tok::arrow;
      if (depth == 0 && (k == Tok::rbrace || starts_attach)) return;
      if (k == Tok::lbrace) ++depth;
      if (k == Tok::rbrace) --depth;
      take();
    }
  }
  void sync_top() {
    if (m_pos == m_last_error_pos && !at(Tok::end) && !is_top_keyword(peek().kind)) take();
    while (!at(Tok::end) && !is_top_keyword(peek().kind)) take();
  }
  void sync_control() {
    if (m_pos == m_last_error_pos && !at(Tok::end) && !at(Tok::rbrace) && !is_top_keyword(peek().kind)) take();
    while (!at(Tok::end) && !is_top_keyword(peek().kind) && !at(Tok::rbrace)) {
      const Tok k = peek().kind;
      const bool after_dot = m_pos > 0 && m_tokens[m_pos - 1].kind == Tok::dot;
      if (k == Tok::kw_default || ((k == Tok::name || k == Tok::star) && !after_dot)) return;
      take();
    }
  }

  // [grammar]
  void file() {
    header();
    if (recovered()) sync_top();
    bool has_body = false;
    while (!m_stop && !at(Tok::end)) {
      const Token& t = peek();
      if (t.kind == Tok::kw_part) {
        if (has_body) report(t, "parts must be declared before the body");
        if (ok()) part();
      } else if (t.kind == Tok::kw_body) {
        if (has_body) report(t, "a robot has one body; found a second 'body'");
        has_body = true;
        if (ok()) body();
      } else if (t.kind == Tok::kw_control) {
        if (!has_body) report(t, "the control section comes after the body");
        if (m_doc.has_control) report(t, "a robot has one control section; found a second 'control'");
        if (ok()) control();
      } else {
        fail(has_body ? "'control' or end of file" : "'part' or 'body'");
      }
      if (recovered()) sync_top();
    }
    if (!has_body) report(peek(), "expected 'body', found end of file");
  }

  void header() {
    if (!at(Tok::kw_robot)) return fail("'robot' and the robot's name at the start of the file");
    const int first = index();
    take();
    m_doc.name_loc = loc(peek());
    m_doc.name = name("robot");
    if (!ok()) return;
    m_doc.header = {first, index() - 1};
  }

  void part() {
    Part p;
    p.header.first = index();
    take();
    p.name_loc = loc(peek());
    p.name = name("part");
    if (!ok()) return;
    expect(Tok::lbrace);
    if (!ok()) return;
    p.header.last = index() - 1;
    p.root = node("part root");
    if (!ok()) return;
    p.close = {index(), index()};
    if (!at(Tok::rbrace)) return fail("'}' to close part '" + p.name + "'");
    take();
    m_doc.parts.push_back(std::move(p));
  }

  void body() {
    m_doc.body_loc = loc(peek());
    m_doc.body_header.first = index();
    take();
    expect(Tok::lbrace);
    if (!ok()) return;
    m_doc.body_header.last = index() - 1;
    m_doc.body = node("body root");
    if (!ok()) return;
    m_doc.body_close = {index(), index()};
    if (!at(Tok::rbrace)) return fail("'}' to close the body");
    take();
  }

  Node node(const char* where) {
    if (m_depth == kMaxNesting && (at(Tok::kw_module) || at(Tok::kw_use))) {
      report(peek(), "nested " + std::to_string(kMaxNesting + 1) + " levels deep, more than the limit of " +
                         std::to_string(kMaxNesting));
      if (!m_stop) stop(false);
      return {};
    }
    if (at(Tok::kw_module)) return module();
    if (at(Tok::kw_use)) return use();
    fail(std::string("'module' or 'use' for the ") + where);
    return {};
  }

  Node use() {
    Node n;
    n.is_use = true;
    n.header.first = index();
    take();
    n.part_loc = loc(peek());
    n.part = name("part to use");
    if (!ok()) return n;
    expect(Tok::kw_as);
    if (!ok()) return n;
    n.name_loc = loc(peek());
    n.name = name("part instance");
    n.header.last = index() - 1;
    return n;
  }

  Node module() {
    Node n;
    n.header.first = index();
    take();
    n.name_loc = loc(peek());
    n.name = name("module");
    if (!ok()) return n;
    switch (peek().kind) {
      case Tok::kw_rigid: n.kind = robot::Kind::rigid; break;
      case Tok::kw_elastic: n.kind = robot::Kind::elastic; break;
      case Tok::kw_powered: n.kind = robot::Kind::powered; break;
      default: fail("the joint kind 'rigid', 'elastic' or 'powered'"); return n;
    }
    take();
    if (at(Tok::kw_angle)) {
      take();
      n.angle_loc = loc(peek());
      const Token& t = peek();
      n.angle = number("the angle");
      if (!ok()) return n;
      if (!t.malformed && !(n.angle >= -robot::kMaxAngle && n.angle <= robot::kMaxAngle))
        report(t, "angle " + std::string(t.text) + " outside [-90, 90]");
      if (!ok()) return n;
    }
    n.header.last = index() - 1;
    if (!at(Tok::lbrace)) return n;
    take();
    n.header.last = index() - 1;
    {
      const Deeper inside(m_depth);
      while (!at(Tok::rbrace)) {
        if (at(Tok::end) || is_top_keyword(peek().kind)) {
          fail("'}' to close module '" + n.name + "'");
          return n;
        }
        Attach a = attach();
        if (recovered()) sync_block();
        else if (!m_stop) n.children.push_back(std::move(a));
        if (m_stop) return n;
      }
    }
    if (n.children.empty()) {
      n.header.last = index();  // "{}" is dropped in print; keep its comments on this line
    } else {
      n.close = {index(), index()};
    }
    take();
    return n;
  }

  int face(Loc& where) {
    if (!at(Tok::face)) {
      fail("a face P0-P9");
      return 0;
    }
    where = loc(peek());
    return take().text[1] - '0';
  }

  Attach attach() {
    Attach a;
    a.first_token = index();
    if (!at(Tok::face)) {
      fail("a face P0-P9 to attach to, or '}'");
      return a;
    }
    a.parent_face = face(a.parent_face_loc);
    expect(Tok::arrow);
    if (!ok()) return a;
    a.child_face = face(a.child_face_loc);
    if (!ok()) return a;
    if (at(Tok::kw_orient)) {
      take();
      a.orient_loc = loc(peek());
      if (!at(Tok::number)) {
        fail("an orient 0-3");
        return a;
      }
      const Token& t = take();
      const auto value = core::parse_double(t.text);
      if (t.malformed) {
        // the lexer has said so
      } else if (t.text.find_first_of(".eE") != std::string_view::npos || !value || *value != std::floor(*value)) {
        report(t, "orient must be a whole number 0-3, found " + std::string(t.text));
      } else if (*value < 0 || *value > 3) {
        report(t, "orient " + std::string(t.text) + " outside [0, 3]");
      } else {
        a.orient = static_cast<int>(*value);
      }
      if (!ok()) return a;
    }
    expect(Tok::colon);
    if (!ok()) return a;
    a.node = node("attached node");
    return a;
  }

  void control() {
    m_doc.has_control = true;
    m_doc.control_header.first = index();
    take();
    expect(Tok::lbrace);
    if (!ok()) return;
    m_doc.control_header.last = index() - 1;
    while (!at(Tok::rbrace)) {
      if (at(Tok::end) || is_top_keyword(peek().kind)) return fail("'}' to close the control section");
      Setting s = setting();
      if (recovered()) sync_control();
      else if (!m_stop) m_doc.control.push_back(std::move(s));
      if (m_stop) return;
    }
    m_doc.control_close = {index(), index()};
    take();
  }

  Setting setting() {
    Setting s;
    s.span.first = index();
    s.loc = loc(peek());
    if (at(Tok::kw_default)) {
      take();
      s.is_default = true;
    } else {
      while (true) {
        if (!at(Tok::name) && !at(Tok::star)) {
          fail(s.selector.empty() ? "'default', a module path or '*' to start a setting, or '}'"
                                  : "a name or '*' after '.'");
          return s;
        }
        s.selector.emplace_back(take().text);
        if (!at(Tok::dot)) break;
        take();
      }
    }
    while (is_field(peek().kind)) {
      FieldValue f;
      const Tok k = take().kind;
      f.field = k == Tok::kw_amplitude ? Field::amplitude : k == Tok::kw_frequency ? Field::frequency : Field::phase;
      const char* what = k == Tok::kw_amplitude ? "amplitude" : k == Tok::kw_frequency ? "frequency" : "phase";
      f.loc = loc(peek());
      const Token& t = peek();
      f.value = number(what);
      if (!ok()) return s;
      const double low = f.field == Field::phase ? -kMaxPhase : 0.0;
      const double high = f.field == Field::amplitude ? kMaxAmplitude
                          : f.field == Field::frequency ? kMaxFrequency : kMaxPhase;
      if (!t.malformed && !(f.value >= low && f.value <= high))
        report(t, std::string(what) + " " + std::string(t.text) + " outside [" + core::format_double(low) + ", " +
                      core::format_double(high) + "]");
      if (!ok()) return s;
      s.fields.push_back(f);
    }
    s.span.last = index() - 1;
    // a name followed by a number is a misspelt field, not the next setting
    if (at(Tok::name) && peek(1).kind == Tok::number) {
      m_last_error_pos = m_pos;
      report(peek(), "unknown field '" + std::string(peek().text) + "': expected 'amplitude', 'frequency' or 'phase'");
      m_failed = true;
      return s;
    }
    if (!at(Tok::rbrace) && !at(Tok::kw_default) && !at(Tok::name) && !at(Tok::star) && !at(Tok::end) &&
        !is_top_keyword(peek().kind))
      fail("'amplitude', 'frequency', 'phase', the next setting or '}'");
    return s;
  }

  std::vector<Token> m_tokens;
  std::size_t m_pos = 0;
  std::size_t m_last_error_pos = static_cast<std::size_t>(-1);
  const std::string& m_file;
  core::Diagnostics m_diags;
  int m_errors = 0;
  int m_depth = 0;         // modules enclosing the node being read, in its block
  bool m_failed = false;   // a syntax error not yet recovered from
  bool m_stop = false;     // nothing more is read
  bool m_too_many = false; // m_stop because kMaxErrors were reported
  Loc m_stop_loc;          // where reading stopped
  Document m_doc;
};

}  // namespace

Document parse(std::string_view text, const std::string& file, core::Diagnostics& diagnostics) {
  return Parser(detail::lex(text, file, kMaxErrors), file).run(diagnostics);
}

core::Result<Document> parse(std::string_view text, const std::string& file) {
  core::Diagnostics diagnostics;
  Document doc = parse(text, file, diagnostics);
  if (!diagnostics.empty()) return diagnostics;
  return doc;
}

std::string selector_text(const Setting& setting) {
  if (setting.is_default) return "default";
  std::string out;
  for (const auto& seg : setting.selector) {
    if (!out.empty()) out += ".";
    out += seg;
  }
  return out;
}

}  // namespace adam::script
