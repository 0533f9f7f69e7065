// adam report RUN_DIR: the HTML report of a run, rebuilt from the run folder alone.

#include <chrono>
#include <ostream>

#include "app/baselines.h"
#include "app/commands.h"
#include "app/report_files.h"
#include "app/report_media.h"
#include "app/report_templates.h"
#include "core/numbers.h"
#include "report/lineage.h"
#include "report/page.h"
#include "report/run_plots.h"

namespace adam::app {

namespace {

inline constexpr int kFameShown = 5;
inline constexpr std::size_t kFailuresShown = 20;

using Done = core::Result<bool>;

// fills a ReportData section by section, writing each file into the staged folder
class ReportBuilder {
 public:
  ReportBuilder(const RunFolder& folder, const ReportStage& stage)
      : m_f(folder), m_run(folder.run), m_stage(stage), m_geometry(folder.config.evolution.geometry),
        m_seconds(folder.config.simulation.seconds) {
    m_data.run = folder.facts;
    m_data.settings = folder.config.simulation;
    m_data.stylesheet = "style.css";
    m_data.generated = utc_now();
    m_data.generator = std::string("adam ") + ADAM_VERSION;
  }

  // the best robot: a new episode, its movie and filmstrip, path, script and stats
  Done best() {
    const evo::Individual& best = m_run.best();
    report::BestRobot& b = m_data.best;
    b.id = best.id;
    b.fitness = best.fitness;
    b.iteration_found = best.born;
    for (const auto& found : m_run.bests())
      if (found.id == best.id) b.iteration_found = found.iteration;
    auto film = film_robot(best.robot, m_f.config.simulation, m_stage.folder());
    if (!film) return film.diagnostics();
    b.movie = film->movie;
    b.movie_type = film->movie_type;
    b.poster = film->poster;
    b.filmstrip = film->filmstrip;
    b.episode = film->episode;
    m_movie_seconds = static_cast<double>(film->trajectory.frames.size()) / film->trajectory.fps;
    m_notes = film->notes;
    if (film->episode.fitness != best.fitness)
      m_notes.push_back({core::Severity::warning, m_f.dir, 0, 0,
                         "the new simulation of robot " + std::to_string(best.id) + " covered " +
                             core::format_double(film->episode.fitness) + " m, the run measured " +
                             core::format_double(best.fitness) + " m"});
    if (auto p = plot("path", report::com_path_plot(film->trajectory), "Top-down path of the best robot's centre of mass",
                      b.path_plot);
        !p)
      return p;
    b.script_file = "robots/best_" + std::to_string(best.id) + ".adam";
    b.script_text = robot_script(best.robot, "best_" + std::to_string(best.id),
                                 {fitness_line(best.fitness, m_seconds),
                                  "id " + std::to_string(best.id) + ", born in iteration " + std::to_string(best.born) +
                                      " by " + std::string(evo::operator_name(best.op)),
                                  "seed " + std::to_string(m_run.state().seed)});
    b.stats = robot::compute_stats(best.robot, robot::assemble(best.robot, m_geometry), m_geometry);
    return m_stage.write(b.script_file, b.script_text);
  }

