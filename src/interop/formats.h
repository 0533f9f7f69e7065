#pragma once
// Robots for other simulators: the entry point of the interop subsystem. A robot and the
// settings it runs under become the text of an MJCF model (MuJoCo) or of a URDF robot
// description; nothing here reads or writes files.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "robot/robot.h"
#include "sim/settings.h"

namespace adam::interop {

enum class Format { mjcf, urdf };

/// "MJCF" or "URDF".
std::string_view format_name(Format format);

/// The format a file name asks for by its extension: .xml or .mjcf for MJCF, .urdf for
/// URDF (any case); nullopt for any other.
std::optional<Format> format_from_path(std::string_view path);

/// The robot in `format`. `paths` are the modules' paths as the script names them (empty:
/// m0, m1, ...). An invalid robot or settings give diagnostics instead.
core::Result<std::string> export_robot(Format format, const robot::Robot& robot, const std::vector<std::string>& paths,
                                       const sim::Settings& settings);

}  // namespace adam::interop
