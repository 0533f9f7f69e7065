#include "app/still.h"

#include "app/scene.h"

namespace adam::app {

core::Result<core::Image> render_still(render::Renderer& renderer, const robot::Robot& robot,
                                       render::CameraDef camera, const robot::Geometry& geometry) {
  const robot::Assembly assembly = robot::assemble(robot, geometry);
  render::Scene scene = make_scene(robot, assembly.cubes, geometry.edge);
  camera.aspect = static_cast<double>(renderer.width()) / renderer.height();
  render::CameraRig rig(camera);
  scene.camera = rig.update(render::bounding_sphere(scene.cubes), 0.0);
  return renderer.render(scene);
}

}  // namespace adam::app
