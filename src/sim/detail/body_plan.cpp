#include "sim/detail/body_plan.h"

#include <numeric>

#include "robot/module.h"

namespace adam::sim::detail {

namespace {
int find(std::vector<int>& parent, int x) {
  while (parent[static_cast<std::size_t>(x)] != x) {
    auto& p = parent[static_cast<std::size_t>(x)];
    p = parent[static_cast<std::size_t>(p)];
    x = p;
  }
  return x;
}

void join(std::vector<int>& parent, int a, int b) {
  a = find(parent, a);
  b = find(parent, b);
  if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
}

int cube_of(int module, int face) { return 2 * module + (robot::face_info(face).cube == robot::Cube::a ? 0 : 1); }
}  // namespace

BodyPlan plan_bodies(const robot::Robot& robot) {
  const int nmodule = static_cast<int>(robot.modules.size());
  std::vector<int> parent(static_cast<std::size_t>(2 * nmodule));
  std::iota(parent.begin(), parent.end(), 0);
  for (int i = 0; i < nmodule; ++i) {
    const robot::Module& m = robot.modules[static_cast<std::size_t>(i)];
    if (m.kind == robot::Kind::rigid) join(parent, 2 * i, 2 * i + 1);
    if (m.parent >= 0) join(parent, cube_of(m.parent, m.parent_face), cube_of(i, m.child_face));
  }
  BodyPlan plan;
  plan.cube_body.assign(parent.size(), -1);
  std::vector<int> body_of_root(parent.size(), -1);
  for (int c = 0; c < 2 * nmodule; ++c) {
    const int root = find(parent, c);
    auto& id = body_of_root[static_cast<std::size_t>(root)];
    if (id < 0) {
      id = plan.nbody++;
      plan.bodies.emplace_back();
    }
    plan.cube_body[static_cast<std::size_t>(c)] = id;
    plan.bodies[static_cast<std::size_t>(id)].push_back(c);
  }
  for (int i = 0; i < nmodule; ++i) {
    if (robot.modules[static_cast<std::size_t>(i)].kind == robot::Kind::rigid) continue;
    plan.hinges.push_back({i, plan.cube_body[static_cast<std::size_t>(2 * i)],
                           plan.cube_body[static_cast<std::size_t>(2 * i + 1)]});
  }
  return plan;
}

}  // namespace adam::sim::detail
