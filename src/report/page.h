#pragma once
// The report page: everything the report says about a run, as plain data, and the
// function that fills the page template with it. Paths are relative to the report's
// folder; the caller writes the files they name. Every string is HTML-escaped by the
// template engine, so names and texts from users show as text.
//
//   report::ReportData data = ...;                       // app gathers it from the run folder
//   auto html = report::render_page(template_text, data);

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "evo/individual.h"
#include "robot/stats.h"
#include "sim/episode.h"
#include "sim/settings.h"

namespace adam::report {

/// What run.json and config.toml record of the run.
struct RunFacts {
  std::string name;                  ///< the config's name ("demo")
  std::uint64_t seed = 0;
  std::string config_text;           ///< config.toml as run
  std::string version;               ///< of adam that made the run
  std::string machine;               ///< "host: 2 CPUs, Linux 6.1 x86_64"
  std::string started;               ///< ISO 8601 UTC
  std::string ended;                 ///< empty while the run is not finished
  double wall_seconds = 0.0;
  std::int64_t evaluations = 0;
  double evaluations_per_second = 0.0;
  int invalid_children = 0;
  int failed_evaluations = 0;
  int verify_top = 0;                ///< of the config: how many best the run kept verified
  int verified_robots = 0;           ///< that also ran the reference conditions
  int fragile_robots = 0;            ///< of those, failed as fragile (evo::is_fragile)
  int iterations = 0;                ///< done
  int iterations_planned = 0;
  int population = 0;
  int workers = 0;
  int sessions = 1;                  ///< 1 + times the run was resumed
};

/// A picture in the report's folder.
struct Picture {
  std::string src;
  int width = 0;   ///< px
  int height = 0;  ///< px
  std::string alt;
};

struct FilmFrame {
  Picture picture;
  double time = 0.0;  ///< s since the start of the episode
};

/// A downloadable file of the report.
struct Link {
  std::string href;
  std::string label;
};

struct BestRobot {
  std::uint64_t id = 0;
  std::string dossier;  ///< its dossier's index.html; empty without one
  int iteration_found = 0;
  double fitness = 0.0;              ///< m, as the run measured it
  std::string movie;                 ///< e.g. "best.mp4"
  std::string movie_type;            ///< MIME type, "video/mp4"
  Picture poster;
  std::vector<FilmFrame> filmstrip;
  Picture path_plot;                 ///< the top-down path (SVG)
  std::string script_text;
  std::string script_file;
  robot::Stats stats;
  sim::EpisodeResult episode;        ///< the re-simulation the movie shows
};

struct BaselineCard {
  std::string name;
  double distance = 0.0;             ///< m, under the run's settings
  std::string failure;               ///< why its evaluation failed; empty when it did not
  int modules = 0;
  Picture still;
  std::string script_file;
};

struct FameCard {
  int rank = 0;                      ///< 1 is the best
  std::uint64_t id = 0;
  double fitness = 0.0;              ///< m
  int born = 0;                      ///< iteration
  std::string made_by;               ///< the operator's name
  int modules = 0;
  Picture still;
  std::string script_file;
  // sim::verify at the end of the run (run.json); verdict empty for a run without it
  std::string verdict;          ///< "robust" or "fragile"
  double worst_ratio = 0.0;     ///< in [0, 1]
  std::string worst_condition;
  std::string dossier;          ///< its dossier's index.html
};

struct FailureRow {
  int iteration = 0;
  std::uint64_t id = 0;
  std::string reason;
};

struct ReportData {
  RunFacts run;
  sim::Settings settings;
  Picture fitness_plot;
  Picture modules_plot;
  Picture diversity_plot;
  BestRobot best;
  std::vector<BaselineCard> baselines;
  std::vector<FameCard> hall_of_fame;
  std::string race;                  ///< the hall of fame's race movie; empty without one
  std::string timelapse;             ///< the new bests one after the other; empty without one
  std::vector<evo::Record> lineage;  ///< newest first (mother_line)
  Picture lineage_plot;
  std::vector<FailureRow> failures;  ///< the first few
  int failures_total = 0;
  std::vector<Link> downloads;
  std::string stylesheet;            ///< href of the stylesheet
  std::string generated;             ///< when the report was made, ISO 8601 UTC
  std::string generator;             ///< "adam 0.1.0"
};

/// The sentence that says what the robots were evolved to do, under `settings`.
std::string task_text(const sim::Settings& settings);

/// The page: `page_template` (Mustache) filled with `data`; a diagnostic when the
/// template does not parse or render.
core::Result<std::string> render_page(std::string_view page_template, const ReportData& data);

}  // namespace adam::report
