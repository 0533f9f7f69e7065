#include "robot/module_rows.h"

#include "robot/module.h"

namespace adam::robot {

std::vector<ModuleRow> module_rows(const Robot& robot, const std::vector<std::string>& paths) {
  const std::vector<std::string> names = paths.size() == robot.modules.size() ? paths : default_names(robot);
  std::vector<ModuleRow> rows;
  for (std::size_t i = 0; i < robot.modules.size(); ++i) {
    const Module& m = robot.modules[i];
    const bool root = m.parent < 0;
    rows.push_back({std::to_string(i), names[i], std::string(kind_name(m.kind)),
                    root ? "-" : names[static_cast<std::size_t>(m.parent)],
                    root ? "-"
                         : "P" + std::to_string(m.parent_face) + " -> P" + std::to_string(m.child_face) + " orient " +
                               std::to_string(m.orient)});
  }
  return rows;
}

}  // namespace adam::robot
