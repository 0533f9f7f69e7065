#include "script/build.h"

#include <algorithm>
#include <map>

#include "script/limits.h"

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
    if (!m_diags.empty()) return capped();

    m_out.robot.name = m_doc.name;
    expand();
    if (!m_diags.empty()) return capped();
    apply_control();
    if (!m_diags.empty()) return capped();
    validate();
    if (!m_diags.empty()) return capped();
    return std::move(m_out);
  }

 private:
  void error(Loc where, std::string message) {
    m_diags.push_back(core::error_at(m_file, where.line, where.column, std::move(message)));
  }

  // the first kMaxErrors, and a last line where the next one was
  core::Diagnostics capped() {
    if (m_diags.size() <= static_cast<std::size_t>(kMaxErrors)) return std::move(m_diags);
    core::Diagnostic& next = m_diags[static_cast<std::size_t>(kMaxErrors)];
    next.message = "too many errors (" + std::to_string(kMaxErrors) + "), stopping";
    m_diags.resize(static_cast<std::size_t>(kMaxErrors) + 1);
    return std::move(m_diags);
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

  // preorder, in the order written, with a stack of its own: documents of any depth
  template <class F>
  static void walk_block(const Node& root, const F& visit) {
    std::vector<const Node*> pending{&root};
    while (!pending.empty()) {
      const Node& n = *pending.back();
      pending.pop_back();
      visit(n);
      for (auto it = n.children.rbegin(); it != n.children.rend(); ++it) pending.push_back(&it->node);
    }
  }

  // unknown parts, parts that use themselves through any chain, and chains of parts
  // nested deeper than kMaxNesting; depth first from each part in the order declared
  void check_uses() {
    walk_block(m_doc.body, [&](const Node& n) {
      if (n.is_use && !m_parts.count(n.part)) error(n.part_loc, "unknown part '" + n.part + "'");
    });
    struct Visit {
      const Part* part;
      const Node* via;  ///< the use that led here, null for where the search started
      std::vector<const Node*> uses;
      std::size_t next = 0;
      int height = 1;   ///< parts on the longest chain from this one, itself included
    };
    std::map<std::string, int> state;  // 0 unvisited, 1 on the current chain, 2 done
    std::map<std::string, int> height;
    bool too_deep = false;
    const auto taller = [&](Visit& v, int below, const Node& use) {
      v.height = std::max(v.height, below + 1);
      if (v.height <= kMaxNesting || too_deep) return;
      too_deep = true;
      error(use.part_loc, "parts nested " + std::to_string(v.height) + " deep through this use of part '" + use.part +
                              "', more than the limit of " + std::to_string(kMaxNesting));
    };
    std::vector<Visit> chain;
    const auto enter = [&](const Part& p, const Node* via) {
      state[p.name] = 1;
      Visit v{&p, via, {}, 0, 1};
      walk_block(p.root, [&](const Node& n) {
        if (n.is_use) v.uses.push_back(&n);
      });
      chain.push_back(std::move(v));
    };
    for (const auto& p : m_doc.parts) {
      if (state[p.name] != 0) continue;
      enter(p, nullptr);
      while (!chain.empty()) {
        Visit& v = chain.back();
        if (v.next == v.uses.size()) {
          state[v.part->name] = 2;
          height[v.part->name] = v.height;
          const Visit done = std::move(v);
          chain.pop_back();
          if (!chain.empty()) taller(chain.back(), done.height, *done.via);
          continue;
        }
        const Node& n = *v.uses[v.next++];
        const auto it = m_parts.find(n.part);
        if (it == m_parts.end()) {
          error(n.part_loc, "unknown part '" + n.part + "'");
        } else if (state[n.part] == 1) {
          std::string cycle;
          bool on = false;
          for (const auto& c : chain) {
            if (c.part->name == n.part) on = true;
            if (on) cycle += c.part->name + " -> ";
          }
          error(n.part_loc, "part '" + n.part + "' uses itself (" + cycle + n.part + ")");
        } else if (state[n.part] == 2) {
          taller(v, height[n.part], n);
        } else {
          enter(*it->second, &n);
        }
      }
    }
  }

  // [expansion] preorder, in the order written, parts expanded at every use
  void expand() {
    struct Pending {
      const Node* node;
      std::string prefix;  ///< the path of the part instances around it, "front_left."
      int parent;
      const Attach* via;   ///< its attachment line, null for the root
      Loc site;            ///< the body line that put it there
      bool in_body;
    };
    std::vector<Pending> pending{{&m_doc.body, "", -1, nullptr, {}, true}};
    while (!pending.empty()) {
      Pending p = std::move(pending.back());
      pending.pop_back();
      const Node& n = *p.node;
      if (p.in_body) p.site = n.name_loc;  // a body line: the module itself, or the outermost use
      if (n.is_use) {
        pending.push_back({&m_parts.at(n.part)->root, p.prefix + n.name + ".", p.parent, p.via, p.site, false});
        continue;
      }
      if (static_cast<int>(m_out.robot.modules.size()) >= m_limits.max_modules) {
        error(m_doc.body_loc, "the robot has more than " + std::to_string(m_limits.max_modules) + " modules");
        return;
      }
      robot::Module m;
      m.kind = n.kind;
      m.angle = n.angle;
      m.parent = p.parent;
      Source src{n.name_loc, n.name_loc, p.site};
      if (p.via) {
        m.parent_face = p.via->parent_face;
        m.child_face = p.via->child_face;
        m.orient = p.via->orient;
        src.attach = p.via->parent_face_loc;
      }
      const int self = static_cast<int>(m_out.robot.modules.size());
      m_out.robot.modules.push_back(m);
      m_out.paths.push_back(p.prefix + n.name);
      m_sources.push_back(src);
      for (auto it = n.children.rbegin(); it != n.children.rend(); ++it)
        pending.push_back({&it->node, p.prefix, self, &*it, p.site, p.in_body});
    }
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
