#include "app/cli_options.h"

#include "app/image_size.h"
#include "render/camera.h"

namespace adam::app {

CLI::Validator image_size_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        return parse_image_size(text) ? "" : "expected WxH such as 640x480, got '" + text + "'";
      },
      "WxH");
}

CLI::Validator camera_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        return render::camera_mode_from_name(text) ? "" : "expected chase, top or fixed, got '" + text + "'";
      },
      "chase|top|fixed");
}

void add_render_options(CLI::App& command, RenderOptions& options) {
  command.add_option("file", options.file, "Robot script (.adam)")->required();
  command.add_option("--png", options.png, "Picture to write (PNG)")->required();
  command.add_option("--size", options.size, "Picture size in pixels")->check(image_size_validator())
      ->capture_default_str();
  command.add_option("--camera", options.camera, "Camera: chase (from the side and above), top, or fixed")
      ->check(camera_validator())
      ->capture_default_str();
  command.add_option("--shaders", options.shaders, "Load the shaders from this directory instead of the built-in ones");
}

}  // namespace adam::app
