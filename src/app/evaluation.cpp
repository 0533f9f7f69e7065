#include "app/evaluation.h"

#include <csignal>
#include <ostream>

#include "farm/mpi_evaluator.h"
#include "farm/process_pool.h"
#include "runs/sim_evaluator.h"

namespace adam::app {

namespace {
// what rank 0 broadcasts: the settings of the next stretch of work, or the end of it
constexpr char kSettings = 'S';
constexpr const char* kNoMoreWork = "E";
constexpr const char* kCouldNotStart = "";
}  // namespace

EvaluationFarm::EvaluationFarm(bool mpi, std::optional<int> workers, EvaluatorFactory evaluator)
    : m_workers(workers), m_evaluator(std::move(evaluator)) {
  if (mpi || farm::launched_by_mpi()) m_mpi = std::make_unique<farm::MpiSession>(nullptr, nullptr);
}

EvaluationFarm::~EvaluationFarm() { done(); }

void EvaluationFarm::done() {
  if (m_mpi && m_mpi->rank() == 0 && !m_told) farm::broadcast_from_root(kNoMoreWork);
  m_told = true;
}

bool EvaluationFarm::serves() const { return m_mpi && m_mpi->rank() > 0; }

evo::EvaluateOne EvaluationFarm::scoring(const sim::Settings& settings) const {
  return m_evaluator ? m_evaluator(settings) : runs::sim_evaluator(settings);
}

int EvaluationFarm::serve(std::ostream& err) {
  std::signal(SIGINT, SIG_IGN);  // Ctrl-C is rank 0's to handle
  for (;;) {
    const std::string message = farm::broadcast_from_root("");
    if (message == kCouldNotStart) return kExitInvalid;
    if (message == kNoMoreWork) return kExitOk;
    const auto config = runs::parse_config(message.substr(1), "settings from rank 0");
    if (!config) {
      err << core::format_all(config.diagnostics());
      return kExitInvalid;
    }
    farm::serve_mpi_rank(scoring(config->simulation), config->evolution.worker_time_limit);
  }
}

void EvaluationFarm::abandon() {
  if (m_mpi && m_mpi->rank() == 0 && !m_told) farm::broadcast_from_root(kCouldNotStart);
  m_told = true;
}

// worker processes evaluate; fork() happens before anything starts threads. A --workers
// override changes no result, so the config and the checkpoint keep the configured
// count; run.json records the one used.
int EvaluationFarm::run(const runs::RunConfig& config, const EvaluationWork& work) {
  // a single rank keeps the worker processes, and with them the crash and hang guards
  if (m_mpi && m_mpi->size() >= 2) {
    farm::broadcast_from_root(kSettings + runs::write_config(config));
    farm::MpiEvaluator evaluator(m_mpi->size());
    return work(evaluator, evaluator.workers());
  }
  evo::Config pool_config = config.evolution;
  if (m_workers) pool_config.workers = *m_workers;
  farm::ProcessPool pool(scoring(config.simulation), farm::pool_options(pool_config));
  return work(pool, pool.workers());
}

}  // namespace adam::app
