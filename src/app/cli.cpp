#include <CLI/CLI.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "app/cli_options.h"
#include "app/commands.h"
#include "core/text.h"
#include "core/version.h"

namespace adam::app {

namespace {

// "unknown command 'chek'; did you mean 'check'?" for a first word that names no command
std::string unknown_command(const CLI::App& app, int argc, const char* const* argv) {
  if (argc < 2 || argv[1][0] == '-' || argv[1][0] == '\0') return {};
  const std::string word = argv[1];
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == word) return {};
    names.push_back(sub->get_name());
  }
  const std::string nearest = core::nearest_word(word, names);
  return "adam: unknown command '" + word + "'" + (nearest.empty() ? "" : "; did you mean '" + nearest + "'?") +
         "\n(adam --help lists the commands)\n";
}

}  // namespace

int fail(std::ostream& err, const core::Diagnostics& problems, int code) {
  err << core::format_all(problems);
  return code;
}

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err, EvaluatorFactory evaluator) {
  CLI::App app{"Adam: co-evolve the body and brain of modular hinge robots, simulate them, and show the results."};
  app.name("adam");
  app.set_version_flag("--version", std::string("adam ") + core::version());
  app.require_subcommand(1);
  app.footer(
      "Run 'adam COMMAND --help' for the options of one command.\n"
      "Exit codes: 0 ok, 1 invalid input or a failed run, 2 bad usage, 130 interrupted (Ctrl-C), 143 stopped by "
      "SIGTERM.");

  CheckOptions check;
  auto* check_cmd = app.add_subcommand("check", "Parse and validate robot scripts; print a summary of each robot");
  check_cmd->add_option("files", check.files, "Robot scripts (.adam; - for standard input)")
      ->required()
      ->check(path_validator());
  check_cmd->add_flag("--modules", check.modules,
                      "Also list every module: index, path, kind, parent and attachment (faces, orient)");

  FmtOptions fmt;
  auto* fmt_cmd = app.add_subcommand("fmt", "Print a robot script in canonical form");
  fmt_cmd->add_option("file", fmt.file, "Robot script (.adam; - for standard input)")
      ->required()
      ->check(path_validator());
  auto* in_place = fmt_cmd->add_flag("-i,--in-place", fmt.in_place, "Rewrite the file instead of printing it");
  fmt_cmd->add_flag("--check", fmt.check, "Only check: exit 1 if the file is not in canonical form")->excludes(in_place);

  SimulateOptions simulate;
  auto* sim_cmd = app.add_subcommand("simulate", "Simulate a robot; print the distance it travels, record a movie");
  add_simulate_options(*sim_cmd, simulate);
  sim_cmd->add_flag("--labels", simulate.labels, "Write each module's path next to it in the movie")
      ->needs(sim_cmd->get_option("--video"));

  VerifyOptions verify;
  auto* verify_cmd = app.add_subcommand(
      "verify", "Simulate a robot again under reference physics; print each distance's ratio and robust or fragile");
  verify_cmd->add_option("robot", verify.robot, "Robot script (.adam; - for standard input)")
      ->required()
      ->check(path_validator());
  verify_cmd->add_option("--config", verify.config, "Config file (TOML) whose [simulation] section sets the physics")
      ->check(path_validator());
  verify_cmd->add_flag("--json", verify.json, "Print the verification as one JSON object");
  verify_cmd->footer(
      "Conditions: ODE's exact solver (robots of at most 12 bodies), a quarter of the step, solver seeds 1-3, "
      "friction x0.9 and x1.1, a heading of 45 deg. A condition agrees when its distance is within a factor 0.75 "
      "of the nominal one either way, or within 2 cm of it; the robot is robust when all agree, else fragile. "
      "Exit 0 either way, 1 for bad input.");

  EvolveOptions evolve;
  evolve.evaluator = std::move(evaluator);
  auto* evo_cmd = app.add_subcommand("evolve", "Co-evolve robots' bodies and controllers; write a run folder");
  evo_cmd->add_option("config", evolve.config, "Config file (TOML): seed, [evolution], [simulation]; defaults if none")
      ->check(path_validator());
  evo_cmd->add_option("--out", evolve.out, "Run folder (default out/<config name>-<seed>); must be empty or new")
      ->check(path_validator());
  auto* resume = evo_cmd->add_option("--resume", evolve.resume, "Continue the run in this folder from its checkpoint")
                     ->check(path_validator());
  evo_cmd->add_option("--workers", evolve.workers, "Evaluation processes (default: the config's; 0 = one per core)")
      ->check(CLI::Range(0, 256));
  evo_cmd->add_flag("-q,--quiet", evolve.quiet, "No progress output");
  evo_cmd->add_flag("--no-report", evolve.no_report, "Do not write the report at the end (adam report RUN_DIR makes it)");
  evo_cmd->add_flag("--mpi", evolve.mpi,
                    "Evaluate on MPI ranks (rank 0 runs the evolution); automatic under mpirun or srun");
  resume->excludes("config")->excludes("--out");

  ExperimentOptions experiment;
  experiment.evaluator = evolve.evaluator;
  auto* exp_cmd = app.add_subcommand(
      "experiment", "Run every variant and seed of an experiment file into one folder; write the summary");
  exp_cmd->add_option("file", experiment.file, "Experiment file (TOML): name, seeds, base, [[variant]]");
  exp_cmd->add_option("--out", experiment.out, "Experiment folder (default out/<experiment name>); must be empty or new");
  auto* exp_resume =
      exp_cmd->add_option("--resume", experiment.resume, "Finish the experiment in this folder: missing and stopped runs");
  exp_cmd->add_option("--workers", experiment.workers, "Evaluation processes (default: the base config's; 0 = one per core)")
      ->check(CLI::Range(0, 256));
  exp_cmd->add_flag("-q,--quiet", experiment.quiet, "No progress output");
  exp_cmd->add_flag("--no-report", experiment.no_report, "No report per run (the summary draws its own stills)");
  exp_cmd->add_flag("--mpi", experiment.mpi,
                    "Evaluate on MPI ranks (rank 0 runs the experiment); automatic under mpirun or srun");
  exp_resume->excludes("file")->excludes("--out");
  exp_cmd->callback([&] {
    if (experiment.file.empty() && experiment.resume.empty())
      throw CLI::RequiredError("an experiment file, or --resume DIR");
  });

  SummaryOptions summary;
  auto* summary_cmd = app.add_subcommand("summary", "Write the HTML summary of an experiment's runs, or of run folders");
  summary_cmd->add_option("dirs", summary.dirs, "Experiment folders and run folders (runs grouped by variant)")->required();
  summary_cmd->add_option("--out", summary.out,
                          "Folder of the summary (default DIR/summary of the first experiment, else out/summary)");

  RenderOptions render;
  auto* render_cmd = app.add_subcommand("render", "Draw a robot at rest into a PNG picture");
  add_render_options(*render_cmd, render);
  render_cmd->add_flag("--labels", render.labels, "Write each module's path next to it");

  RaceOptions race;
  auto* race_cmd = app.add_subcommand("race", "Simulate robots under the same settings; film them side by side, ranked");
  race_cmd->add_option("robots", race.robots, "Robot scripts (.adam), one lane each")->required()->check(path_validator());
  race_cmd->add_option("--config", race.config, "Config file (TOML) whose [simulation] section sets the physics")
      ->check(path_validator());
  race_cmd->add_option("--seconds", race.seconds, "Length of the timed phase in s (overrides the config)");
  race_cmd->add_option("--video", race.video, "The movie of the race (.mp4 H.264, or .webm)")
      ->required()
      ->check(path_validator());
  race_cmd->add_option("--size", race.size, "Movie size in pixels, both even")->check(image_size_validator(true))
      ->capture_default_str();
  race_cmd->add_option("--fps", race.fps, "Frames per second of the recordings and the movie")
      ->check(CLI::Range(1.0, 240.0))
      ->capture_default_str();
  race_cmd->add_option("--shaders", race.shaders, "Load the shaders from this directory instead of the built-in ones")
      ->check(path_validator());

  InspectOptions inspect;
  auto* inspect_cmd = app.add_subcommand(
      "inspect", "Write the dossier of a robot: movies from three cameras, a 3D replay, footfalls, joints, numbers");
  inspect_cmd->add_option("target", inspect.target, "A robot script (.adam), or a run folder of 'adam evolve'")
      ->required()
      ->check(path_validator());
  inspect_cmd->add_option("--config", inspect.config, "Config file (TOML) whose [simulation] section sets the physics (scripts only)")
      ->check(path_validator());
  inspect_cmd->add_option("--out", inspect.out, "The dossier's folder (default out/<script>-dossier, or RUN/dossiers/<id>)")
      ->check(path_validator());
  auto* inspect_id = inspect_cmd->add_option("--id", inspect.id, "The robot of the run folder with this id");
  inspect_cmd->add_flag("--best", inspect.best, "The best robot of the run folder (the default)")->excludes(inspect_id);

  ReportOptions report;
  auto* report_cmd = app.add_subcommand("report", "Write the HTML report of a run into RUN_DIR/report/");
  report_cmd->add_option("run_dir", report.run_dir, "Run folder of 'adam evolve'")->required()->check(path_validator());
  report_cmd->add_flag("--no-timelapse", report.no_timelapse, "Leave out the movie of the run's new best robots");
  auto* dossiers = report_cmd
                       ->add_option("--dossiers", report.dossiers,
                                    "Make the dossiers of the hall of fame's first N robots and their race (default " +
                                        std::to_string(runs::kDossiersByDefault) + ")")
                       ->check(CLI::Range(0, runs::kHallOfFame));
  report_cmd
      ->add_flag_callback(
          "--no-dossiers", [&report] { report.dossiers = 0; }, "Leave out the hall of fame's dossiers and their race")
      ->excludes(dossiers);

  ExportOptions export_options;
  auto* export_cmd = app.add_subcommand("export", "Write a robot as MJCF (MuJoCo) or URDF for other simulators");
  export_cmd->add_option("robot", export_options.robot, "Robot script (.adam; - for standard input)")
      ->required()
      ->check(path_validator());
  export_cmd->add_option("--config", export_options.config, "Config file (TOML) whose [simulation] section sets the physics")
      ->check(path_validator());
  auto* mjcf = export_cmd->add_option("--mjcf", export_options.mjcf, "Write an MJCF model (MuJoCo) to this file")
                   ->check(path_validator());
  auto* urdf = export_cmd->add_option("--urdf", export_options.urdf, "Write a URDF robot description to this file")
                   ->check(path_validator());
  export_cmd->add_option("-o,--out", export_options.out, "Write to this file in the format of its extension (.xml, .mjcf, .urdf)")
      ->excludes(mjcf)
      ->excludes(urdf)
      ->check(path_validator());

  if (const std::string unknown = unknown_command(app, argc, argv); !unknown.empty()) {
    err << unknown;
    return kExitUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e, out, err);
    return code == 0 ? kExitOk : kExitUsage;
  }
  if (check_cmd->parsed()) return run_check(check, out, err);
  if (fmt_cmd->parsed()) return run_fmt(fmt, out, err);
  if (sim_cmd->parsed()) return run_simulate(simulate, out, err);
  if (verify_cmd->parsed()) return run_verify(verify, out, err);
  if (evo_cmd->parsed()) return run_evolve(evolve, out, err);
  if (exp_cmd->parsed()) return run_experiment(experiment, out, err);
  if (summary_cmd->parsed()) return run_summary(summary, out, err);
  if (render_cmd->parsed()) return run_render(render, out, err);
  if (race_cmd->parsed()) return run_race(race, out, err);
  if (inspect_cmd->parsed()) return run_inspect(inspect, out, err);
  if (report_cmd->parsed()) return run_report(report, out, err);
  if (export_cmd->parsed()) return run_export(export_options, out, err);
  return kExitUsage;
}

}  // namespace adam::app
