#pragma once
// A robot's script and the settings it is simulated under, as the commands that take a
// ROBOT.adam and an optional --config read them: the config's [simulation] section (or the
// defaults), then the script built with that section's cube size and mass.

#include <optional>
#include <string>

#include "core/result.h"
#include "script/script.h"
#include "sim/settings.h"

namespace adam::runs {

struct RobotFile {
  sim::Settings settings;
  script::Loaded loaded;  ///< the robot, its module paths and the document
  std::string text;       ///< the script as read
};

/// Reads `config` (empty: the defaults), overrides its timed phase with `seconds` when
/// given, checks the settings, then reads and builds the script `robot`.
core::Result<RobotFile> load_robot_file(const std::string& robot, const std::string& config,
                                        std::optional<double> seconds = std::nullopt);

}  // namespace adam::runs
