#include "app/still.h"

#include "app/scene.h"

namespace adam::app {

render::Camera frame_robot(const render::Scene& scene, render::CameraMode mode, double aspect) {
  render::CameraDef def;
  def.mode = mode;
  def.aspect = aspect;
  render::CameraRig rig(def);
  return rig.update(render::bounding_sphere(scene.cubes), 0.0);
}

core::Result<core::Image> render_still(render::Renderer& renderer, const robot::Robot& robot,
                                       render::CameraMode mode, const robot::Geometry& geometry) {
  const robot::Assembly assembly = robot::assemble(robot, geometry);
  render::Scene scene = make_scene(robot, assembly.cubes, geometry.edge);
  scene.camera = frame_robot(scene, mode, static_cast<double>(renderer.width()) / renderer.height());
  return renderer.render(scene);
}

}  // namespace adam::app
