#include <ostream>

#include "app/commands.h"
#include "app/plugins.h"
#include "core/atomic_file.h"
#include "core/files.h"
#include "core/image_size.h"
#include "core/limits.h"
#include "core/outputs.h"
#include "script/script.h"

namespace adam::app {

int run_render(const RenderOptions& options, std::ostream& out, std::ostream& err) {
  if (auto checked = core::check_outputs({options.file, options.shaders}, {{"--png", options.png, {".png"}}}); !checked) {
    err << core::format_all(checked.diagnostics());
    return kExitInvalid;
  }
  const auto size = core::parse_image_size(options.size);
  if (!size) return fail(err, size.diagnostics(), kExitUsage);
  const auto mode = render::camera_mode_from_name(options.camera);
  const auto text = core::read_text_file(options.file, core::kMaxScriptBytes);
  if (!text) return fail(err, text.diagnostics());
  const auto loaded = script::load(*text, core::display_name(options.file));
  if (!loaded) return fail(err, loaded.diagnostics());
  // drawing needs the media library (app/plugins.h), opened once the robot is known good
  const auto media = media_plugin();
  if (!media) return fail(err, media.diagnostics());
  const auto shaders = (*media)->load_shaders(options.shaders);
  if (!shaders) return fail(err, shaders.diagnostics());
  report::PictureRequest request;
  request.width = size->width;
  request.height = size->height;
  request.camera = mode.value_or(render::CameraMode::chase);
  request.shaders = &shaders.value();
  if (options.labels) request.labels = loaded->paths;
  const auto png = (*media)->picture_png(loaded->robot, request);
  if (!png) return fail(err, png.diagnostics());
  if (auto written = core::write_file_atomic(options.png, *png); !written) {
    err << options.png << ": error: cannot write the picture (" << written.diagnostics().front().message << ")\n";
    return kExitInvalid;
  }
  out << options.png << ": " << core::format_image_size(*size) << " picture of robot '" << loaded->robot.name << "' ("
      << options.camera << " camera" << (options.labels ? ", labelled" : "") << ")\n";
  return kExitOk;
}

}  // namespace adam::app
