#include "report/builder.h"

#include <algorithm>
#include <map>
#include <memory>

#include "core/interrupt.h"
#include "core/machine.h"
#include "core/numbers.h"
#include "core/version.h"
#include "media/film.h"
#include "media/still.h"
#include "report/fame_films.h"
#include "report/format.h"
#include "report/lineage.h"
#include "report/page.h"
#include "report/path_plot.h"
#include "report/run_plots.h"
#include "report/stage.h"
#include "report/templates.h"
#include "report/timelapse_film.h"
#include "robot/stats.h"
#include "runs/baselines.h"
#include "runs/run_files.h"
#include "runs/run_folder.h"
#include "runs/saved_robots.h"
#include "runs/sim_evaluator.h"

namespace adam::report {

namespace {

// what run.json and the state say of the run
RunFacts run_facts(const runs::RunFolder& f) {
  const auto& state = f.run->state();
  const runs::RunClock& clock = f.record.clock;
  RunFacts x;
  x.name = f.record.config_name;
  x.seed = state.seed;
  x.config_text = f.config_text;
  x.version = f.record.version;
  x.machine = format_machine(f.record.machine);
  x.started = clock.started;
  x.ended = clock.ended;
  x.wall_seconds = clock.wall_seconds;
  x.evaluations = state.evaluations;
  x.evaluations_per_second = clock.wall_seconds > 0 ? static_cast<double>(state.evaluations) / clock.wall_seconds : 0.0;
  const evo::LogTotals totals = evo::totals(state.log);
  x.invalid_children = totals.invalid;
  x.failed_evaluations = totals.failed;
  x.verify_top = state.config.verify_top;
  x.verified_robots = totals.verified;
  x.fragile_robots = evo::count_fragile(state.failures);
  x.iterations = state.iteration;
  x.iterations_planned = state.config.iterations;
  x.population = state.config.population;
  x.workers = clock.workers;
  x.sessions = clock.sessions;
  return x;
}

// the race: more lanes would make each robot too small to see
inline constexpr std::size_t kRaced = 5;
inline constexpr std::size_t kFailuresShown = 20;

using Done = core::Result<bool>;

// fills a ReportData section by section, writing each file into the staged folder
class ReportBuilder {
 public:
  ReportBuilder(const runs::RunFolder& folder, const ReportStage& stage, const ReportOptions& options)
      : m_f(folder), m_run(*folder.run), m_stage(stage), m_options(options), m_geometry(folder.config.evolution.geometry),
        m_seconds(folder.config.simulation.seconds) {
    m_data.run = run_facts(folder);
    m_data.settings = folder.config.simulation;
    m_data.stylesheet = "style.css";
    m_data.generated = core::utc_now();
    m_data.generator = std::string("adam ") + core::version();
  }

  // the best robot: a new episode, its movie and filmstrip, path, script and stats
  Done best() {
    const evo::Individual& best = m_run.best();
    BestRobot& b = m_data.best;
    b.id = best.id;
    b.fitness = best.fitness;
    b.iteration_found = best.born;
    b.dossier = dossier_of(best.id);
    for (const auto& found : m_run.bests())
      if (found.id == best.id) b.iteration_found = found.iteration;
    auto film = media::film_robot(best.robot, m_f.config.simulation, m_stage.folder());
    if (!film) return film.diagnostics();
    b.movie = film->movie;
    b.movie_type = film->movie_type;
    for (const media::Still& s : film->filmstrip)
      b.filmstrip.push_back({{s.path, media::kMovieWidth, media::kMovieHeight,
                              "the best robot at " + core::format_fixed(s.time, 2) + " s"},
                             s.time});
    b.poster = b.filmstrip[b.filmstrip.size() / 2].picture;
    b.episode = film->episode;
    m_movie_seconds = static_cast<double>(film->trajectory.frames.size()) / film->trajectory.fps;
    m_notes.insert(m_notes.end(), film->notes.begin(), film->notes.end());
    // the run scored the robot by the least distance of its robust evaluation's episodes,
    // of which the movie is the first (the nominal one), and of the reference conditions
    // when it would rank among verify_top: scored again the same way, it must get the
    // same fitness
    const evo::Evaluation own = runs::sim_evaluator(m_f.config.simulation, m_run.config().robust_evaluations)(best.robot);
    double again = own.fitness;
    if (again != best.fitness && m_run.config().verify_top > 0)
      again = evo::least_of(own, evo::evaluate_parts(runs::reference_evaluator(m_f.config.simulation), best.robot)).fitness;
    if (again != best.fitness)
      m_notes.push_back({core::Severity::warning, m_f.dir, 0, 0,
                         "robot " + std::to_string(best.id) + " scored again: " + core::format_double(again) +
                             " m; the run measured " + core::format_double(best.fitness) + " m"});
    if (auto p = plot("path", com_path_plot(film->trajectory), "Top-down path of the best robot's centre of mass",
                      b.path_plot);
        !p)
      return p;
    b.script_file = "robots/best_" + std::to_string(best.id) + ".adam";
    b.script_text = runs::robot_script(best.robot, "best_" + std::to_string(best.id),
                                 {runs::fitness_line(best.fitness, m_seconds),
                                  "id " + std::to_string(best.id) + ", born in iteration " + std::to_string(best.born) +
                                      " by " + std::string(evo::operator_name(best.op)),
                                  "seed " + std::to_string(m_run.state().seed)});
    b.stats = robot::compute_stats(best.robot, robot::assemble(best.robot, m_geometry), m_geometry);
    return m_stage.write(b.script_file, b.script_text);
  }

