#pragma once
// The modules of a robot as rows of text, for `adam check --modules` and the dossier's
// module table: a user writing control selectors reads which module is `front_left.hip`.

#include <string>
#include <vector>

#include "robot/robot.h"

namespace adam::robot {

struct ModuleRow {
  std::string index;   ///< "0", "1", ... (preorder)
  std::string path;    ///< the script's path, or m0, m1, ...
  std::string kind;    ///< "rigid", "powered", "elastic"
  std::string parent;  ///< its parent's path; "-" for the root
  std::string attach;  ///< "P5 -> P0 orient 1" (parent face, own face, quarter turns); "-" for the root
};

/// One row per module; `paths` gives their names when it has one per module.
std::vector<ModuleRow> module_rows(const Robot& robot, const std::vector<std::string>& paths);

}  // namespace adam::robot
