#include "media/still.h"

#include "media/detail/frames.h"
#include "media/scene.h"
#include "render/shaders.h"
#include "video/caption.h"
#include "video/png.h"

namespace adam::media {

namespace {

constexpr double kStillElevation = 30.0;  // deg
constexpr double kStillTilt = 4.0;        // deg
constexpr double kStillMargin = 1.05;     // the whole bounding sphere in view, little more

}  // namespace

core::Result<core::Image> render_still(render::Renderer& renderer, const robot::Robot& robot,
                                       render::CameraDef camera, const robot::Geometry& geometry,
                                       const std::vector<std::string>& labels) {
  if (auto ok = detail::check_labels(robot, labels, robot.name); !ok) return ok.diagnostics();
  const robot::Assembly assembly = robot::assemble(robot, geometry);
  render::Scene scene = make_scene(robot, assembly.cubes, geometry.edge);
  camera.aspect = static_cast<double>(renderer.width()) / renderer.height();
  render::CameraRig rig(camera);
  scene.camera = rig.update(render::bounding_sphere(scene.cubes), 0.0);
  auto image = renderer.render(scene);
  if (!image || labels.empty()) return image;
  sim::TrajectoryFrame rest;
  rest.cubes = assembly.cubes;
  video::draw_labels(*image, detail::module_labels(scene.camera, renderer.width(), renderer.height(), rest,
                                                   geometry.edge, labels));
  return image;
}

core::Result<StillCamera> StillCamera::create() {
  render::RendererDef def;
  def.width = kStillWidth;
  def.height = kStillHeight;
  auto renderer = render::Renderer::create(def, render::builtin_shaders());
  if (!renderer) return renderer.diagnostics();
  return StillCamera(std::move(renderer).value());
}

core::Result<std::string> StillCamera::png(const robot::Robot& robot, const robot::Geometry& geometry) {
  render::CameraDef camera;
  camera.elevation = kStillElevation;
  camera.tilt = kStillTilt;
  camera.margin = kStillMargin;
  camera.min_radius = 2.0 * geometry.edge;
  auto image = render_still(m_renderer, robot, camera, geometry);
  if (!image) return image.diagnostics();
  return video::encode_png(*image);
}

}  // namespace adam::media
