#pragma once
// The robots of a run folder as dossier subjects: the robot, its script as the run saved
// it, where it comes from (id, mother, iteration), and the verdict run.json records.

#include <cstdint>
#include <optional>
#include <string>

#include "core/result.h"
#include "report/dossier.h"
#include "runs/run_folder.h"

namespace adam::report {

/// The robot `id` of the run in `folder` (its population, which holds the hall of fame, or
/// one of its new bests); the best when `id` is empty. A diagnostic names the run folder
/// and the ids it holds when `id` is not among them.
core::Result<DossierRobot> run_robot(const runs::RunFolder& folder, std::optional<std::uint64_t> id);

/// The dossier of robot `id` (the best when empty) of the run in `run_dir`, written into
/// `dir` (empty: RUN_DIR/dossiers/<id>).
core::Result<MadeDossier> make_run_dossier(const std::string& run_dir, std::optional<std::uint64_t> id,
                                           const std::string& dir);

}  // namespace adam::report
