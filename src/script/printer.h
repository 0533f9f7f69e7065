#pragma once
// The canonical form of docs/script.md: two-space indentation, one attachment per line,
// modules in the order written, parts as declared, numbers in the shortest form that
// reads back as the same double. Comments and single blank lines are kept where they were.

#include <string>
#include <vector>

#include "robot/robot.h"
#include "script/ast.h"

namespace adam::script {

std::string print(const Document& doc);

/// A document for a robot that has no parts: modules named m0, m1, ... in preorder and
/// one control line (all three fields) per powered module. `header_comments` are printed
/// as '#' lines above the robot line. The robot's tree must be sound (validate_structure()).
Document document_of(const robot::Robot& robot, std::vector<std::string> header_comments = {});

/// print(document_of(robot, header_comments)).
std::string print_robot(const robot::Robot& robot, std::vector<std::string> header_comments = {});

/// Whether `name` can be a robot, part or module name (a NAME that is not reserved).
bool is_valid_name(const std::string& name);

}  // namespace adam::script
