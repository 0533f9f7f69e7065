#pragma once
// Document -> robot::Robot: parts expanded at every `use`, module paths, control settings
// applied, then the robot validated (faces, module limit, intersections). Every problem
// becomes a diagnostic at the place in the file that caused it.

#include <string>
#include <vector>

#include "core/result.h"
#include "robot/assemble.h"
#include "robot/robot.h"
#include "robot/validate.h"
#include "script/ast.h"

namespace adam::script {

struct Built {
  robot::Robot robot;
  std::vector<std::string> paths;  ///< (nmodule) "front_left.hip", in preorder
};

core::Result<Built> build(const Document& doc, const std::string& file, const robot::Geometry& geometry,
                          const robot::Limits& limits);

/// Whether `selector` (segments, "*" = any one) matches the dotted `path`.
bool selector_matches(const std::vector<std::string>& selector, const std::string& path);

}  // namespace adam::script
