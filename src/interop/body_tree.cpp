#include "interop/body_tree.h"

#include <cctype>

#include "robot/validate.h"

namespace adam::interop {

namespace {

core::Diagnostic robot_error(const std::string& robot, const std::string& message) {
  return core::error_at("", 0, 0, "robot '" + robot + "': " + message);
}

// a name the exported files can carry: script names and paths, nothing that breaks them
bool is_path(const std::string& path) {
  if (path.empty() || path.front() == '.' || path.back() == '.') return false;
  for (const char c : path)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.')) return false;
  return path.find("..") == std::string::npos;
}

}  // namespace

core::Result<BodyTree> body_tree(const robot::Robot& robot, const std::vector<std::string>& paths,
                                 const sim::Settings& settings) {
  core::Diagnostics problems = sim::validate(settings);
  const std::size_t nmodule = robot.modules.size();
  if (nmodule == 0) problems.push_back(robot_error(robot.name, "it has no modules"));
  if (!paths.empty() && paths.size() != nmodule)
    problems.push_back(robot_error(robot.name, std::to_string(paths.size()) + " module paths for " +
                                                   std::to_string(nmodule) + " modules"));
  for (const auto& p : paths)
    if (!is_path(p)) problems.push_back(robot_error(robot.name, "'" + p + "' is not a module path"));
  if (!problems.empty()) return problems;

  const robot::Geometry geometry{settings.cube_size, settings.cube_mass};
  for (const auto& p : robot::validate(robot, geometry, robot::Limits{}, paths))
    problems.push_back(robot_error(robot.name, p.message));
  if (!problems.empty()) return problems;

  BodyTree tree;
  tree.robot = robot.name;
  tree.settings = settings;
  tree.paths = paths.empty() ? robot::default_names(robot) : paths;
  tree.assembly = robot::assemble(robot, geometry);
  tree.rigid = sim::rigid_bodies(robot, tree.assembly, geometry);
  for (const auto& path : tree.paths) {
    tree.cube_names.push_back(path + "/A");
    tree.cube_names.push_back(path + "/B");
  }
  // the same numbers as the physics' hinges (sim/detail/world.cpp)
  for (const auto& h : tree.rigid.hinges) {
    const robot::Module& m = robot.modules[static_cast<std::size_t>(h.module)];
    tree.controls.push_back({m.kind, core::deg_to_rad(m.angle), core::deg_to_rad(m.amplitude), m.frequency,
                             core::deg_to_rad(m.phase)});
  }

  // depth-first from the root's body, each body's hinges in module order
  const std::size_t nbody = tree.rigid.bodies.size();
  std::vector<std::vector<int>> hinges_of(nbody);
  for (std::size_t j = 0; j < tree.rigid.hinges.size(); ++j) {
    const auto& h = tree.rigid.hinges[j];
    hinges_of[static_cast<std::size_t>(h.body_a)].push_back(static_cast<int>(j));
    hinges_of[static_cast<std::size_t>(h.body_b)].push_back(static_cast<int>(j));
  }
  std::vector<bool> seen(nbody, false);
  const auto name_of = [&](int body) {
    return tree.cube_names[static_cast<std::size_t>(tree.rigid.bodies[static_cast<std::size_t>(body)].cubes.front())];
  };
  std::vector<TreeBody> stack{{0, -1, -1, false, name_of(0)}};
  seen[0] = true;
  while (!stack.empty()) {
    TreeBody b = std::move(stack.back());
    stack.pop_back();
    const int index = static_cast<int>(tree.order.size());
    const auto& hinges = hinges_of[static_cast<std::size_t>(b.body)];
    // pushed in reverse so that they come out in module order
    for (auto it = hinges.rbegin(); it != hinges.rend(); ++it) {
      const auto& h = tree.rigid.hinges[static_cast<std::size_t>(*it)];
      const bool child_b = h.body_a == b.body;
      const int child = child_b ? h.body_b : h.body_a;
      if (seen[static_cast<std::size_t>(child)]) continue;
      seen[static_cast<std::size_t>(child)] = true;
      stack.push_back({child, index, *it, child_b, name_of(child)});
    }
    tree.order.push_back(std::move(b));
  }
  return tree;
}

core::Vec3 joint_axis(const BodyTree& tree, const TreeBody& body) {
  const core::Vec3& axis = tree.rigid.hinges[static_cast<std::size_t>(body.hinge)].axis;
  return body.holds_b ? axis : core::Vec3(-axis);
}

}  // namespace adam::interop
