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

struct Made {
  std::string index;          ///< path of index.html
  double movie_seconds = 0.0;
  core::Diagnostics notes;
};

std::string id6(std::uint64_t id) {
  std::string s = std::to_string(id);
  return std::string(s.size() < 6 ? 6 - s.size() : 0, '0') + s;
}

core::Result<report::Picture> write_plot(const ReportStage& stage, const std::string& name, const report::Plot& plot,
                                         const std::string& alt) {
  const std::string src = "plots/" + name + ".svg";
  if (auto w = stage.write(src, plot.svg); !w) return w.diagnostics();
  return report::Picture{src, plot.width, plot.height, alt};
}

core::Result<report::Picture> write_still(const ReportStage& stage, StillCamera& camera, const std::string& name,
                                          const robot::Robot& robot, const robot::Geometry& geometry,
                                          const std::string& alt) {
  auto png = camera.png(robot, geometry);
  if (!png) return png.diagnostics();
  const std::string src = "stills/" + name + ".png";
  if (auto w = stage.write(src, *png); !w) return w.diagnostics();
  return report::Picture{src, kStillWidth, kStillHeight, alt};
}

// the whole report into a staged folder, then in place
core::Result<Made> make_report(const std::string& dir) {
  auto folder = read_run_folder(dir);
  if (!folder) return folder.diagnostics();
  const RunFolder& f = *folder;
  const evo::Evolution& run = f.run;
  const robot::Geometry geometry = f.config.evolution.geometry;
  const std::string distance_note = " m: the distance covered in " + core::format_double(f.config.simulation.seconds) + " s";
  auto staged = ReportStage::open(dir);
  if (!staged) return staged.diagnostics();
  ReportStage& stage = *staged;

  report::ReportData data;
  data.run = f.facts;
  data.settings = f.config.simulation;
  data.stylesheet = "style.css";
  data.generated = utc_now();
  data.generator = std::string("adam ") + ADAM_VERSION;
  Made made;

  // 1. the best robot: a new episode, its movie and filmstrip, path, script and stats
  const evo::Individual& best = run.best();
  report::BestRobot& b = data.best;
  b.id = best.id;
  b.fitness = best.fitness;
  b.iteration_found = best.born;
  for (const auto& nb : run.bests())
    if (nb.id == best.id) b.iteration_found = nb.iteration;
  auto film = film_robot(best.robot, f.config.simulation, stage.folder());
  if (!film) return film.diagnostics();
  b.movie = film->movie;
  b.movie_type = film->movie_type;
  b.poster = film->poster;
  b.filmstrip = film->filmstrip;
  b.episode = film->episode;
  made.movie_seconds = static_cast<double>(film->trajectory.frames.size()) / film->trajectory.fps;
  made.notes = film->notes;
  if (film->episode.fitness != best.fitness)
    made.notes.push_back({core::Severity::warning, dir, 0, 0,
                          "the new simulation of robot " + std::to_string(best.id) + " covered " +
                              core::format_double(film->episode.fitness) + " m, the run measured " +
                              core::format_double(best.fitness) + " m"});
  auto path = write_plot(stage, "path", report::com_path_plot(film->trajectory),
                         "Top-down path of the best robot's centre of mass");
  if (!path) return path.diagnostics();
  b.path_plot = *path;
  b.script_file = "robots/best_" + std::to_string(best.id) + ".adam";
  b.script_text = robot_script(best.robot, "best_" + std::to_string(best.id),
                               {"fitness " + core::format_double(best.fitness) + distance_note,
                                "id " + std::to_string(best.id) + ", born in iteration " + std::to_string(best.born) +
                                    " by " + std::string(evo::operator_name(best.op)),
                                "seed " + std::to_string(run.state().seed)});
  if (auto w = stage.write(b.script_file, b.script_text); !w) return w.diagnostics();
  b.stats = robot::compute_stats(best.robot, robot::assemble(best.robot, geometry), geometry);

  // 2. the baselines and the hall of fame, each with a still
  auto camera = StillCamera::create();
  if (!camera) return camera.diagnostics();
  auto baselines = load_baselines(geometry);
  if (!baselines) return baselines.diagnostics();
  std::vector<report::BaselineLine> lines;
  for (const auto& base : *baselines) {
    report::BaselineCard card;
    card.name = base.name;
    card.modules = static_cast<int>(base.robot.modules.size());
    for (const auto& measured : f.baselines)
      if (measured.name == base.name) {
        card.distance = measured.fitness;
        card.failure = measured.failure;
      }
    auto still = write_still(stage, *camera, base.name, base.robot, geometry, "the " + base.name + " baseline at rest");
    if (!still) return still.diagnostics();
    card.still = *still;
    card.script_file = "robots/" + base.name + ".adam";
    if (auto w = stage.write(card.script_file, base.script); !w) return w.diagnostics();
    lines.push_back({card.name, card.distance});
    data.baselines.push_back(card);
  }
  const auto ranking = run.ranking();
  const int fame = std::min<int>(kFameShown, static_cast<int>(ranking.order.size()));
  for (int r = 0; r < fame; ++r) {
    const auto& ind = run.population()[static_cast<std::size_t>(ranking.order[static_cast<std::size_t>(r)])];
    report::FameCard card;
    card.rank = r + 1;
    card.id = ind.id;
    card.fitness = ind.fitness;
    card.born = ind.born;
    card.made_by = std::string(evo::operator_name(ind.op));
    card.modules = static_cast<int>(ind.robot.modules.size());
    auto still = write_still(stage, *camera, "fame_" + std::to_string(r + 1), ind.robot, geometry,
                             "robot " + std::to_string(ind.id) + " at rest");
    if (!still) return still.diagnostics();
    card.still = *still;
    card.script_file = "robots/fame_" + std::to_string(r + 1) + "_id" + id6(ind.id) + ".adam";
    const std::string text = robot_script(
        ind.robot, "fame_" + std::to_string(ind.id),
        {"rank " + std::to_string(r + 1) + " of the final population",
         "fitness " + core::format_double(ind.fitness) + distance_note,
         "id " + std::to_string(ind.id) + ", born in iteration " + std::to_string(ind.born) + " by " + card.made_by});
    if (auto w = stage.write(card.script_file, text); !w) return w.diagnostics();
    data.hall_of_fame.push_back(card);
  }

  // 3. the plots of the run and of the lineage
  const auto& log = run.log();
  const auto plot = [&](const std::string& name, const report::Plot& p, const std::string& alt,
                        report::Picture& into) -> core::Result<bool> {
    auto written = write_plot(stage, name, p, alt);
    if (!written) return written.diagnostics();
    into = *written;
    return true;
  };
  data.lineage = report::mother_line(run.ancestry(best.id), best.id);
  for (auto r : {plot("fitness", report::fitness_plot(log, lines), "Fitness per iteration", data.fitness_plot),
                 plot("modules", report::modules_plot(log), "Mean modules per robot", data.modules_plot),
                 plot("diversity", report::diversity_plot(log, run.config().population), "Distinct bodies",
                      data.diversity_plot),
                 plot("lineage", report::lineage_plot(data.lineage), "Fitness along the lineage", data.lineage_plot)})
    if (!r) return r.diagnostics();

  // 4. the run's own files, for download
  const auto& failures = run.failures();
  data.failures_total = static_cast<int>(failures.size());
  for (std::size_t i = 0; i < failures.size() && i < kFailuresShown; ++i)
    data.failures.push_back({failures[i].iteration, failures[i].id, failures[i].reason});
  const std::vector<std::pair<std::string, std::string>> files = {{"data/config.toml", f.config_text},
                                                                  {"data/run.json", f.run_json},
                                                                  {"data/log.csv", log_csv(log)},
                                                                  {"data/failures.csv", failures_csv(failures)}};
  for (const auto& [name, text] : files) {
    if (auto w = stage.write(name, text); !w) return w.diagnostics();
    data.downloads.push_back({name, name.substr(name.find('/') + 1)});
  }
  data.downloads.push_back({b.movie, b.movie});

  // 5. the page and its stylesheet, then the folder in place
  auto html = report::render_page(template_text("report.html"), data);
  if (!html) return html.diagnostics();
  if (auto w = stage.write("style.css", std::string(template_text("style.css"))); !w) return w.diagnostics();
  if (auto w = stage.write("index.html", *html); !w) return w.diagnostics();
  auto index = stage.commit();
  if (!index) return index.diagnostics();
  made.index = *index;
  return made;
}

}  // namespace

std::string_view template_text(std::string_view name) {
  for (const auto& t : embedded_templates())
    if (t.name == name) return t.text;
  return {};
}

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
