#pragma once
// Where a command's robots are evaluated: in worker processes that this process forks, or,
// under an MPI launcher, on the other ranks of the job while rank 0 runs the command.
// `adam evolve` and `adam experiment` both go through it.
//
//   auto farm = EvaluationFarm::open(options.mpi, options.workers, options.evaluator, err);
//   if (farm->serves()) return farm->serve(err);     // an MPI rank other than 0
//   ... rank 0 (or no MPI): read the files, then, once per set of settings:
//   farm.run(config, [&](evo::Evaluator& evaluator, int workers) { ...; return kExitOk; });
//
// Rank 0 sends each set of settings to the other ranks as it starts it, and tells them
// when there are no more; they touch no file. A single rank (or --mpi without a launcher)
// evaluates in worker processes as without MPI. MPI lives in libadam_mpi.so, opened only
// here (farm/mpi_launcher.h).

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>

#include "core/result.h"
#include "evo/evaluator.h"
#include "runs/config.h"
#include "sim/settings.h"

namespace adam::runs {

class MpiSession;

/// How robots are scored: the function for the simulation settings and
/// evolution.robust_evaluations. Empty means runs::sim_evaluator; a caller may wrap it,
/// e.g. to inject faults in tests. The reference conditions (evolution.verify_top) are
/// always runs::reference_evaluator.
using EvaluatorFactory = std::function<evo::EvaluateOne(const sim::Settings&, int robust_evaluations)>;

/// What runs once an evaluator is ready: given it and its number of workers, it returns
/// the command's exit code.
using EvaluationWork = std::function<int(evo::Evaluator& evaluator, int workers)>;

class EvaluationFarm {
 public:
  /// MPI when `mpi` or an MPI launcher started this process; `workers` overrides the
  /// config's count of worker processes (under MPI it has no effect, and `err` says so);
  /// `evaluator` makes the scoring function (empty: by simulation). Fails when MPI is
  /// wanted and libadam_mpi.so cannot be opened.
  static core::Result<std::unique_ptr<EvaluationFarm>> open(bool mpi, std::optional<int> workers,
                                                            EvaluatorFactory evaluator, std::ostream& err);
  ~EvaluationFarm();  ///< rank 0: tells the other ranks that no more work comes
  EvaluationFarm(const EvaluationFarm&) = delete;
  EvaluationFarm& operator=(const EvaluationFarm&) = delete;

  /// True on an MPI rank other than 0: it only evaluates (serve).
  bool serves() const;

  /// True when the other ranks of an MPI job evaluate.
  bool under_mpi() const;

  /// Such a rank's whole part: robots under each set of settings rank 0 sends, until it
  /// says there are no more (exit 0) or that it could not start (exit 1).
  int serve(std::ostream& err);

  /// `work` with robots evaluated under `config`'s settings and time limit: a pool of
  /// worker processes made for it (fork() happens before `work` starts anything else), or
  /// the MPI ranks.
  int run(const RunConfig& config, const EvaluationWork& work);

  /// Rank 0 has no more work for the other ranks: they end (exit 0). The destructor
  /// says so too, unless abandon() or done() has.
  void done();

  /// Rank 0 could not start its work: the other ranks stop with exit 1.
  void abandon();

 private:
  EvaluationFarm(std::optional<int> workers, EvaluatorFactory evaluator);
  evo::EvaluateOne scoring(const RunConfig& config) const;

  std::optional<int> m_workers;
  EvaluatorFactory m_evaluator;
  std::unique_ptr<MpiSession> m_mpi;  ///< null without MPI
  bool m_told = false;                      ///< the other ranks know there is no more work
};

}  // namespace adam::runs
