#pragma once
// What the report films of its hall of fame: a dossier for each robot it shows
// (dossiers/<id>/index.html, see report/dossier.h) and their race in one movie (race.mp4).

#include <string>
#include <vector>

#include "core/result.h"
#include "evo/individual.h"
#include "report/stage.h"
#include "runs/run_folder.h"

namespace adam::report {

struct FameFilms {
  std::vector<std::string> dossiers;  ///< (per robot) index.html relative to the report
  std::string race;                   ///< the race movie relative to the report
  core::Diagnostics notes;
};

/// Writes the dossiers of `fame` and their race into `stage`.
core::Result<FameFilms> film_fame(const runs::RunFolder& folder, const std::vector<const evo::Individual*>& fame,
                                  const ReportStage& stage);

}  // namespace adam::report
