#include "app/cli_options.h"

#include "core/image_size.h"
#include "render/camera.h"

namespace adam::app {

CLI::Validator image_size_validator(bool even) {
  return CLI::Validator(
      [even](std::string& text) -> std::string {
        const auto size = core::parse_image_size(text, even);
        return size ? "" : size.diagnostics().front().message;
      },
      "WxH");
}

CLI::Validator path_validator() {
  return CLI::Validator([](std::string& text) -> std::string { return text.empty() ? "the path is empty" : ""; },
                        "PATH");
}

CLI::Validator camera_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        return render::camera_mode_from_name(text) ? "" : "expected chase, side, top or fixed, got '" + text + "'";
      },
      "chase|side|top|fixed");
}

void add_render_options(CLI::App& command, RenderOptions& options) {
  command.add_option("file", options.file, "Robot script (.adam; - for standard input)")
      ->required()
      ->check(path_validator());
  command.add_option("--png", options.png, "Picture to write (.png)")->required()->check(path_validator());
  command.add_option("--size", options.size, "Picture size in pixels")->check(image_size_validator(false))
      ->capture_default_str();
  command.add_option("--camera", options.camera, "Camera: chase (from the side and above), side (level, from its right), top, or fixed")
      ->check(camera_validator())
      ->capture_default_str();
  command.add_option("--shaders", options.shaders, "Load the shaders from this directory instead of the built-in ones")
      ->check(path_validator());
}

void add_simulate_options(CLI::App& command, SimulateOptions& o) {
  command.add_option("robot", o.robot, "Robot script (.adam; - for standard input)")
      ->required()
      ->check(path_validator());
  command.add_option("--config", o.config, "Config file (TOML) whose [simulation] section sets the physics")
      ->check(path_validator());
  command.add_option("--seconds", o.seconds, "Length of the timed phase in s (overrides the config)");
  command.add_flag("--json", o.json, "Print the result as one JSON object");
  command.add_option("--trajectory", o.trajectory, "Write every cube's pose per frame to this CSV file (.csv)")
      ->check(path_validator());
  command.add_option("--fps", o.fps, "Frames per second of recordings and movies")
      ->check(CLI::Range(1.0, 240.0))
      ->capture_default_str();
  auto* video = command.add_option("--video", o.video, "Record a movie of the whole episode (.mp4 H.264, or .webm)")
                    ->check(path_validator());
  command.add_option("--size", o.size, "Movie size in pixels, both even")->check(image_size_validator(true))
      ->capture_default_str();
  command.add_option("--camera", o.camera, "Camera: chase (follows the robot), side (level, from its right), top, or fixed")
      ->check(camera_validator())
      ->capture_default_str();
  command.add_option("--frames", o.frames, "Also write PNG stills of the movie into this folder")
      ->needs(video)
      ->check(path_validator());
  command.add_option("--frame-every", o.frame_every, "Seconds between stills")
      ->check(CLI::Range(0.01, 3600.0))
      ->capture_default_str();
  command.add_option("--shaders", o.shaders, "Load the shaders from this directory instead of the built-in ones")
      ->check(path_validator());
}

}  // namespace adam::app
