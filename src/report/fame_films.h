#pragma once
// What the report films of its hall of fame: a dossier for each robot it shows
// (dossiers/<id>/index.html, see report/dossier.h), and the race of the best of them in
// one movie (race.mp4). The dossiers are made in worker processes where they can be
// (report/dossier_workers.h), and meanwhile this process draws the race and the rest of
// the report: on 2 cores the workers alone would leave a core idle while this process
// draws, and this process alone would leave one idle while they finish.

#include <atomic>
#include <future>
#include <memory>
#include <string>
#include <vector>

#include "core/result.h"
#include "evo/individual.h"
#include "report/dossier.h"
#include "report/dossier_workers.h"
#include "report/stage.h"
#include "runs/run_folder.h"

namespace adam::report {

class FameFilming {
 public:
  /// Starts the dossiers of `fame` into `stage`. Call it before this process draws
  /// anything or starts a thread, so that the workers can be forked; without workers the
  /// dossiers are made here, one after the other, before it returns.
  static core::Result<std::unique_ptr<FameFilming>> start(const runs::RunFolder& folder,
                                                          const std::vector<const evo::Individual*>& fame,
                                                          const ReportStage& stage);
  /// Stops the workers if they are still at it.
  ~FameFilming();
  FameFilming(const FameFilming&) = delete;
  FameFilming& operator=(const FameFilming&) = delete;

  /// Each robot's index.html relative to the report, in the order of `fame`.
  const std::vector<std::string>& dossiers() const { return m_dossiers; }

  /// Draws the race of the first `raced` robots of `fame` into race.mp4, here; its name
  /// relative to the report.
  core::Result<std::string> race(std::size_t raced, core::Diagnostics& notes);

  /// Waits for the dossiers; the first failure fails it. The worker processes that made
  /// them (0: this one).
  core::Result<int> finish(core::Diagnostics& notes);

 private:
  using Made = std::vector<core::Result<MadeDossier>>;
  FameFilming(const runs::RunFolder& folder, std::vector<const evo::Individual*> fame, const ReportStage& stage);

  const runs::RunFolder& m_folder;
  const std::vector<const evo::Individual*> m_fame;
  const ReportStage& m_stage;
  std::vector<std::string> m_dossiers;
  std::unique_ptr<DossierWorkers> m_workers;
  std::atomic<bool> m_cancel{false};
  std::future<Made> m_making;  // the workers' dossiers, or
  Made m_made;                 // those made here
};

}  // namespace adam::report
