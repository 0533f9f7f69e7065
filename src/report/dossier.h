#pragma once
// `adam inspect`: the dossier of one robot, a self-contained folder that opens offline
// (index.html). The robot is simulated again under the given settings and recorded; the
// folder gets its movies from three cameras and their composite, a 3D replay, the gait
// diagram, the joint traces, the trajectory file, the script and the numbers. It is
// staged beside `dir` and renamed into place, so a dossier that fails leaves the previous
// one (or none).

#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "report/dossier_page.h"
#include "robot/robot.h"
#include "sim/episode.h"
#include "sim/settings.h"
#include "sim/trajectory.h"

namespace adam::report {

struct DossierRobot {
  robot::Robot robot;               ///< valid
  std::vector<std::string> paths;   ///< (nmodule) module paths; empty: m0, m1, ...
  std::string script;               ///< the script text; empty: printed from `robot`
  std::string source;               ///< where it comes from, for the page's first line
  sim::Settings settings;
  std::optional<DossierLineage> lineage;  ///< when it comes from a run
  std::optional<DossierVerdict> verdict;  ///< a verdict already known (run.json); else measured
};

struct MadeDossier {
  std::string index;        ///< path of index.html
  double distance = 0.0;    ///< m, in the new episode
  std::uintmax_t bytes = 0; ///< the folder's size
  core::Diagnostics notes;  ///< warnings, e.g. that VP9 replaced H.264
};

/// The episode a dossier shows: the robot simulated again under its settings and recorded
/// 50 times a second, its modules named by their paths.
sim::EpisodeResult record_episode(const DossierRobot& robot, sim::Trajectory& trajectory);

/// Writes the dossier of `robot` into `dir` (made if missing, replaced if there).
core::Result<MadeDossier> make_dossier(const DossierRobot& robot, const std::string& dir);

}  // namespace adam::report
