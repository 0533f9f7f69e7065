// The entry point of libadam_media.so (report/media_library.h); built into that library only.

#include "report/media_library.h"

#include "core/interrupt.h"
#include "core/version.h"
#include "media/shader_files.h"
#include "media/still.h"
#include "report/dossier_subject.h"
#include "render/renderer.h"
#include "video/png.h"

namespace adam::report {

namespace {

core::Result<std::string> picture_png(const robot::Robot& robot, const PictureRequest& request) {
  render::RendererDef def;
  def.width = request.width;
  def.height = request.height;
  auto renderer = render::Renderer::create(def, request.shaders ? *request.shaders : render::builtin_shaders());
  if (!renderer) return renderer.diagnostics();
  render::CameraDef camera;
  camera.mode = request.camera;
  const auto image = media::render_still(renderer.value(), robot, camera, {}, request.labels);
  if (!image) return image.diagnostics();
  return video::encode_png(*image);
}

MediaPlugin make_table() {
  MediaPlugin t;
  t.version = core::version();
  t.use_interrupt_state = &core::use_interrupt_state;
  t.load_shaders = &media::load_shaders;
  t.stills_every = &media::stills_every;
  t.write_movie = &media::write_movie;
  t.write_views = &media::write_views;
  t.write_race = &media::write_race;
  t.picture_png = &picture_png;
  t.make_report = &make_report;
  t.make_dossier = &make_dossier;
  t.make_run_dossier = &make_run_dossier;
  t.make_summary = &make_summary;
  return t;
}

}  // namespace

}  // namespace adam::report

extern "C" [[gnu::visibility("default")]] const adam::report::MediaPlugin* adam_media_plugin() {
  static const adam::report::MediaPlugin table = adam::report::make_table();
  return &table;
}
