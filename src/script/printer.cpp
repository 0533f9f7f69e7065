#include "script/printer.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/numbers.h"

namespace adam::script {

namespace {

using core::format_double;

enum class LineKind { section, close, plain };

struct Line {
  int depth = 0;
  std::string text;
  Span span;
  LineKind kind = LineKind::plain;
};

std::string face_name(int f) { return "P" + std::to_string(f); }

std::string node_header(const Node& n) {
  if (n.is_use) return "use " + n.part + " as " + n.name;
  std::string s = "module " + n.name + " " + std::string(robot::kind_name(n.kind));
  if (n.angle != 0.0 || std::signbit(n.angle)) s += " angle " + format_double(n.angle);
  return s;
}

class Layout {
 public:
  std::vector<Line> lines;

  void add(int depth, std::string text, Span span, LineKind kind) {
    lines.push_back({depth, std::move(text), span, kind});
  }

  // a node and everything attached to it, with a stack of its own: documents of any depth
  void node(const Node& root, int depth, const std::string& prefix, Span span, LineKind kind) {
    struct Pending {
      const Node* node;
      int depth;
      std::string prefix;  ///< the attachment before the node, "P5 -> P0 : "
      Span span;
      LineKind kind;
      bool close;          ///< the node's closing brace rather than the node
    };
    std::vector<Pending> pending{{&root, depth, prefix, span, kind, false}};
    while (!pending.empty()) {
      const Pending p = std::move(pending.back());
      pending.pop_back();
      const Node& n = *p.node;
      if (p.close) {
        add(p.depth, "}", n.close, LineKind::close);
        continue;
      }
      const bool open = !n.is_use && !n.children.empty();
      add(p.depth, p.prefix + node_header(n) + (open ? " {" : ""), p.span, p.kind);
      if (!open) continue;
      pending.push_back({&n, p.depth, "", {}, LineKind::close, true});
      for (auto a = n.children.rbegin(); a != n.children.rend(); ++a) {
        std::string head = face_name(a->parent_face) + " -> " + face_name(a->child_face);
        if (a->orient != 0) head += " orient " + std::to_string(a->orient);
        pending.push_back({&a->node, p.depth + 1, head + " : ", {a->first_token, a->node.header.last},
                           LineKind::plain, false});
      }
    }
  }
};

std::string setting_text(const Setting& s) {
  std::string out = selector_text(s);
  for (const auto& f : s.fields) {
    out += f.field == Field::amplitude ? " amplitude " : f.field == Field::frequency ? " frequency " : " phase ";
    out += format_double(f.value);
  }
  return out;
}

// Lines plus the source's comments and blank lines: each comment goes before the line
// holding the token after it (own-line comments) or at the end of the line holding the
// token before it (trailing comments). Sections get exactly one blank line before them,
// a block's first line and a closing brace none, other lines one if the source had one.
std::string render(const std::vector<Line>& lines, const Document& doc) {
  std::vector<std::string> out;
  bool after_open = false;  // the last line written opened a block
  const auto emit = [&](std::string text, bool blank_before) {
    if (blank_before && !out.empty() && !after_open && !out.back().empty()) out.emplace_back();
    out.push_back(std::move(text));
    after_open = false;
  };
  const auto indent = [](int depth) { return std::string(2 * static_cast<std::size_t>(depth), ' '); };

  for (const auto& h : doc.header_comments) emit(h.empty() ? "#" : "# " + h, false);

  const auto& comments = doc.comments;
  std::size_t c = 0;
  for (const auto& line : lines) {
    const bool from_source = line.span.last >= 0;
    bool first_item = true;
    const auto blank_for = [&](bool source_blank) {
      const bool blank = (line.kind == LineKind::section && first_item) || source_blank;
      first_item = false;
      return blank;
    };
    for (; from_source && c < comments.size() && comments[c].own_line && comments[c].prev_token < line.span.last; ++c)
      // comments before a closing brace belong to the block's contents
      emit(indent(line.depth + (line.kind == LineKind::close ? 1 : 0)) + comments[c].text,
           blank_for(comments[c].blank_before));

    const auto first = static_cast<std::size_t>(line.span.first);
    const bool source_blank = from_source && first < doc.blank_before_token.size() && doc.blank_before_token[first];
    std::string text = indent(line.depth) + line.text;
    std::string trailing;
    for (; from_source && c < comments.size() && !comments[c].own_line && comments[c].prev_token <= line.span.last; ++c)
      trailing += (trailing.empty() ? "" : " ") + comments[c].text;
    if (!trailing.empty()) text += "  " + trailing;
    emit(std::move(text), line.kind == LineKind::close ? false : blank_for(source_blank));
    after_open = line.text.back() == '{';
  }
  // comments after the last token
  for (; c < comments.size(); ++c) emit(comments[c].text, comments[c].blank_before);

  std::string text;
  for (const auto& l : out) text += l + "\n";
  return text;
}

}  // namespace

std::string print(const Document& doc) {
  Layout layout;
  layout.add(0, "robot " + doc.name, doc.header, LineKind::plain);
  for (const auto& p : doc.parts) {
    layout.add(0, "part " + p.name + " {", p.header, LineKind::section);
    layout.node(p.root, 1, "", p.root.header, LineKind::plain);
    layout.add(0, "}", p.close, LineKind::close);
  }
  layout.add(0, "body {", doc.body_header, LineKind::section);
  layout.node(doc.body, 1, "", doc.body.header, LineKind::plain);
  layout.add(0, "}", doc.body_close, LineKind::close);
  if (doc.has_control) {
    layout.add(0, "control {", doc.control_header, LineKind::section);
    for (const auto& s : doc.control) layout.add(1, setting_text(s), s.span, LineKind::plain);
    layout.add(0, "}", doc.control_close, LineKind::close);
  }
  return render(layout.lines, doc);
}

namespace {
// the tree of a robot in one pass from its last module up: in preorder every child comes
// after its parent, so a module is complete when it is reached
Node tree_of(const robot::Robot& robot) {
  std::vector<Node> nodes(robot.modules.size());
  for (std::size_t i = nodes.size(); i-- > 0;) {
    const auto& m = robot.modules[i];
    Node& n = nodes[i];
    n.name = robot::default_name(static_cast<int>(i));
    n.kind = m.kind;
    n.angle = m.angle;
    std::reverse(n.children.begin(), n.children.end());  // attached last child first
    if (i == 0) break;
    Attach a;
    a.parent_face = m.parent_face;
    a.child_face = m.child_face;
    a.orient = m.orient;
    a.node = std::move(n);
    nodes[static_cast<std::size_t>(m.parent)].children.push_back(std::move(a));
  }
  return nodes.empty() ? Node{} : std::move(nodes.front());
}
}  // namespace

Document document_of(const robot::Robot& robot, std::vector<std::string> header_comments) {
  Document doc;
  doc.name = robot.name;
  doc.header_comments = std::move(header_comments);
  doc.body = tree_of(robot);
  for (std::size_t i = 0; i < robot.modules.size(); ++i) {
    const auto& m = robot.modules[i];
    if (m.kind != robot::Kind::powered) continue;
    Setting s;
    s.selector = {robot::default_name(static_cast<int>(i))};
    s.fields = {{Field::amplitude, m.amplitude, {}}, {Field::frequency, m.frequency, {}}, {Field::phase, m.phase, {}}};
    doc.control.push_back(std::move(s));
  }
  doc.has_control = !doc.control.empty();
  return doc;
}

std::string print_robot(const robot::Robot& robot, std::vector<std::string> header_comments) {
  return print(document_of(robot, std::move(header_comments)));
}

bool is_valid_name(const std::string& name) {
  if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_')) return false;
  for (char ch : name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_')) return false;
  return !detail::is_reserved(name);
}

}  // namespace adam::script