  // the hand-made robots with the distances the run measured, and the run's five best
  Done robots() {
    auto camera = StillCamera::create();
    if (!camera) return camera.diagnostics();
    auto baselines = load_baselines(m_geometry);
    if (!baselines) return baselines.diagnostics();
    for (const auto& base : *baselines) {
      report::BaselineCard card;
      card.name = base.name;
      card.modules = static_cast<int>(base.robot.modules.size());
      for (const auto& measured : m_f.baselines)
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

    const auto ranking = m_run.ranking();
    const int shown = std::min<int>(kFameShown, static_cast<int>(ranking.order.size()));
    for (int r = 0; r < shown; ++r) {
      const auto& ind = m_run.population()[static_cast<std::size_t>(ranking.order[static_cast<std::size_t>(r)])];
      report::FameCard card;
      card.rank = r + 1;
      card.id = ind.id;
      card.fitness = ind.fitness;
      card.born = ind.born;
      card.made_by = std::string(evo::operator_name(ind.op));
      card.modules = static_cast<int>(ind.robot.modules.size());
      const std::string rank = std::to_string(r + 1);
      if (auto s = still(*camera, "fame_" + rank, ind.robot, "robot " + std::to_string(ind.id) + " at rest", card.still);
          !s)
        return s;
      card.script_file = "robots/fame_" + rank + "_id" + zero_padded(ind.id, 6) + ".adam";
      const std::string text = fame_script(ind, r + 1, m_seconds);
      if (auto w = m_stage.write(card.script_file, text); !w) return w;
      m_data.hall_of_fame.push_back(card);
    }
    return true;
  }

  // the run's progress and the lineage of the best
  Done progress() {
    const auto& log = m_run.log();
    std::vector<report::BaselineLine> lines;
    for (const auto& b : m_data.baselines) lines.push_back({b.name, b.distance});
    m_data.lineage = report::mother_line(m_run.ancestry(m_data.best.id), m_data.best.id);
    for (auto done :
         {plot("fitness", report::fitness_plot(log, lines), "Fitness per iteration", m_data.fitness_plot),
          plot("modules", report::modules_plot(log), "Mean modules per robot", m_data.modules_plot),
          plot("diversity", report::diversity_plot(log, m_run.config().population), "Distinct bodies",
               m_data.diversity_plot),
          plot("lineage", report::lineage_plot(m_data.lineage), "Fitness along the lineage", m_data.lineage_plot)})
      if (!done) return done;
    return true;
  }

  // the run's own files, for download, and the first failures
  Done files() {
    const auto& failures = m_run.failures();
    m_data.failures_total = static_cast<int>(failures.size());
    for (std::size_t i = 0; i < failures.size() && i < kFailuresShown; ++i)
      m_data.failures.push_back({failures[i].iteration, failures[i].id, failures[i].reason});
    const std::vector<std::pair<std::string, std::string>> files = {{"data/config.toml", m_f.config_text},
                                                                    {"data/run.json", m_f.run_json},
                                                                    {"data/log.csv", log_csv(m_run.log())},
                                                                    {"data/failures.csv", failures_csv(failures)}};
    for (const auto& [name, text] : files) {
      if (auto w = m_stage.write(name, text); !w) return w;
      m_data.downloads.push_back({name, name.substr(name.find('/') + 1)});
    }
    m_data.downloads.push_back({m_data.best.movie, m_data.best.movie});
    return true;
  }

  // the page and its stylesheet
  Done page() {
    auto html = report::render_page(template_text("report.html"), m_data);
    if (!html) return html.diagnostics();
    if (auto w = m_stage.write("style.css", std::string(template_text("style.css"))); !w) return w;
    return m_stage.write("index.html", *html);
  }

  double movie_seconds() const { return m_movie_seconds; }
  const core::Diagnostics& notes() const { return m_notes; }

 private:
  Done plot(const std::string& name, const report::Plot& p, const std::string& alt, report::Picture& into) {
    into = {"plots/" + name + ".svg", p.width, p.height, alt};
    return m_stage.write(into.src, p.svg);
  }

  Done still(StillCamera& camera, const std::string& name, const robot::Robot& robot, const std::string& alt,
             report::Picture& into) {
    auto png = camera.png(robot, m_geometry);
    if (!png) return png.diagnostics();
    into = {"stills/" + name + ".png", kStillWidth, kStillHeight, alt};
    return m_stage.write(into.src, *png);
  }

  const RunFolder& m_f;
  const evo::Evolution& m_run;
  const ReportStage& m_stage;
  const robot::Geometry m_geometry;
  const double m_seconds;  // s, the timed phase that fitness measures
  report::ReportData m_data;
  double m_movie_seconds = 0.0;
  core::Diagnostics m_notes;
};

struct Made {
  std::string index;  ///< path of index.html
  double movie_seconds = 0.0;
  core::Diagnostics notes;
};

// the whole report into a staged folder, then in place of the old one
core::Result<Made> make_report(const std::string& dir) {
  auto folder = read_run_folder(dir);
  if (!folder) return folder.diagnostics();
  auto stage = ReportStage::open(dir);
  if (!stage) return stage.diagnostics();
  ReportBuilder builder(*folder, *stage);
  for (Done (ReportBuilder::*step)() :
       {&ReportBuilder::best, &ReportBuilder::robots, &ReportBuilder::progress, &ReportBuilder::files,
        &ReportBuilder::page})
    if (auto done = (builder.*step)(); !done) return done.diagnostics();
  auto index = stage->commit();
  if (!index) return index.diagnostics();
  return Made{*index, builder.movie_seconds(), builder.notes()};
}

}  // namespace

int run_report(const ReportOptions& options, std::ostream& out, std::ostream& err) {
  const auto start = std::chrono::steady_clock::now();
  const auto made = make_report(options.run_dir);
  if (!made) {
    err << core::format_all(made.diagnostics()) << "adam: no report was written; the run folder " << options.run_dir
        << " is as it was (try again with: adam report " << options.run_dir << ")\n";
    return kExitInvalid;
  }
  err << core::format_all(made->notes);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out << "report: " << made->index << " (" << core::format_fixed(made->movie_seconds, 1) << " s movie, made in "
      << core::format_fixed(took, 1) << " s)\n";
  return kExitOk;
}

}  // namespace adam::app
