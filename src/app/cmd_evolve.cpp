#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <optional>
#include <ostream>

#include "app/commands.h"
#include "app/interrupt.h"
#include "app/plugins.h"
#include "app/progress.h"
#include "core/machine.h"
#include "core/numbers.h"
#include "farm/mpi_launcher.h"
#include "farm/process_pool.h"
#include "runs/baselines.h"
#include "runs/config.h"
#include "runs/run_folder.h"
#include "runs/sim_evaluator.h"

namespace adam::app {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// a new run's folder and config, or the run in --resume's folder
struct Setup {
  std::string dir;
  runs::RunConfig config;
  std::optional<evo::Evolution> run;  ///< restored state; empty for a new run
  runs::RunRecord record;
  bool fresh = true;                  ///< no baselines measured yet
  std::optional<runs::RunLock> lock;  ///< held while the run works in its folder
};

int fail(std::ostream& err, const core::Diagnostics& d) {
  err << core::format_all(d);
  return kExitInvalid;
}

core::Result<Setup> new_run(const EvolveOptions& o) {
  Setup s;
  auto config = runs::load_config(o.config);
  if (!config) return config.diagnostics();
  s.config = *config;
  s.record.config_name = o.config.empty() ? "default" : fs::path(o.config).stem().string();
  s.dir = o.out.empty() ? "out/" + s.record.config_name + "-" + std::to_string(s.config.seed) : o.out;
  auto lock = runs::create_run_folder(s.dir, s.config);
  if (!lock) return lock.diagnostics();
  s.lock.emplace(std::move(lock).value());
  s.record.clock.started = core::utc_now();
  return s;
}

core::Result<Setup> resumed_run(const EvolveOptions& o) {
  std::error_code ec;
  if (!fs::is_directory(o.resume, ec)) return core::error_at(o.resume, 0, 0, "holds no run to resume (no such folder)");
  auto lock = runs::RunLock::acquire(o.resume);
  if (!lock) return lock.diagnostics();
  runs::remove_stale_temp_files(o.resume);
  auto folder = runs::read_run_folder(o.resume, runs::Need::config);
  if (!folder) return folder.diagnostics();
  Setup s;
  s.lock.emplace(std::move(lock).value());
  s.dir = o.resume;
  s.config = folder->config;
  if (folder->run) {
    s.run = std::move(folder->run);
    s.record = folder->record;
    ++s.record.clock.sessions;
    s.fresh = false;
  } else {
    // stopped before its first checkpoint: start over
    s.record.config_name = fs::path(s.dir).filename().string();
    s.record.clock.started = core::utc_now();
  }
  return s;
}

core::Result<Setup> setup_run(const EvolveOptions& options) {
  return options.resume.empty() ? new_run(options) : resumed_run(options);
}

evo::EvaluateOne evaluator_for(const EvolveOptions& options, const sim::Settings& settings) {
  return options.evaluator ? options.evaluator(settings) : runs::sim_evaluator(settings);
}

// the baselines under the run's settings, and how they read in the progress line
core::Result<bool> measure_baselines(Setup& s, evo::Evaluator& pool) {
  auto baselines = runs::load_baselines(s.config.evolution.geometry);
  if (!baselines) return baselines.diagnostics();
  std::vector<robot::Robot> robots;
  for (const auto& b : *baselines) robots.push_back(b.robot);
  const auto results = pool.evaluate(robots);
  for (std::size_t i = 0; i < results.size(); ++i)
    s.record.baselines.push_back({(*baselines)[i].name, results[i].fitness, results[i].failure});
  return true;
}

std::string baseline_text(const runs::RunRecord& record) {
  std::string text;
  for (const auto& b : record.baselines)
    text += (text.empty() ? "" : ", ") + b.name + " " + core::format_fixed(b.fitness, 3) + " m";
  return text;
}

// the run itself, whichever evaluator spreads the work
int evolve(Setup& s, evo::Evaluator& pool, int workers, const EvolveOptions& options, std::ostream& out,
           std::ostream& err, bool under_mpi = false) {
  Progress progress(err, ::isatty(STDERR_FILENO) != 0, options.quiet);
  s.record.clock.workers = workers;
  InterruptGuard interrupt;
  // an MPI launcher may kill every rank soon after it passes on a signal: say it first
  if (under_mpi)
    interrupt.say_at_once("\nadam: stopping; the last checkpoint is intact. Resume with:\n  adam evolve --resume " +
                          s.dir + "\n");
  const auto session_start = Clock::now();
  std::int64_t session_evaluations = 0;

  if (s.fresh)
    if (auto measured = measure_baselines(s, pool); !measured) return fail(err, measured.diagnostics());
  if (!s.run) {
    auto created = evo::Evolution::create(s.config.evolution, s.config.seed);
    if (!created) return fail(err, created.diagnostics());
    s.run.emplace(std::move(created).value());
  }
  evo::Evolution& run = *s.run;
  run.set_context(runs::write_config(s.config));  // the checkpoint belongs to this config
  const std::string baselines = baseline_text(s.record);
  progress.say((s.fresh ? "evolving into " : "resuming ") + s.dir + " (" + std::to_string(workers) +
               " workers; baselines: " + baselines + ")");

  // the loop: save after every iteration, stop cleanly when asked
  const double wall_before = run.log().empty() ? 0.0 : run.log().back().wall_seconds;
  const double seconds = s.config.simulation.seconds;
  const auto save = [&](bool final) {
    s.record.clock.wall_seconds = wall_before + std::chrono::duration<double>(Clock::now() - session_start).count();
    s.record.clock.ended = final ? core::utc_now() : "";
    return runs::save_run(s.dir, run, s.record, seconds, final);
  };
  while (!run.finished()) {
    const std::int64_t before = run.state().evaluations;
    if (!run.initialized()) run.initialize(pool);
    else run.step(pool);
    session_evaluations += run.state().evaluations - before;
    const double session = std::chrono::duration<double>(Clock::now() - session_start).count();
    run.set_wall_seconds(wall_before + session);
    if (auto saved = save(false); !saved) {
      progress.finish();
      err << core::format_all(saved.diagnostics()) << "adam: the run stopped; the last checkpoint in " << s.dir
          << " is intact: resume with 'adam evolve --resume " << s.dir << "'\n";
      return kExitInvalid;
    }
    const double rate = session > 0 ? static_cast<double>(session_evaluations) / session : 0.0;
    const int left = run.config().iterations - run.iteration();
    const double per_iteration = rate > 0 ? run.config().population / rate : 0.0;
    progress.update(run.iteration(), run.config().iterations, run.best().fitness, rate, left * per_iteration);
    if (InterruptGuard::interrupted()) {
      progress.finish();
      err << "adam: " << interrupt_name(InterruptGuard::signal_number()) << " after iteration " << run.iteration()
          << "; the checkpoint is saved. Resume with:\n"
          << "  adam evolve --resume " << s.dir << "\n";
      return 128 + InterruptGuard::signal_number();
    }
  }
  if (auto saved = save(true); !saved) {
    progress.finish();
    err << core::format_all(saved.diagnostics())
        << "adam: the run ended but its last files could not be written; the checkpoint in " << s.dir
        << " is intact: free some space and run 'adam evolve --resume " << s.dir << "'\n";
    return kExitInvalid;
  }
  progress.finish();
  if (!options.no_report) {
    if (const int reported = write_report(s.dir, out, err); reported != kExitOk) {
      if (InterruptGuard::interrupted())
        err << "adam: the run is complete; make its report with 'adam report " << s.dir << "'\n";
      return reported;
    }
  }
  const auto& best = run.best();
  out << "best robot: id " << best.id << ", " << core::format_fixed(best.fitness, 3) << " m in "
      << core::format_double(seconds) << " s (baselines: " << baselines << ")\n"
      << "run folder: " << s.dir << "\n";
  return kExitOk;
}

// worker processes evaluate; fork() happens before anything starts threads. A --workers
// override changes no result, so the config and the checkpoint keep the configured
// count; run.json records the one used.
int evolve_in_pool(Setup& setup, const EvolveOptions& options, std::ostream& out, std::ostream& err) {
  evo::Config pool_config = setup.config.evolution;
  if (options.workers) pool_config.workers = *options.workers;
  farm::ProcessPool pool(evaluator_for(options, setup.config.simulation), farm::pool_options(pool_config));
  return evolve(setup, pool, pool.workers(), options, out, err);
}

// MPI_Init for the life of the object, MPI_Finalize after it (libadam_mpi.so's session)
class MpiSession {
 public:
  explicit MpiSession(const farm::MpiPlugin& mpi) : m_mpi(mpi) { m_mpi.start(m_rank, m_size); }
  ~MpiSession() { m_mpi.finish(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return m_rank; }
  int size() const { return m_size; }

 private:
  const farm::MpiPlugin& m_mpi;
  int m_rank = 0;
  int m_size = 1;
};

// under mpirun: rank 0 runs the evolution, the other ranks only evaluate, with the
// settings rank 0 sends them (they touch no file). MPI lives in libadam_mpi.so, opened
// only here (app/plugins.h).
int evolve_mpi(const EvolveOptions& options, std::ostream& out, std::ostream& err) {
  const auto opened = mpi_plugin();
  if (!opened) return fail(err, opened.diagnostics());
  const farm::MpiPlugin& plugin = **opened;
  MpiSession mpi(plugin);
  if (mpi.rank() > 0) {
    // Ctrl-C and SIGTERM are rank 0's to handle; this rank ends when told to stop
    std::signal(SIGINT, SIG_IGN);
    std::signal(SIGTERM, SIG_IGN);
    const std::string settings = plugin.broadcast_from_root("");
    if (settings.empty()) return kExitInvalid;  // rank 0 could not start the run
    const auto config = runs::parse_config(settings, "settings from rank 0");
    if (!config) return fail(err, config.diagnostics());
    plugin.serve_rank(evaluator_for(options, config->simulation), config->evolution.worker_time_limit);
    return kExitOk;
  }
  auto setup = setup_run(options);
  plugin.broadcast_from_root(setup ? runs::write_config(setup->config) : "");
  if (!setup) return fail(err, setup.diagnostics());
  // a single rank keeps the worker processes, and with them the crash and hang guards
  if (mpi.size() < 2) return evolve_in_pool(*setup, options, out, err);
  if (options.workers)
    err << "adam: --workers has no effect under MPI with " << mpi.size()
        << " ranks: each rank but rank 0 evaluates one robot at a time\n";
  const auto evaluator = plugin.make_evaluator(mpi.size());
  return evolve(*setup, *evaluator, mpi.size() - 1, options, out, err, true);  // ranks 1 … size-1 evaluate
}

}  // namespace

int run_evolve(const EvolveOptions& options, std::ostream& out, std::ostream& err) {
  if (options.mpi || farm::launched_by_mpi()) return evolve_mpi(options, out, err);
  auto setup = setup_run(options);
  if (!setup) return fail(err, setup.diagnostics());
  return evolve_in_pool(*setup, options, out, err);
}

}  // namespace adam::app
