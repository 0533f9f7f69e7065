#pragma once
// The `adam` subcommands. Each returns the process exit code: 0 ok, 1 invalid input
// (bad file, bad robot, failed run), 2 bad usage (handled by the CLI layer).

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "runs/evaluation_farm.h"
#include "runs/run_files.h"

namespace adam::app {

enum ExitCode { kExitOk = 0, kExitInvalid = 1, kExitUsage = 2 };

/// Writes `problems` to `err` and returns `code`: how a command stops on bad input.
int fail(std::ostream& err, const core::Diagnostics& problems, int code = kExitInvalid);

struct CheckOptions {
  std::vector<std::string> files;
  bool modules = false;  ///< also list every module: index, path, kind, parent, attachment
};
int run_check(const CheckOptions& options, std::ostream& out, std::ostream& err);

struct FmtOptions {
  std::string file;
  bool in_place = false;  ///< rewrite the file instead of printing it
  bool check = false;     ///< only report whether the file is canonical
};
int run_fmt(const FmtOptions& options, std::ostream& out, std::ostream& err);

struct SimulateOptions {
  std::string robot;
  std::string config;             ///< TOML file with a [simulation] section; empty = defaults
  std::optional<double> seconds;  ///< overrides simulation.seconds
  bool json = false;
  std::string trajectory;         ///< CSV output path; empty = none
  double fps = 30.0;              ///< frames per second of recordings and movies
  std::string video;              ///< movie output (.mp4, or .webm); empty = none
  std::string size = "640x480";   ///< movie size, WxH, both even
  std::string camera = "chase";   ///< chase, side, top or fixed
  std::string frames;             ///< folder for PNG stills of the movie; empty = none
  double frame_every = 1.0;       ///< s between stills
  std::string shaders;            ///< shader directory; empty: the built-in shaders
  bool labels = false;            ///< write each module's path next to it in the movie
};
int run_simulate(const SimulateOptions& options, std::ostream& out, std::ostream& err);

struct VerifyOptions {
  std::string robot;
  std::string config;  ///< TOML file with a [simulation] section; empty = defaults
  bool json = false;
};
/// Exit 0 whether the robot is robust or fragile; 1 only for bad input.
int run_verify(const VerifyOptions& options, std::ostream& out, std::ostream& err);

/// How robots are scored (runs/evaluation_farm.h); empty: by simulation.
using EvaluatorFactory = runs::EvaluatorFactory;

struct EvolveOptions {
  std::string config;           ///< TOML config; empty = defaults
  std::string out;              ///< run folder; empty = out/<config name>-<seed>
  std::string resume;           ///< folder of a run to continue
  std::optional<int> workers;   ///< overrides evolution.workers
  bool quiet = false;
  bool mpi = false;             ///< spread over MPI ranks even if no MPI launcher is seen
  bool no_report = false;       ///< skip the report at the end (adam report makes it later)
  EvaluatorFactory evaluator;   ///< how robots are scored; empty: by simulation
};
int run_evolve(const EvolveOptions& options, std::ostream& out, std::ostream& err);

struct ExperimentOptions {
  std::string file;             ///< the experiment file (TOML)
  std::string out;              ///< experiment folder; empty = out/<experiment name>
  std::string resume;           ///< folder of an experiment to finish
  std::optional<int> workers;   ///< overrides the base config's evolution.workers
  bool quiet = false;
  bool mpi = false;             ///< spread over MPI ranks even if no MPI launcher is seen
  bool no_report = false;       ///< no run reports (the summary draws its own stills)
  EvaluatorFactory evaluator;   ///< how robots are scored; empty: by simulation
};
/// Runs every variant and seed of an experiment into its folder, then writes the summary.
int run_experiment(const ExperimentOptions& options, std::ostream& out, std::ostream& err);

struct SummaryOptions {
  std::vector<std::string> dirs;  ///< experiment folders and run folders
  std::string out;                ///< the summary's folder; empty: DIR/summary of the first experiment, else out/summary
};
/// Writes the HTML summary of the runs, with summary.csv and curves.csv.
int run_summary(const SummaryOptions& options, std::ostream& out, std::ostream& err);

struct RenderOptions {
  std::string file;
  std::string png;               ///< output picture
  std::string size = "640x480";  ///< WxH
  std::string camera = "chase";  ///< chase, side, top or fixed
  std::string shaders;           ///< shader directory; empty: the built-in shaders
  bool labels = false;           ///< write each module's path next to it
};
int run_render(const RenderOptions& options, std::ostream& out, std::ostream& err);

struct InspectOptions {
  std::string target;                ///< a robot script, or a run folder
  std::string config;                ///< TOML file with a [simulation] section (scripts only); empty = defaults
  std::string out;                   ///< the dossier's folder; empty: out/<script>-dossier or RUN/dossiers/<id>
  std::optional<std::uint64_t> id;   ///< the robot of a run folder; empty: its best
  bool best = false;                 ///< the best of a run folder (the default, said aloud)
};
int run_inspect(const InspectOptions& options, std::ostream& out, std::ostream& err);

struct RaceOptions {
  std::vector<std::string> robots;  ///< robot scripts, one lane each
  std::string config;               ///< TOML file with a [simulation] section; empty = defaults
  std::optional<double> seconds;    ///< overrides simulation.seconds
  std::string video;                ///< the movie (.mp4, or .webm)
  std::string size = "640x480";     ///< movie size, WxH, both even
  double fps = 30.0;                ///< frames per second of the recordings and the movie
  std::string shaders;              ///< shader directory; empty: the built-in shaders
};
/// Simulates each robot under the same settings and films them side by side, ranked.
int run_race(const RaceOptions& options, std::ostream& out, std::ostream& err);

struct ReportOptions {
  std::string run_dir;        ///< a run folder of `adam evolve`
  bool no_timelapse = false;  ///< leave out the movie of the new bests (timelapse.mp4)
  int dossiers = runs::kDossiersByDefault;  ///< the hall of fame's first robots with a dossier; 0: no race
};
/// Writes RUN_DIR/report/index.html and its files, holding the run folder's lock.
int run_report(const ReportOptions& options, std::ostream& out, std::ostream& err);
/// The same without the lock, for `adam evolve`, which holds it, at the end of a run.
/// `timelapse` and `dossiers` as in report::ReportOptions.
int write_report(const std::string& dir, std::ostream& out, std::ostream& err, bool timelapse = true,
                 int dossiers = runs::kDossiersByDefault);

struct ExportOptions {
  std::string robot;
  std::string config;  ///< TOML file with a [simulation] section; empty = defaults
  std::string mjcf;    ///< MJCF output (MuJoCo); empty = none
  std::string urdf;    ///< URDF output; empty = none
  std::string out;     ///< output whose extension names the format (.xml or .mjcf, .urdf); empty = none
};
/// Writes the robot as MJCF and/or URDF, each file replaced atomically.
int run_export(const ExportOptions& options, std::ostream& out, std::ostream& err);

/// Parses argv and runs the chosen command; `evaluator` is handed to `adam evolve` and
/// `adam experiment`.
int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
            EvaluatorFactory evaluator = {});

}  // namespace adam::app
