#include "robot/validate.h"

#include <array>
#include <cmath>

#include "core/numbers.h"
#include "robot/intersect.h"

namespace adam::robot {

namespace {

struct Namer {
  const std::vector<std::string>& names;
  std::string operator()(int i) const {
    if (i >= 0 && static_cast<std::size_t>(i) < names.size()) return "'" + names[static_cast<std::size_t>(i)] + "'";
    return "'" + default_name(i) + "'";
  }
};

void add(std::vector<Problem>& out, Check check, int module, int other, std::string message) {
  out.push_back({check, module, other, std::move(message)});
}

std::string num(double v) { return core::format_double(v); }

void check_values(const Robot& robot, const Namer& name, std::vector<Problem>& out) {
  for (std::size_t k = 0; k < robot.modules.size(); ++k) {
    const Module& m = robot.modules[k];
    const int i = static_cast<int>(k);
    if (!std::isfinite(m.angle) || m.angle < -kMaxAngle || m.angle > kMaxAngle)
      add(out, Check::value, i, -1, "module " + name(i) + ": angle " + num(m.angle) + " outside [-90, 90]");
    if (!std::isfinite(m.amplitude) || m.amplitude < 0)
      add(out, Check::value, i, -1,
          "module " + name(i) + ": amplitude " + num(m.amplitude) + " must be >= 0");
    if (!std::isfinite(m.frequency) || m.frequency < 0)
      add(out, Check::value, i, -1,
          "module " + name(i) + ": frequency " + num(m.frequency) + " must be >= 0");
    if (!std::isfinite(m.phase))
      add(out, Check::value, i, -1, "module " + name(i) + ": phase " + num(m.phase) + " is not finite");
  }
}

void check_faces(const Robot& robot, const Namer& name, std::vector<Problem>& out) {
  // holder[module][face] = the module on that face, or -1; a module's own attaching
  // face is held by its parent
  std::vector<std::array<int, kFaceCount>> holder(robot.modules.size());
  for (auto& faces : holder) faces.fill(-1);
  for (std::size_t k = 0; k < robot.modules.size(); ++k) {
    const Module& m = robot.modules[k];
    if (m.parent < 0) continue;
    const int i = static_cast<int>(k);
    holder[k][static_cast<std::size_t>(m.child_face)] = m.parent;
    int& slot = holder[static_cast<std::size_t>(m.parent)][static_cast<std::size_t>(m.parent_face)];
    if (slot < 0) {
      slot = i;
      continue;
    }
    const Module& parent = robot.modules[static_cast<std::size_t>(m.parent)];
    const std::string face = "face P" + std::to_string(m.parent_face) + " of module " + name(m.parent);
    if (slot == parent.parent && parent.child_face == m.parent_face)
      add(out, Check::face, m.parent, i,
          face + " is used twice: it attaches " + name(m.parent) + " to its parent and also holds " + name(i));
    else
      add(out, Check::face, m.parent, i, face + " is used twice, by " + name(slot) + " and " + name(i));
  }
}

}  // namespace

std::vector<Problem> validate_structure(const Robot& robot, const std::vector<std::string>& names) {
  const Namer name{names};
  std::vector<Problem> out;
  if (robot.modules.empty()) {
    add(out, Check::structure, -1, -1, "the robot has no modules");
    return out;
  }
  // preorder: each parent is the previous module or one of its ancestors
  std::vector<int> path;  // ancestors of the previous module, root first
  for (std::size_t k = 0; k < robot.modules.size(); ++k) {
    const Module& m = robot.modules[k];
    const int i = static_cast<int>(k);
    const int kind = static_cast<int>(m.kind);
    if (kind < 0 || kind >= kKindCount)
      add(out, Check::structure, i, -1, "module " + name(i) + ": unknown joint kind " + std::to_string(kind));
    if (k == 0) {
      if (m.parent != -1) add(out, Check::structure, 0, -1, "the root module has a parent");
      path.push_back(0);
      continue;
    }
    while (!path.empty() && path.back() != m.parent) path.pop_back();
    if (path.empty()) {
      add(out, Check::structure, i, -1,
          "module " + name(i) + ": parent " + std::to_string(m.parent) + " breaks the tree order");
      return out;
    }
    path.push_back(i);
    if (m.parent_face < 0 || m.parent_face >= kFaceCount)
      add(out, Check::structure, i, -1, "module " + name(i) + ": parent face " + std::to_string(m.parent_face) + " outside [0, 9]");
    if (m.child_face < 0 || m.child_face >= kFaceCount)
      add(out, Check::structure, i, -1, "module " + name(i) + ": child face " + std::to_string(m.child_face) + " outside [0, 9]");
    if (m.orient < 0 || m.orient >= kOrientCount)
      add(out, Check::structure, i, -1, "module " + name(i) + ": orient " + std::to_string(m.orient) + " outside [0, 3]");
  }
  return out;
}

std::vector<Problem> find_intersections(const Robot& robot, const Geometry& geometry,
                                        const std::vector<std::string>& names) {
  const Namer name{names};
  std::vector<Problem> out;
  const Assembly assembly = assemble_local(robot, geometry);
  const double tolerance = kIntersectionTolerance * geometry.edge;
  // cubes farther apart than their circumscribed spheres cannot touch
  const double reach = std::sqrt(3.0) * geometry.edge + tolerance;
  const std::size_t n = robot.modules.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      bool hit = false;
      for (std::size_t a = 2 * i; a < 2 * i + 2 && !hit; ++a)
        for (std::size_t b = 2 * j; b < 2 * j + 2 && !hit; ++b) {
          const auto& pa = assembly.cubes[a];
          const auto& pb = assembly.cubes[b];
          if ((pa.position - pb.position).norm() > reach) continue;
          hit = cube_overlap(pa, pb, geometry.edge) > tolerance;
        }
      if (hit)
        add(out, Check::intersection, static_cast<int>(i), static_cast<int>(j),
            "modules " + name(static_cast<int>(i)) + " and " + name(static_cast<int>(j)) + " intersect");
    }
  return out;
}

std::vector<Problem> validate(const Robot& robot, const Geometry& geometry, const Limits& limits,
                              const std::vector<std::string>& names) {
  const Namer name{names};
  std::vector<Problem> out = validate_structure(robot, names);
  const bool sound = out.empty();
  if (static_cast<int>(robot.modules.size()) > limits.max_modules)
    add(out, Check::size, -1, -1,
        "the robot has " + std::to_string(robot.modules.size()) + " modules, more than the limit of " +
            std::to_string(limits.max_modules));
  check_values(robot, name, out);
  if (!sound) return out;
  check_faces(robot, name, out);
  if (!out.empty()) return out;
  for (auto& p : find_intersections(robot, geometry, names)) out.push_back(std::move(p));
  return out;
}

bool is_valid(const Robot& robot, const Geometry& geometry, const Limits& limits) {
  return validate(robot, geometry, limits).empty();
}

}  // namespace adam::robot
