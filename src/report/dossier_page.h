#pragma once
// The robot dossier's page: what it says of one robot, as plain data, and the function
// that fills templates/dossier.html with it. Paths are relative to the dossier's folder;
// the builder (report/dossier.h) writes the files they name.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "report/page.h"
#include "robot/robot.h"
#include "sim/episode.h"
#include "sim/gait.h"
#include "sim/settings.h"
#include "sim/verify.h"

namespace adam::report {

/// Where a robot of a run comes from.
struct DossierLineage {
  std::uint64_t id = 0;
  std::optional<std::uint64_t> mother;  ///< its first parent; none for a random robot
  std::string made_by;                  ///< the operator that made it ("crossover", "mutation", ...)
  int born = 0;                         ///< iteration it was born in (0: the first population)
  double run_fitness = 0.0;             ///< m, its fitness in the run
  int rank = 0;                         ///< in the hall of fame, 1 the best; 0 when not in it
};

/// The verdict of sim::verify, as run.json records it or as just measured.
struct DossierVerdict {
  bool robust = false;
  double worst_ratio = 0.0;
  std::string worst_condition;
  std::string origin;                               ///< "recorded by the run" or "measured for this dossier"
  std::vector<sim::ConditionResult> conditions;     ///< empty when only the summary is known
};

struct DossierMovie {
  std::string src;    ///< file in the folder
  std::string label;  ///< "chase camera"
  int width = 0;      ///< px
  int height = 0;     ///< px
};

struct DossierPage {
  std::string name;                 ///< the robot's name
  std::string source;               ///< "Script examples/snake.adam", "Robot 123 of run out/demo"
  std::string generator;            ///< "adam 0.1.0"
  std::string generated;            ///< ISO 8601 UTC
  std::string stylesheet = "style.css";
  sim::Settings settings;
  sim::EpisodeResult episode;
  sim::GaitStats gait;
  double mass = 0.0;                ///< kg
  const robot::Robot* robot = nullptr;
  std::vector<std::string> paths;   ///< (nmodule) module paths
  std::string script;               ///< the script as shown
  std::string script_file;          ///< "robot.adam"
  std::optional<DossierVerdict> verdict;
  std::optional<DossierLineage> lineage;
  std::optional<DossierMovie> views;   ///< the three cameras in one movie
  std::vector<DossierMovie> movies;    ///< one per camera
  std::string replay;                  ///< "replay.html"
  std::string gait_svg;                ///< "gait.svg"
  std::string joints_svg;              ///< "joints.svg"; empty when the robot has no hinge
  std::vector<Link> downloads;
};

/// index.html of the dossier.
std::string render_dossier_page(std::string_view page_template, const DossierPage& page);

}  // namespace adam::report
