#include "script/build.h"

#include <map>

namespace adam::script {

namespace {

// where a module of the robot came from in the file
struct Source {
  Loc name;    ///< its declaration (inside a part for part modules)
  Loc attach;  ///< the parent face of the line that attached it (a use site for part roots)
  Loc site;    ///< the body line that put it there: itself, or the outermost `use`
};

std::string on_line(Loc l) { return " (first on line " + std::to_string(l.line) + ")"; }

class Builder {
 public:
  Builder(const Document& doc, const std::string& file, const robot::Geometry& geometry,
          const robot::Limits& limits)
      : m_doc(doc), m_file(file), m_geometry(geometry), m_limits(limits) {}

  core::Result<Built> run() {
    index_parts();
    for (const auto& p : m_doc.parts) check_names(p.root, "part '" + p.name + "'");
    check_names(m_doc.body, "the body");
    check_uses();
    if (!m_diags.empty()) return m_diags;

    m_out.robot.name = m_doc.name;
    expand(m_doc.body, "", -1, nullptr, {}, true);
    if (!m_diags.empty()) return m_diags;
    apply_control();
    if (!m_diags.empty()) return m_diags;
    validate();
    if (!m_diags.empty()) return m_diags;
    return std::move(m_out);
  }

 private:
  void error(Loc where, std::string message) {
    m_diags.push_back(core::error_at(m_file, where.line, where.column, std::move(message)));
  }

  // [parts]
  void index_parts() {
    for (const auto& p : m_doc.parts) {
      const auto [it, fresh] = m_parts.emplace(p.name, &p);
      if (!fresh) error(p.name_loc, "part '" + p.name + "' is declared twice" + on_line(it->second->name_loc));
    }
  }

  // names are unique within one block: the body, or one part's declaration
  void check_names(const Node& root, const std::string& block) {
    std::map<std::string, Loc> seen;
    walk_block(root, [&](const Node& n) {
      const auto [it, fresh] = seen.emplace(n.name, n.name_loc);
      if (!fresh) error(n.name_loc, "duplicate name '" + n.name + "' in " + block + on_line(it->second));
    });
  }

  template <class F>
  static void walk_block(const Node& n, const F& visit) {
    visit(n);
    for (const auto& a : n.children) walk_block(a.node, visit);
  }

  // unknown parts, and parts that use themselves through any chain
  void check_uses() {
    walk_block(m_doc.body, [&](const Node& n) {
      if (n.is_use && !m_parts.count(n.part)) error(n.part_loc, "unknown part '" + n.part + "'");
    });
    std::map<std::string, int> state;  // 0 unvisited, 1 on the current chain, 2 done
    std::vector<std::string> chain;
    for (const auto& p : m_doc.parts) visit_part(p, state, chain);
  }

  void visit_part(const Part& p, std::map<std::string, int>& state, std::vector<std::string>& chain) {
    if (state[p.name] != 0) return;
    state[p.name] = 1;
    chain.push_back(p.name);
    walk_block(p.root, [&](const Node& n) {
      if (!n.is_use) return;
      const auto it = m_parts.find(n.part);
      if (it == m_parts.end()) {
        error(n.part_loc, "unknown part '" + n.part + "'");
      } else if (state[n.part] == 1) {
        std::string cycle;
        bool on = false;
        for (const auto& c : chain) {
          if (c == n.part) on = true;
          if (on) cycle += c + " -> ";
        }
        error(n.part_loc, "part '" + n.part + "' uses itself (" + cycle + n.part + ")");
      } else {
        visit_part(*it->second, state, chain);
      }
    });
    chain.pop_back();
    state[p.name] = 2;
  }

