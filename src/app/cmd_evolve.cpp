#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <optional>
#include <ostream>

#include "app/baselines.h"
#include "app/commands.h"
#include "app/config.h"
#include "app/files.h"
#include "app/interrupt.h"
#include "app/progress.h"
#include "app/run_folder.h"
#include "app/sim_evaluator.h"
#include "core/numbers.h"
#include "evo/mpi_evaluator.h"
#include "evo/process_pool.h"

namespace adam::app {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// a new run's folder and config, or the run in --resume's folder
struct Setup {
  std::string dir;
  RunConfig config;
  std::string config_name;
  std::optional<evo::Evolution> run;  ///< restored state; empty for a new run
  RunContext context;
  bool fresh = true;                  ///< no baselines measured yet
};

int fail(std::ostream& err, const core::Diagnostics& d) {
  err << core::format_all(d);
  return kExitInvalid;
}

core::Result<Setup> new_run(const EvolveOptions& o) {
  Setup s;
  auto config = load_config(o.config);
  if (!config) return config.diagnostics();
  s.config = *config;
  s.config_name = o.config.empty() ? "default" : fs::path(o.config).stem().string();
  s.dir = o.out.empty() ? "out/" + s.config_name + "-" + std::to_string(s.config.seed) : o.out;
  if (auto c = create_run_folder(s.dir); !c) return c.diagnostics();
  if (auto w = write_text_file(s.dir + "/" + kConfigFile, write_config(s.config)); !w) return w.diagnostics();
  s.context.clock.started = utc_now();
  return s;
}

core::Result<Setup> resumed_run(const EvolveOptions& o) {
  Setup s;
  s.dir = o.resume;
  if (!fs::exists(s.dir + "/" + kConfigFile))
    return core::error_at(s.dir, 0, 0, std::string("holds no run to resume (no ") + kConfigFile + ")");
  remove_stale_temp_files(s.dir);
  auto config = load_config(s.dir + "/" + kConfigFile);
  if (!config) return config.diagnostics();
  s.config = *config;
  const auto json = read_text_file(s.dir + "/run.json");
  s.config_name = fs::path(s.dir).filename().string();
  const std::string checkpoint_path = s.dir + "/" + kCheckpointFile;
  if (fs::exists(checkpoint_path) && json) {
    const auto bytes = read_text_file(checkpoint_path);
    if (!bytes) return bytes.diagnostics();
    auto run = evo::Evolution::restore(*bytes, checkpoint_path);
    if (!run) return run.diagnostics();
    auto context = read_context(*json, s.dir + "/run.json");
    if (!context) return context.diagnostics();
    s.run.emplace(std::move(run).value());
    s.context = *context;
    s.config_name = s.context.config_name;
    ++s.context.clock.sessions;
    s.fresh = false;
  } else {
    s.context.clock.started = utc_now();  // stopped before its first checkpoint: start over
  }
  return s;
}

// the run itself, whichever evaluator spreads the work
int evolve(Setup& s, evo::Evaluator& pool, int workers, const EvolveOptions& options, std::ostream& out,
           std::ostream& err) {
  Progress progress(err, ::isatty(STDERR_FILENO) != 0, options.quiet);
  s.context.clock.workers = workers;
  InterruptGuard interrupt;
  const auto session_start = Clock::now();
  std::int64_t session_evaluations = 0;

  // 2. the baselines, under the run's settings
  if (s.fresh) {
    auto baselines = load_baselines(s.config.evolution.geometry);
    if (!baselines) return fail(err, baselines.diagnostics());
    std::vector<robot::Robot> robots;
    for (const auto& b : *baselines) robots.push_back(b.robot);
    const auto results = pool.evaluate(robots);
    for (std::size_t i = 0; i < results.size(); ++i)
      s.context.baselines.push_back({(*baselines)[i].name, results[i].fitness, results[i].failure});
  }
  std::string baseline_text;
  for (const auto& b : s.context.baselines)
    baseline_text += (baseline_text.empty() ? "" : ", ") + b.name + " " + core::format_fixed(b.fitness, 3) + " m";

  if (!s.run) {
    auto created = evo::Evolution::create(s.config.evolution, s.config.seed);
    if (!created) return fail(err, created.diagnostics());
    s.run.emplace(std::move(created).value());
  }
  evo::Evolution& run = *s.run;
  progress.say((s.fresh ? "evolving into " : "resuming ") + s.dir + " (" + std::to_string(workers) +
               " workers; baselines: " + baseline_text + ")");

  // 3. the loop: save after every iteration, stop cleanly when asked
  const double wall_before = run.log().empty() ? 0.0 : run.log().back().wall_seconds;
  const auto save = [&](bool final) {
    const double session = std::chrono::duration<double>(Clock::now() - session_start).count();
    s.context.clock.wall_seconds = wall_before + session;
    s.context.clock.session_evaluations_per_second = session > 0 ? static_cast<double>(session_evaluations) / session : 0.0;
    s.context.clock.ended = final ? utc_now() : "";
    return save_run(s.dir, run, s.context, final);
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
      err << "adam: interrupted after iteration " << run.iteration() << "; the checkpoint is saved. Resume with:\n"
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
  if (!options.no_report)
    if (const int reported = run_report({s.dir}, out, err); reported != kExitOk) return reported;
  const auto& best = run.best();
  out << "best robot: id " << best.id << ", " << core::format_fixed(best.fitness, 3) << " m in "
      << core::format_double(s.config.simulation.seconds) << " s (baselines: " << baseline_text << ")\n"
      << "run folder: " << s.dir << "\n";
  return kExitOk;
}

core::Result<Setup> setup_run(const EvolveOptions& options) {
  auto setup = options.resume.empty() ? new_run(options) : resumed_run(options);
  if (!setup) return setup;
  setup->context.config_name = setup->config_name;
  setup->context.seconds = setup->config.simulation.seconds;
  return setup;
}

// worker processes evaluate; fork() happens before anything starts threads. A --workers
// override changes no result, so the config and the checkpoint keep the configured
// count; run.json records the one used.
int evolve_in_pool(Setup& setup, const EvolveOptions& options, std::ostream& out, std::ostream& err) {
  evo::Config pool_config = setup.config.evolution;
  if (options.workers) pool_config.workers = *options.workers;
  evo::ProcessPool pool(sim_evaluator(setup.config.simulation), evo::pool_options(pool_config));
  return evolve(setup, pool, pool.workers(), options, out, err);
}

// under mpirun: rank 0 runs the evolution, the other ranks only evaluate, with the
// settings rank 0 sends them (they touch no file)
int evolve_mpi(const EvolveOptions& options, std::ostream& out, std::ostream& err) {
  evo::MpiSession mpi(nullptr, nullptr);
  if (mpi.rank() > 0) {
    std::signal(SIGINT, SIG_IGN);  // Ctrl-C is rank 0's to handle
    const std::string settings = evo::broadcast_from_root("");
    if (settings.empty()) return kExitInvalid;  // rank 0 could not start the run
    const auto config = parse_config(settings, "settings from rank 0");
    if (!config) return fail(err, config.diagnostics());
    evo::serve_mpi_rank(sim_evaluator(config->simulation), config->evolution.worker_time_limit);
    return kExitOk;
  }
  auto setup = setup_run(options);
  evo::broadcast_from_root(setup ? write_config(setup->config) : "");
  if (!setup) return fail(err, setup.diagnostics());
  // a single rank keeps the worker processes, and with them the crash and hang guards
  if (mpi.size() < 2) return evolve_in_pool(*setup, options, out, err);
  evo::MpiEvaluator evaluator(mpi.size());
  return evolve(*setup, evaluator, evaluator.workers(), options, out, err);
}

}  // namespace

int run_evolve(const EvolveOptions& options, std::ostream& out, std::ostream& err) {
  if (options.mpi || evo::launched_by_mpi()) return evolve_mpi(options, out, err);
  auto setup = setup_run(options);
  if (!setup) return fail(err, setup.diagnostics());
  return evolve_in_pool(*setup, options, out, err);
}

}  // namespace adam::app
