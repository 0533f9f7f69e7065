#include "runs/evaluation_farm.h"

#include <csignal>
#include <ostream>

#include "farm/mpi_launcher.h"
#include "farm/process_pool.h"
#include "runs/sim_evaluator.h"

namespace adam::runs {

namespace {
// what rank 0 broadcasts: the settings of the next stretch of work, or the end of it
constexpr char kSettings = 'S';
constexpr const char* kNoMoreWork = "E";
constexpr const char* kCouldNotStart = "";
}  // namespace

// MPI_Init for the life of the object, MPI_Finalize after it (libadam_mpi.so's session)
class MpiSession {
 public:
  explicit MpiSession(const farm::MpiPlugin& mpi) : m_mpi(mpi) { m_mpi.start(m_rank, m_size); }
  ~MpiSession() { m_mpi.finish(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  const farm::MpiPlugin& plugin() const { return m_mpi; }
  int rank() const { return m_rank; }
  int size() const { return m_size; }

 private:
  const farm::MpiPlugin& m_mpi;
  int m_rank = 0;
  int m_size = 1;
};

EvaluationFarm::EvaluationFarm(std::optional<int> workers, EvaluatorFactory evaluator)
    : m_workers(workers), m_evaluator(std::move(evaluator)) {}

core::Result<std::unique_ptr<EvaluationFarm>> EvaluationFarm::open(bool mpi, std::optional<int> workers,
                                                                   EvaluatorFactory evaluator, std::ostream& err) {
  std::unique_ptr<EvaluationFarm> farm(new EvaluationFarm(workers, std::move(evaluator)));
  if (!mpi && !farm::launched_by_mpi()) return farm;
  const auto plugin = farm::mpi_plugin();
  if (!plugin) return plugin.diagnostics();
  farm->m_mpi = std::make_unique<MpiSession>(**plugin);
  if (workers && farm->m_mpi->rank() == 0 && farm->m_mpi->size() >= 2)
    err << "adam: --workers has no effect under MPI with " << farm->m_mpi->size()
        << " ranks: each rank but rank 0 evaluates one robot at a time\n";
  return farm;
}

EvaluationFarm::~EvaluationFarm() { done(); }

void EvaluationFarm::done() {
  if (m_mpi && m_mpi->rank() == 0 && !m_told) m_mpi->plugin().broadcast_from_root(kNoMoreWork);
  m_told = true;
}

bool EvaluationFarm::serves() const { return m_mpi && m_mpi->rank() > 0; }

bool EvaluationFarm::under_mpi() const { return m_mpi && m_mpi->size() >= 2; }

evo::EvaluateOne EvaluationFarm::scoring(const RunConfig& config) const {
  const int episodes = config.evolution.robust_evaluations;
  return m_evaluator ? m_evaluator(config.simulation, episodes) : sim_evaluator(config.simulation, episodes);
}

int EvaluationFarm::serve(std::ostream& err) {
  // Ctrl-C and SIGTERM are rank 0's to handle; this rank ends when told to stop
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGTERM, SIG_IGN);
  for (;;) {
    const std::string message = m_mpi->plugin().broadcast_from_root("");
    if (message == kCouldNotStart) return 1;
    if (message == kNoMoreWork) return 0;
    const auto config = parse_config(message.substr(1), "settings from rank 0");
    if (!config) {
      err << core::format_all(config.diagnostics());
      return 1;
    }
    m_mpi->plugin().serve_rank(scoring(*config), reference_evaluator(config->simulation),
                               config->evolution.worker_time_limit);
  }
}

void EvaluationFarm::abandon() {
  if (m_mpi && m_mpi->rank() == 0 && !m_told) m_mpi->plugin().broadcast_from_root(kCouldNotStart);
  m_told = true;
}

// worker processes evaluate; fork() happens before anything starts threads. A --workers
// override changes no result, so the config and the checkpoint keep the configured
// count; run.json records the one used.
int EvaluationFarm::run(const RunConfig& config, const EvaluationWork& work) {
  // a single rank keeps the worker processes, and with them the crash and hang guards
  if (under_mpi()) {
    m_mpi->plugin().broadcast_from_root(kSettings + write_config(config));
    const auto evaluator = m_mpi->plugin().make_evaluator(m_mpi->size(), reference_evaluator(config.simulation).count);
    return work(*evaluator, m_mpi->size() - 1);  // ranks 1 … size-1 evaluate
  }
  evo::Config pool_config = config.evolution;
  if (m_workers) pool_config.workers = *m_workers;
  farm::ProcessPool pool(scoring(config), farm::pool_options(pool_config), reference_evaluator(config.simulation));
  return work(pool, pool.workers());
}

}  // namespace adam::runs
