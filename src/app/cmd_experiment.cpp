// adam experiment EXP.toml: every (variant, seed) of an experiment as an ordinary run
// folder under the experiment's folder (runs/experiment_runner.h says in which order), then
// the reports and the summary.

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <ostream>

#include "app/commands.h"
#include "core/interrupt_guard.h"
#include "core/numbers.h"
#include "core/progress.h"
#include "runs/evaluation_farm.h"
#include "runs/experiment_folder.h"
#include "runs/experiment_runner.h"
#include "runs/run_files.h"

namespace adam::app {

namespace fs = std::filesystem;

namespace {

// "1 variant", "2 variants"
std::string count(std::size_t n, const std::string& what) { return std::to_string(n) + " " + what + (n == 1 ? "" : "s"); }

// the runner's news on the progress line:
// "runs 3/20 done, 2 going  evaluations 1 234/8 080  41.2 evals/s  ETA 4m12s"
class ProgressListener final : public runs::ExperimentListener {
 public:
  explicit ProgressListener(core::Progress& progress) : m_progress(progress) {}
  void say(const std::string& line) override { m_progress.say(line); }
  void show(const Counts& c) override {
    const double left = static_cast<double>(std::max<std::int64_t>(0, c.planned - c.evaluations));
    const double eta = c.evaluations_per_second > 0 ? left / c.evaluations_per_second : 0.0;
    m_progress.show("runs " + std::to_string(c.complete) + "/" + std::to_string(c.runs) + " done, " +
                    std::to_string(c.going) + " going  evaluations " + std::to_string(c.evaluations) + "/" +
                    std::to_string(c.planned) + "  " + core::format_fixed(c.evaluations_per_second, 1) +
                    " evals/s  ETA " + core::Progress::duration(eta));
  }

 private:
  core::Progress& m_progress;
};

// every run, one group of settings after the other, on the farm's evaluators
int run_all(runs::ExperimentRunner& runner, runs::EvaluationFarm& farm, const ExperimentOptions& options, std::ostream& err) {
  core::Progress progress(err, ::isatty(STDERR_FILENO) != 0, options.quiet);
  ProgressListener listener(progress);
  const auto& e = runner.experiment();
  progress.say("experiment " + e.name + " in " + runner.dir() + ": " + count(e.variants.size(), "variant") + " \u00d7 " +
               count(e.seeds.size(), "seed") + " = " + count(runner.jobs().size(), "run"));
  core::InterruptGuard interrupt;
  for (const auto& group : runner.groups()) {
    std::optional<runs::ExperimentRunner::End> end;
    core::Diagnostics problems;
    const int code = farm.run(group.front()->variant->config, [&](evo::Evaluator& evaluator, int workers) {
      auto ran = runner.run_group(group, evaluator, workers, listener);
      if (!ran) problems = ran.diagnostics();
      else end = *ran;
      return ran ? kExitOk : kExitInvalid;
    });
    if (!problems.empty()) {
      progress.finish();
      err << core::format_all(problems) << "adam: the experiment stopped; the checkpoints in " << runner.dir()
          << " are intact: resume with 'adam experiment --resume " << runner.dir() << "'\n";
      return kExitInvalid;
    }
    if (code != kExitOk) return code;
    if (end == runs::ExperimentRunner::End::interrupted) {
      progress.finish();
      err << "adam: " << core::interrupt_name(core::InterruptGuard::signal_number())
          << "; every run's checkpoint is saved. Resume with:\n  adam experiment --resume " << runner.dir() << "\n";
      return 128 + core::InterruptGuard::signal_number();
    }
  }
  progress.finish();
  return kExitOk;
}

// "out/x/" as "out/x", so that the runs' folders read well in messages
std::string folder(const std::string& dir) {
  const fs::path clean = fs::path(dir).lexically_normal();
  return (clean.filename().empty() ? clean.parent_path() : clean).string();
}

// the experiment folder: a new one for EXP.toml, or --resume's
core::Result<std::pair<std::string, runs::Experiment>> setup(const ExperimentOptions& o) {
  if (!o.resume.empty()) {
    const std::string dir = folder(o.resume);
    auto e = runs::read_experiment_folder(dir);
    if (!e) return e.diagnostics();
    return std::pair{dir, std::move(e).value()};
  }
  auto e = runs::load_experiment(o.file);
  if (!e) return e.diagnostics();
  const std::string dir = folder(o.out.empty() ? "out/" + e->name : o.out);
  if (auto made = runs::create_experiment_folder(dir, *e); !made) return made.diagnostics();
  return std::pair{dir, std::move(e).value()};
}

}  // namespace

int run_experiment(const ExperimentOptions& options, std::ostream& out, std::ostream& err) {
  auto opened = runs::EvaluationFarm::open(options.mpi, options.workers, options.evaluator, err);
  if (!opened) return fail(err, opened.diagnostics());
  runs::EvaluationFarm& farm = **opened;
  if (farm.serves()) return farm.serve(err);
  auto made = setup(options);
  if (!made) {
    farm.abandon();
    return fail(err, made.diagnostics());
  }
  const std::string dir = made->first;
  runs::ExperimentRunner runner(dir, std::move(made->second));
  if (const int code = run_all(runner, farm, options, err); code != kExitOk) return code;
  farm.done();  // the other ranks are not needed for the reports

  // each run's report (the summary's gallery links to them), then the summary. A run's
  // report leaves out the timelapse and the hall of fame's dossiers and race: they would
  // cost more than the evolution of a small run; `adam report RUN` makes the whole one.
  if (!options.no_report)
    for (const auto& job : runner.jobs()) {
      std::error_code ec;
      if (fs::exists(job.dir + "/" + runs::kReportDir + "/index.html", ec)) continue;
      if (const int code = run_report({job.dir, true, 0}, out, err); code != kExitOk) return code;
    }
  if (const int code = run_summary({{dir}, dir + "/" + runs::kSummaryDir}, out, err); code != kExitOk) return code;
  out << "experiment folder: " << dir << "\n";
  return kExitOk;
}

}  // namespace adam::app
