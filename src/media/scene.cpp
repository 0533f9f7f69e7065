#include "media/scene.h"

namespace adam::media {

render::Rgb module_colour(robot::Kind kind) {
  switch (kind) {
    case robot::Kind::rigid: return render::kRigidColour;
    case robot::Kind::powered: return render::kPoweredColour;
    case robot::Kind::elastic: return render::kElasticColour;
  }
  return render::kPoweredColour;
}

render::Scene make_scene(const robot::Robot& robot, const std::vector<core::Pose>& cubes, double edge,
                         const std::vector<core::Vec3>& path) {
  render::Scene scene;
  const std::size_t n = std::min(robot.modules.size(), cubes.size() / 2);
  scene.cubes.reserve(2 * n);
  scene.hinges.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const render::Rgb colour = module_colour(robot.modules[i].kind);
    const core::Pose& a = cubes[2 * i];
    scene.cubes.push_back({a, edge, colour});
    scene.cubes.push_back({cubes[2 * i + 1], edge, colour});
    // the hinge axis is cube A's y axis through the middle of the face A shares with B
    render::HingeMark mark;
    mark.center = a.apply(core::Vec3(edge / 2.0, 0.0, 0.0));
    mark.axis = a.apply_direction(core::Vec3::UnitY());
    mark.length = edge * 1.16;
    mark.radius = edge * 0.13;
    scene.hinges.push_back(mark);
  }
  scene.path = path;
  return scene;
}

}  // namespace adam::media