  // the hand-made robots with the distances the run measured, and the run's five best
  Done robots() {
    auto camera = media::StillCamera::create();
    if (!camera) return camera.diagnostics();
    auto baselines = runs::load_baselines(m_geometry);
    if (!baselines) return baselines.diagnostics();
    for (const auto& base : *baselines) {
      BaselineCard card;
      card.name = base.name;
      card.modules = static_cast<int>(base.robot.modules.size());
      for (const auto& measured : m_f.record.baselines)
        if (measured.name == base.name) {
          card.distance = measured.fitness;
          card.failure = measured.failure;
        }
      if (auto s = still(*camera, base.name, base.robot, "the " + base.name + " baseline at rest", card.still); !s)
        return s;
      card.script_file = "robots/" + base.name + ".adam";
      if (auto w = m_stage.write(card.script_file, base.script); !w) return w;
      m_data.baselines.push_back(card);
    }

    int r = 0;
    for (const evo::Individual* member : m_run.top(runs::kHallOfFame)) {
      const evo::Individual& ind = *member;
      FameCard card;
      card.rank = r + 1;
      card.id = ind.id;
      card.fitness = ind.fitness;
      card.born = ind.born;
      card.made_by = std::string(evo::operator_name(ind.op));
      card.modules = static_cast<int>(ind.robot.modules.size());
      card.dossier = dossier_of(ind.id);
      for (const auto& v : m_f.record.hall_of_fame)
        if (v.rank == r + 1 && v.id == ind.id) {
          card.verdict = v.robust ? "robust" : "fragile";
          card.worst_ratio = v.worst_ratio;
          card.worst_condition = v.worst_condition;
        }
      const std::string rank = std::to_string(r + 1);
      if (auto s = still(*camera, "fame_" + rank, ind.robot, "robot " + std::to_string(ind.id) + " at rest", card.still);
          !s)
        return s;
      card.script_file = "robots/fame_" + rank + "_id" + runs::zero_padded(ind.id, 6) + ".adam";
      const std::string text = runs::fame_script(ind, r + 1, m_seconds);
      if (auto w = m_stage.write(card.script_file, text); !w) return w;
      m_data.hall_of_fame.push_back(card);
      ++r;
    }
    return true;
  }

  // a dossier for each of the hall of fame's first robots, and their race, unless asked
  // not to; the first step, since the dossiers' worker processes must be forked
  // before this process draws anything. They go on beside the next steps until
  // fame_done().
  Done films() {
    if (m_options.dossiers <= 0) return true;
    const auto fame = m_run.top(m_options.dossiers);
    auto filming = FameFilming::start(m_f, fame, m_stage);
    if (!filming) return filming.diagnostics();
    m_filming = std::move(filming).value();
    for (std::size_t i = 0; i < fame.size(); ++i) m_dossiers[fame[i]->id] = m_filming->dossiers()[i];
    auto race = m_filming->race(kRaced, m_notes);
    if (!race) return race.diagnostics();
    m_data.race = *race;
    if (!race->empty()) m_data.downloads.push_back({*race, *race});
    return true;
  }

  Done fame_done() {
    if (!m_filming) return true;
    auto workers = m_filming->finish(m_notes);
    if (!workers) return workers.diagnostics();
    m_dossier_workers = *workers;
    return true;
  }

  // the new bests one after the other, unless asked not to
  Done timelapse() {
    if (!m_options.timelapse || m_run.bests().empty()) return true;
    auto movie = film_timelapse(m_f, m_stage);
    if (!movie) return movie.diagnostics();
    m_data.timelapse = *movie;
    m_data.downloads.push_back({*movie, *movie});
    return true;
  }

