#include "report/page.h"

#include <algorithm>
#include <kainjow/mustache.hpp>

#include "core/numbers.h"
#include "report/detail/page_data.h"
#include "report/format.h"
#include "video/video_writer.h"

namespace adam::report {

namespace {

using detail::Data;
using detail::list;
using detail::picture;

std::string fixed(double v, int decimals) { return core::format_fixed(v, decimals); }
std::string metres(double v) { return format_measure(v, 3, "m"); }

// a labelled fact of a definition list
Data fact(const std::string& term, const std::string& value) {
  Data d;
  d.set("term", term);
  d.set("value", value);
  return d;
}

Data summary(const ReportData& r) {
  const RunFacts& f = r.run;
  Data facts = list();
  facts.push_back(fact("Task", "locomotion on flat ground: distance covered in " +
                                   core::format_double(r.settings.seconds) + " s, after " +
                                   core::format_double(r.settings.settle) + " s of settling"));
  facts.push_back(fact("Seed", std::to_string(f.seed)));
  facts.push_back(fact("Population", std::to_string(f.population) + " robots"));
  facts.push_back(fact("Iterations", std::to_string(f.iterations) + " of " + std::to_string(f.iterations_planned) +
                                         " planned, " + std::to_string(f.population) + " children each"));
  facts.push_back(fact("Evaluations", format_count(f.evaluations)));
  facts.push_back(fact("Evaluations per second", fixed(f.evaluations_per_second, 1) + " with " +
                                                     std::to_string(f.workers) + " worker" +
                                                     (f.workers == 1 ? "" : "s")));
  facts.push_back(fact("Wall time", format_duration(f.wall_seconds) +
                                        (f.sessions > 1 ? " over " + std::to_string(f.sessions) + " sessions" : "")));
  const std::int64_t children = static_cast<std::int64_t>(f.iterations) * f.population;
  const std::string share =
      children > 0 ? " (" + fixed(100.0 * f.invalid_children / static_cast<double>(children), 1) + " % of children)" : "";
  facts.push_back(fact("Invalid children", format_count(f.invalid_children) + share + ", replaced by random robots"));
  facts.push_back(fact("Failed evaluations", f.failed_evaluations == 0 ? std::string("none")
                                                                       : format_count(f.failed_evaluations) + ", each scored 0"));
  if (f.verify_top > 0) {
    const std::string of_all =
        f.evaluations > 0 ? " (" + fixed(100.0 * f.verified_robots / static_cast<double>(f.evaluations), 1) + " %)" : "";
    facts.push_back(fact("Verified", format_count(f.verified_robots) + of_all + ", the children that would rank among the " +
                                         std::to_string(f.verify_top) +
                                         " best and the members that climbed among them: scored by the least distance of "
                                         "their own and adam verify's episodes" +
                                         (f.fragile_robots > 0 ? "; " + format_count(f.fragile_robots) +
                                                                     " of them fragile, an episode too far from the "
                                                                     "nominal one, and scored 0"
                                                               : std::string())));
  }
  facts.push_back(fact("Started", format_utc(f.started)));
  facts.push_back(fact("Ended", f.ended.empty() ? "not finished" : format_utc(f.ended)));
  facts.push_back(fact("Machine", f.machine));
  facts.push_back(fact("Version", "adam " + f.version));
  Data d;
  d.set("facts", facts);
  d.set("config", f.config_text);
  d.set("has_failures", !r.failures.empty());
  d.set("failures_total", std::to_string(r.failures_total));
  d.set("failures_shown", std::to_string(r.failures.size()));
  d.set("failures_cut", r.failures_total > static_cast<int>(r.failures.size()));
  Data rows = list();
  for (const auto& x : r.failures) {
    Data row;
    row.set("iteration", std::to_string(x.iteration));
    row.set("id", std::to_string(x.id));
    row.set("reason", x.reason);
    rows.push_back(row);
  }
  d.set("failures", rows);
  return d;
}

// the numbers at the top: what a reader wants first
Data headline(const ReportData& r) {
  Data cards = list();
  const auto card = [&](const std::string& value, const std::string& label) {
    Data c;
    c.set("value", value);
    c.set("label", label);
    cards.push_back(c);
  };
  card(metres(r.best.fitness), "best distance in " + core::format_double(r.settings.seconds) + " s");
  const BaselineCard* top = nullptr;
  for (const auto& b : r.baselines)
    if (b.failure.empty() && (!top || b.distance > top->distance)) top = &b;
  if (top && top->distance > 0.0)
    card(fixed(r.best.fitness / top->distance, 2) + "\u00d7", "the distance of the best baseline (" + top->name + ", " +
                                                                  metres(top->distance) + ")");
  card(format_count(r.run.evaluations), "robots evaluated");
  card(format_duration(r.run.wall_seconds), "wall time");
  return cards;
}

Data best_robot(const ReportData& r) {
  const BestRobot& b = r.best;
  Data d;
  d.set("id", std::to_string(b.id));
  d.set("found", std::to_string(b.iteration_found));
  d.set("fitness", metres(b.fitness));
  d.set("movie", b.movie);
  d.set("movie_type", b.movie_type);
  d.set("poster", picture(b.poster));
  Data strip = list();
  for (const auto& f : b.filmstrip) {
    Data x = picture(f.picture);
    x.set("time", fixed(f.time, 2) + " s");
    strip.push_back(x);
  }
  d.set("filmstrip", strip);
  d.set("frames", std::to_string(b.filmstrip.size()));
  d.set("path_plot", picture(b.path_plot));
  d.set("script", b.script_text);
  d.set("script_file", b.script_file);
  d.set("dossier", b.dossier);
  d.set("has_dossier", !b.dossier.empty());

  const sim::EpisodeResult& e = b.episode;
  Data stats = list();
  const auto& k = b.stats.modules_by_kind;
  stats.push_back(fact("Modules", std::to_string(b.stats.modules)));
  stats.push_back(fact("Powered", std::to_string(k[static_cast<int>(robot::Kind::powered)])));
  stats.push_back(fact("Elastic", std::to_string(k[static_cast<int>(robot::Kind::elastic)])));
  stats.push_back(fact("Rigid", std::to_string(k[static_cast<int>(robot::Kind::rigid)])));
  stats.push_back(fact("Mass", format_measure(b.stats.mass, 3, "kg")));
  const core::Vec3 size = b.stats.size();
  stats.push_back(fact("Size at rest", fixed(size.x(), 3) + " \u00d7 " + fixed(size.y(), 3) + " \u00d7 " +
                                           fixed(size.z(), 3) + " m"));
  stats.push_back(fact("Distance", metres(e.distance) + " in " + fixed(e.seconds, 1) + " s"));
  stats.push_back(fact("Mean speed", format_measure(e.mean_speed, 3, "m/s")));
  stats.push_back(fact("Path length", metres(e.path_length)));
  stats.push_back(fact("Highest centre of mass", metres(e.max_height)));
  stats.push_back(fact("Episode", e.stop == sim::Stop::completed ? std::string("completed") : "stopped: " + e.reason));
  d.set("stats", stats);
  return d;
}

Data baselines(const ReportData& r) {
  Data cards = list();
  for (const auto& b : r.baselines) {
    Data c;
    c.set("name", b.name);
    c.set("distance", metres(b.distance));
    c.set("failed", !b.failure.empty());
    c.set("failure", b.failure);
    c.set("modules", std::to_string(b.modules));
    c.set("still", picture(b.still));
    c.set("script_file", b.script_file);
    c.set("ratio", b.distance > 0.0 ? fixed(r.best.fitness / b.distance, 2) + "\u00d7" : std::string("\u2013"));
    cards.push_back(c);
  }
  return cards;
}

Data hall_of_fame(const ReportData& r) {
  Data cards = list();
  for (const auto& f : r.hall_of_fame) {
    Data c;
    c.set("rank", std::to_string(f.rank));
    c.set("id", std::to_string(f.id));
    c.set("fitness", metres(f.fitness));
    c.set("born", std::to_string(f.born));
    c.set("made_by", f.made_by);
    c.set("modules", std::to_string(f.modules));
    c.set("still", picture(f.still));
    c.set("script_file", f.script_file);
    c.set("dossier", f.dossier);
    c.set("has_dossier", !f.dossier.empty());
    if (f.verdict.empty()) {
      c.set("verify", Data(false));
    } else {
      Data v;
      v.set("verdict", f.verdict);
      v.set("worst_ratio", fixed(f.worst_ratio, 2));
      v.set("worst_condition", f.worst_condition);
      c.set("verify", v);
    }
    cards.push_back(c);
  }
  return cards;
}

std::string parents_text(const evo::Record& r) {
  if (r.parents.empty()) return "\u2013";
  if (r.parents.size() == 1) return std::to_string(r.parents[0]);
  return std::to_string(r.parents[0]) + " \u00d7 " + std::to_string(r.parents[1]);
}

Data lineage(const ReportData& r) {
  Data rows = list();
  const auto n = static_cast<int>(r.lineage.size());
  for (int i = 0; i < n; ++i) {
    const evo::Record& x = r.lineage[static_cast<std::size_t>(i)];
    Data row;
    row.set("generation", std::to_string(n - 1 - i));
    row.set("id", std::to_string(x.id));
    row.set("born", std::to_string(x.born));
    row.set("made_by", std::string(evo::operator_name(x.op)));
    row.set("fitness", fixed(x.fitness, 3));
    row.set("parents", parents_text(x));
    row.set("is_best", i == 0);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

std::string task_text(const sim::Settings& s) {
  return "Locomotion on flat ground: the fitness of a robot is the horizontal distance its centre of mass covers in " +
         core::format_double(s.seconds) + " s, after " + core::format_double(s.settle) +
         " s of settling with the motors holding their initial angles.";
}

core::Result<std::string> render_page(std::string_view page_template, const ReportData& r) {
  kainjow::mustache::mustache page{std::string(page_template)};
  if (!page.is_valid()) return core::error_at("report template", 0, 0, page.error_message());

  Data d;
  detail::add_partials(d);
  d.set("name", r.run.name);
  d.set("seed", std::to_string(r.run.seed));
  d.set("task", task_text(r.settings));
  d.set("stylesheet", r.stylesheet);
  d.set("headline", headline(r));
  d.set("summary", summary(r));
  d.set("fitness_plot", picture(r.fitness_plot));
  d.set("modules_plot", picture(r.modules_plot));
  d.set("diversity_plot", picture(r.diversity_plot));
  d.set("iterations", std::to_string(r.run.iterations));
  d.set("best", best_robot(r));
  d.set("baselines", baselines(r));
  d.set("hall_of_fame", hall_of_fame(r));
  d.set("fame_count", std::to_string(r.hall_of_fame.size()));
  d.set("has_race", !r.race.empty());
  d.set("has_timelapse", !r.timelapse.empty());
  d.set("timelapse", r.timelapse);
  d.set("timelapse_type", video::mime_type(r.timelapse));
  d.set("race", r.race);
  d.set("race_type", video::mime_type(r.race));
  d.set("lineage", lineage(r));
  d.set("lineage_steps", std::to_string(r.lineage.empty() ? 0 : r.lineage.size() - 1));
  d.set("lineage_plot", picture(r.lineage_plot));
  d.set("downloads", detail::links(r.downloads));
  d.set("generated", format_utc(r.generated));
  d.set("generator", r.generator);

  std::string html = page.render(d);
  if (!page.is_valid()) return core::error_at("report template", 0, 0, page.error_message());
  return html;
}

}  // namespace adam::report
