#include <unistd.h>

#include <filesystem>
#include <optional>
#include <ostream>

#include "app/commands.h"
#include "core/interrupt_guard.h"
#include "core/numbers.h"
#include "core/progress.h"
#include "runs/config.h"
#include "runs/evaluation_farm.h"
#include "runs/run_session.h"

namespace adam::app {

namespace fs = std::filesystem;

namespace {

// a new run's folder and config, or the run in --resume's folder
core::Result<runs::RunSession> setup_run(const EvolveOptions& o) {
  if (!o.resume.empty()) return runs::RunSession::resume(o.resume, fs::path(o.resume).filename().string());
  auto config = runs::load_config(o.config);
  if (!config) return config.diagnostics();
  const std::string name = o.config.empty() ? "default" : fs::path(o.config).stem().string();
  const std::string dir = o.out.empty() ? "out/" + name + "-" + std::to_string(config->seed) : o.out;
  return runs::RunSession::start(dir, *config, name);
}

std::string baseline_text(const runs::RunRecord& record) {
  std::string text;
  for (const auto& b : record.baselines)
    text += (text.empty() ? "" : ", ") + b.name + " " + core::format_fixed(b.fitness, 3) + " m";
  return text;
}

// the run itself, whichever evaluator spreads the work
int evolve(runs::RunSession& s, evo::Evaluator& pool, int workers, const EvolveOptions& options, std::ostream& out,
           std::ostream& err, bool under_mpi) {
  core::Progress progress(err, ::isatty(STDERR_FILENO) != 0, options.quiet);
  s.set_workers(workers);
  core::InterruptGuard interrupt;
  // an MPI launcher may kill every rank soon after it passes on a signal: say it first
  if (under_mpi)
    interrupt.say_at_once("\nadam: stopping; the last checkpoint is intact. Resume with:\n  adam evolve --resume " +
                          s.dir() + "\n");

  const bool fresh = s.needs_baselines();
  if (fresh) {
    auto measured = runs::measure_baselines(s.config(), pool);
    if (!measured) return fail(err, measured.diagnostics());
    s.set_baselines(std::move(measured).value());
  }
  const std::string baselines = baseline_text(s.record());
  const int episodes = s.config().evolution.robust_evaluations;
  progress.say((fresh ? "evolving into " : "resuming ") + s.dir() + " (" + std::to_string(workers) + " workers; " +
               std::to_string(episodes) + (episodes == 1 ? " episode" : " episodes") +
               " per robot; baselines: " + baselines + ")");

  // the loop: save after every iteration, stop cleanly when asked
  const evo::Evolution& run = s.evolution();
  while (!run.finished()) {
    if (auto saved = s.step(pool); !saved) {
      progress.finish();
      err << core::format_all(saved.diagnostics()) << "adam: the run stopped; the last checkpoint in " << s.dir()
          << " is intact: resume with 'adam evolve --resume " << s.dir() << "'\n";
      return kExitInvalid;
    }
    const double session = s.session_seconds();
    const double rate = session > 0 ? static_cast<double>(s.session_evaluations()) / session : 0.0;
    const int left = run.config().iterations - run.iteration();
    const double per_iteration = rate > 0 ? run.config().population / rate : 0.0;
    progress.update(run.iteration(), run.config().iterations, run.best().fitness, rate, left * per_iteration);
    if (core::InterruptGuard::interrupted()) {
      progress.finish();
      err << "adam: " << core::interrupt_name(core::InterruptGuard::signal_number()) << " after iteration " << run.iteration()
          << "; the checkpoint is saved. Resume with:\n"
          << "  adam evolve --resume " << s.dir() << "\n";
      return 128 + core::InterruptGuard::signal_number();
    }
  }
  // the hall of fame simulated again under reference physics (sim::verify): run.json and
  // the report say which robots' distances belong to them
  progress.say("verifying the hall of fame");
  const auto robust = s.verify_hall_of_fame();
  if (!robust) {
    err << "adam: " << core::interrupt_name(core::InterruptGuard::signal_number())
        << " while verifying the hall of fame; the checkpoint is saved. Resume with:\n"
        << "  adam evolve --resume " << s.dir() << "\n";
    return 128 + core::InterruptGuard::signal_number();
  }
  progress.say("hall of fame: " + std::to_string(*robust) + " of " + std::to_string(s.record().hall_of_fame.size()) +
               " robust");
  if (auto saved = s.finish(); !saved) {
    progress.finish();
    err << core::format_all(saved.diagnostics())
        << "adam: the run ended but its last files could not be written; the checkpoint in " << s.dir()
        << " is intact: free some space and run 'adam evolve --resume " << s.dir() << "'\n";
    return kExitInvalid;
  }
  progress.finish();
  if (!options.no_report) {
    // the session holds the folder's lock, so the report is written under it
    progress.say("writing the report: the hall of fame's dossiers, their race, the timelapse");
    if (const int reported = write_report(s.dir(), out, err); reported != kExitOk) {
      if (core::InterruptGuard::interrupted())
        err << "adam: the run is complete; make its report with 'adam report " << s.dir() << "'\n";
      return reported;
    }
  }
  const auto& best = run.best();
  out << "best robot: id " << best.id << ", " << core::format_fixed(best.fitness, 3) << " m in "
      << core::format_double(s.config().simulation.seconds) << " s (baselines: " << baselines << ")\n"
      << "run folder: " << s.dir() << "\n";
  return kExitOk;
}

}  // namespace

int run_evolve(const EvolveOptions& options, std::ostream& out, std::ostream& err) {
  auto opened = runs::EvaluationFarm::open(options.mpi, options.workers, options.evaluator, err);
  if (!opened) return fail(err, opened.diagnostics());
  runs::EvaluationFarm& farm = **opened;
  if (farm.serves()) return farm.serve(err);
  auto setup = setup_run(options);
  if (!setup) {
    farm.abandon();
    return fail(err, setup.diagnostics());
  }
  return farm.run(setup->config(), [&](evo::Evaluator& evaluator, int workers) {
    return evolve(*setup, evaluator, workers, options, out, err, farm.under_mpi());
  });
}

}  // namespace adam::app