  // the run's progress and the lineage of the best
  Done progress() {
    const auto& log = m_run.log();
    std::vector<BaselineLine> lines;
    for (const auto& b : m_data.baselines) lines.push_back({b.name, b.distance});
    m_data.lineage = mother_line(m_run.ancestry(m_data.best.id), m_data.best.id);
    for (auto done :
         {plot("fitness", fitness_plot(log, lines), "Fitness per iteration", m_data.fitness_plot),
          plot("modules", modules_plot(log), "Mean modules per robot", m_data.modules_plot),
          plot("diversity", diversity_plot(log, m_run.config().population), "Distinct bodies",
               m_data.diversity_plot),
          plot("lineage", lineage_plot(m_data.lineage), "Fitness along the lineage", m_data.lineage_plot)})
      if (!done) return done;
    return true;
  }

  // the run's own files, for download, and the first failures
  Done files() {
    const auto& failures = m_run.failures();
    m_data.failures_total = static_cast<int>(failures.size());
    for (std::size_t i = 0; i < failures.size() && i < kFailuresShown; ++i)
      m_data.failures.push_back({failures[i].iteration, failures[i].id, failures[i].reason});
    const std::vector<std::pair<std::string, std::string>> files = {
        {std::string("data/") + runs::kConfigFile, m_f.config_text},
        {std::string("data/") + runs::kRecordFile, m_f.record_text},
        {std::string("data/") + runs::kLogFile, runs::log_csv(m_run.log())},
        {std::string("data/") + runs::kFailuresFile, runs::failures_csv(failures)}};
    for (const auto& [name, text] : files) {
      if (auto w = m_stage.write(name, text); !w) return w;
      m_data.downloads.push_back({name, name.substr(name.find('/') + 1)});
    }
    m_data.downloads.push_back({m_data.best.movie, m_data.best.movie});
    return true;
  }

  // the page and its stylesheet
  Done page() {
    auto html = render_page(template_text("report.html"), m_data);
    if (!html) return html.diagnostics();
    if (auto w = m_stage.write("style.css", std::string(template_text("style.css"))); !w) return w;
    return m_stage.write("index.html", *html);
  }

  double movie_seconds() const { return m_movie_seconds; }
  const core::Diagnostics& notes() const { return m_notes; }
  int made_dossiers() const { return static_cast<int>(m_dossiers.size()); }
  int dossier_workers() const { return m_dossier_workers; }

 private:
  Done plot(const std::string& name, const Plot& p, const std::string& alt, Picture& into) {
    into = {"plots/" + name + ".svg", p.width, p.height, alt};
    return m_stage.write(into.src, p.svg);
  }

  Done still(media::StillCamera& camera, const std::string& name, const robot::Robot& robot, const std::string& alt,
             Picture& into) {
    auto png = camera.png(robot, m_geometry);
    if (!png) return png.diagnostics();
    into = {"stills/" + name + ".png", media::kStillWidth, media::kStillHeight, alt};
    return m_stage.write(into.src, *png);
  }

  // the robot's dossier, empty when it has none
  std::string dossier_of(std::uint64_t id) const {
    const auto found = m_dossiers.find(id);
    return found == m_dossiers.end() ? std::string() : found->second;
  }

  const runs::RunFolder& m_f;
  const evo::Evolution& m_run;
  const ReportStage& m_stage;
  const ReportOptions m_options;
  const robot::Geometry m_geometry;
  const double m_seconds;  // s, the timed phase that fitness measures
  ReportData m_data;
  std::map<std::uint64_t, std::string> m_dossiers;  // robot id -> its dossier, relative to the report
  std::unique_ptr<FameFilming> m_filming;           // the dossiers in the making
  double m_movie_seconds = 0.0;
  int m_dossier_workers = 0;
  core::Diagnostics m_notes;
};

}  // namespace

core::Result<MadeReport> make_report(const std::string& dir, const ReportOptions& options) {
  auto folder = runs::read_run_folder(dir, runs::Need::population);
  if (!folder) return folder.diagnostics();
  auto stage = ReportStage::open(dir);
  if (!stage) return stage.diagnostics();
  ReportBuilder builder(*folder, *stage, options);
  for (Done (ReportBuilder::*step)() :
       {&ReportBuilder::films, &ReportBuilder::best, &ReportBuilder::robots, &ReportBuilder::timelapse,
        &ReportBuilder::fame_done, &ReportBuilder::progress, &ReportBuilder::files, &ReportBuilder::page})
  {
    if (core::interrupted()) return core::error_at(dir, 0, 0, "interrupted: the unfinished report was removed");
    if (auto done = (builder.*step)(); !done) return done.diagnostics();
  }
  auto index = stage->commit();
  if (!index) return index.diagnostics();
  return MadeReport{*index, builder.movie_seconds(), builder.notes(), builder.made_dossiers(), builder.dossier_workers()};
}

}  // namespace adam::report
