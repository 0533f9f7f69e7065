#pragma once
// What the report films of its hall of fame: a dossier for each robot it shows
// (dossiers/<id>/index.html, see report/dossier.h), made in worker processes where it can
// (report/dossier_workers.h), and the race of the best of them in one movie (race.mp4).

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
  int workers = 0;                    ///< worker processes that made the dossiers; 0: this one
  core::Diagnostics notes;
};

/// Writes the dossiers of `fame` and the race of its first `raced` into `stage`. Call it
/// before this process draws anything, so that the dossiers can be made in workers.
core::Result<FameFilms> film_fame(const runs::RunFolder& folder, const std::vector<const evo::Individual*>& fame,
                                  const ReportStage& stage, std::size_t raced);

}  // namespace adam::report