  // [expansion] preorder, in the order written
  void expand(const Node& n, const std::string& prefix, int parent, const Attach* via, Loc site, bool in_body) {
    if (m_too_many) return;
    if (in_body) site = n.name_loc;  // a body line: the module itself, or the outermost use
    if (n.is_use) {
      expand(m_parts.at(n.part)->root, prefix + n.name + ".", parent, via, site, false);
      return;
    }
    if (static_cast<int>(m_out.robot.modules.size()) >= m_limits.max_modules) {
      error(m_doc.body_loc, "the robot has more than " + std::to_string(m_limits.max_modules) + " modules");
      m_too_many = true;
      return;
    }
    robot::Module m;
    m.kind = n.kind;
    m.angle = n.angle;
    m.parent = parent;
    Source src{n.name_loc, n.name_loc, site};
    if (via) {
      m.parent_face = via->parent_face;
      m.child_face = via->child_face;
      m.orient = via->orient;
      src.attach = via->parent_face_loc;
    }
    const int self = static_cast<int>(m_out.robot.modules.size());
    m_out.robot.modules.push_back(m);
    m_out.paths.push_back(prefix + n.name);
    m_sources.push_back(src);
    for (const auto& a : n.children) expand(a.node, prefix, self, &a, site, in_body);
  }

  // [control] defaults first, then each setting in order; later fields override
  void apply_control() {
    auto& modules = m_out.robot.modules;
    const auto set = [&](robot::Module& m, const Setting& s) {
      for (const auto& f : s.fields) {
        if (f.field == Field::amplitude) m.amplitude = f.value;
        if (f.field == Field::frequency) m.frequency = f.value;
        if (f.field == Field::phase) m.phase = f.value;
      }
    };
    for (const auto& s : m_doc.control)
      if (s.is_default)
        for (auto& m : modules)
          if (m.kind == robot::Kind::powered) set(m, s);
    for (const auto& s : m_doc.control) {
      if (s.is_default) continue;
      const std::string text = selector_text(s);
      bool wild = false;
      for (const auto& seg : s.selector) wild = wild || seg == "*";
      int matched = 0;
      int named = -1;
      for (std::size_t i = 0; i < modules.size(); ++i) {
        if (!selector_matches(s.selector, m_out.paths[i])) continue;
        named = static_cast<int>(i);
        if (modules[i].kind != robot::Kind::powered) continue;
        set(modules[i], s);
        ++matched;
      }
      if (!wild && named < 0) {
        error(s.loc, "no module '" + text + "' in robot '" + m_doc.name + "'");
      } else if (!wild && matched == 0) {
        const auto kind = modules[static_cast<std::size_t>(named)].kind;
        error(s.loc, "module '" + text + "' is " + std::string(robot::kind_name(kind)) +
                         ", not powered: only powered modules take control settings");
      } else if (matched == 0) {
        error(s.loc, "selector '" + text + "' matches no powered module");
      }
    }
  }

  // [validation] faces, size and intersections, reported where they were written
  void validate() {
    const auto problems = robot::validate(m_out.robot, m_geometry, m_limits, m_out.paths);
    for (const auto& p : problems) {
      Loc where = m_doc.body_loc;
      const auto src = [&](int i) { return m_sources[static_cast<std::size_t>(i)]; };
      if (p.check == robot::Check::face && p.other >= 0) where = src(p.other).attach;
      else if (p.check == robot::Check::intersection && p.other >= 0) where = src(p.other).site;
      else if (p.module >= 0) where = src(p.module).name;
      error(where, p.message);
    }
  }

  const Document& m_doc;
  const std::string& m_file;
  const robot::Geometry& m_geometry;
  const robot::Limits& m_limits;
  std::map<std::string, const Part*> m_parts;
  core::Diagnostics m_diags;
  Built m_out;
  std::vector<Source> m_sources;
  bool m_too_many = false;
};

}  // namespace

bool selector_matches(const std::vector<std::string>& selector, const std::string& path) {
  std::size_t start = 0;
  for (std::size_t k = 0; k < selector.size(); ++k) {
    if (start > path.size()) return false;
    std::size_t dot = path.find('.', start);
    if (dot == std::string::npos) dot = path.size();
    const std::string_view seg(path.data() + start, dot - start);
    if (selector[k] != "*" && selector[k] != seg) return false;
    start = dot + 1;
  }
  return start == path.size() + 1;
}

core::Result<Built> build(const Document& doc, const std::string& file, const robot::Geometry& geometry,
                          const robot::Limits& limits) {
  return Builder(doc, file, geometry, limits).run();
}

}  // namespace adam::script
