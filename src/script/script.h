#pragma once
// The Adam script, public entry points: text -> checked robot, and robot -> text.

#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "robot/assemble.h"
#include "robot/robot.h"
#include "robot/validate.h"
#include "script/ast.h"
#include "script/build.h"
#include "script/parser.h"
#include "script/printer.h"

namespace adam::script {

struct Loaded {
  Document document;               ///< as written (for fmt)
  robot::Robot robot;              ///< expanded, controls applied, validated
  std::vector<std::string> paths;  ///< (nmodule) module paths
};

/// Parses, builds and validates a script. `file` is only used in messages.
core::Result<Loaded> load(std::string_view text, const std::string& file, const robot::Geometry& geometry = {},
                          const robot::Limits& limits = {});

/// The canonical text of a script, or its diagnostics. Only valid robots are formatted.
core::Result<std::string> format(std::string_view text, const std::string& file);

}  // namespace adam::script
