#pragma once
// The dossiers of a run's robots, made in worker processes (farm/worker_pool.h), one per
// processor. A dossier is CPU-bound drawing and encoding; llvmpipe's own threads keep one
// dossier at about 1.4 of 2 processors, and spend part of that waiting on each other. So
// each worker draws single-threaded (LP_NUM_THREADS=0, unless the caller set it): on 2
// cores, five dossiers took 1.12-1.35x less time than one after the other in one process
// (tests/bench/dossier.sh, docs/performance.md).
//
// NOTE: the workers are forks of this process, so they must be started before it draws
// anything or starts any thread (start() declines otherwise). Once they run, the report
// draws beside them (report/fame_films.h).

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/result.h"
#include "farm/worker_pool.h"
#include "report/dossier.h"
#include "runs/run_folder.h"

namespace adam::report {

struct DossierJob {
  std::uint64_t id = 0;  ///< a robot of the run
  std::string dir;       ///< where its dossier goes
};

class DossierWorkers {
 public:
  /// Workers for dossiers of the run in `folder`, one per processor; null when there is a
  /// single processor or this process runs more than one thread.
  static std::unique_ptr<DossierWorkers> start(const runs::RunFolder& folder);

  /// Each job's dossier, as make_run_dossier makes it. Stops early, the jobs not done
  /// failing, when `stop` returns true (asked every 100 ms). It never forks (a lost worker
  /// is not replaced: its job fails, and the others go on in the workers left), so it
  /// may run in a thread beside others.
  std::vector<core::Result<MadeDossier>> make(const std::vector<DossierJob>& jobs,
                                              const std::function<bool()>& stop);

  int workers() const { return m_pool.workers(); }

  /// `workers` processes, each holding a copy of `folder`; throws as WorkerPool does.
  DossierWorkers(const runs::RunFolder& folder, int workers);

 private:
  farm::WorkerPool m_pool;
};

}  // namespace adam::report
