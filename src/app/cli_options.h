#pragma once
// Command-line options of the commands that take many, and the validators they share.

#include <CLI/CLI.hpp>
#include <string>

#include "app/commands.h"

namespace adam::app {

/// Accepts "WxH" sizes such as 640x480 (`even`: both sides even, as movies need).
CLI::Validator image_size_validator(bool even);

/// Refuses an empty path (`--out ""`), which would otherwise mean "none".
CLI::Validator path_validator();

/// Accepts the camera names chase, top and fixed.
CLI::Validator camera_validator();

/// The options of `adam render` on `command`, stored into `options`.
void add_render_options(CLI::App& command, RenderOptions& options);

/// The options of `adam simulate`.
void add_simulate_options(CLI::App& command, SimulateOptions& options);

}  // namespace adam::app
