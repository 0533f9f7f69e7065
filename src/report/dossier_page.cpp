#include "report/dossier_page.h"

#include <kainjow/mustache.hpp>

#include "core/numbers.h"
#include "report/detail/page_data.h"
#include "report/format.h"
#include "robot/module_rows.h"
#include "video/video_writer.h"

namespace adam::report {

namespace {

using detail::Data;
using detail::list;

Data term(const std::string& t, const std::string& value) {
  Data d;
  d.set("term", t);
  d.set("value", value);
  return d;
}

Data movie(const DossierMovie& m) {
  Data d;
  d.set("src", m.src);
  d.set("label", m.label);
  d.set("type", video::mime_type(m.src));
  d.set("width", std::to_string(m.width));
  d.set("height", std::to_string(m.height));
  return d;
}

std::string fixed(double v, int decimals) { return core::format_fixed(v, decimals); }

Data numbers(const DossierPage& p) {
  const sim::GaitStats& g = p.gait;
  Data out = list();
  // distance and speed as the episode measures them (adam simulate's), the rest from the frames
  const sim::EpisodeResult& e = p.episode;
  out.push_back(term("Distance", format_measure(e.distance, 3, "m") + " in " + fixed(e.seconds, 2) + " s"));
  out.push_back(term("Mean speed", format_measure(e.mean_speed, 4, "m/s") + ", " +
                                       fixed(g.body_length > 0 ? e.mean_speed / g.body_length : 0.0, 3) +
                                       " body lengths per second (body length " +
                                       format_measure(g.body_length, 3, "m") + ")"));
  out.push_back(term("Cost of transport", g.distance > 0 ? fixed(g.cost_of_transport, 3) +
                                                               " (positive mechanical work / (m g distance))"
                                                         : std::string("none: the robot did not move")));
  out.push_back(term("Positive mechanical work", format_measure(g.positive_work, 3, "J")));
  out.push_back(term("Mean mechanical power", format_measure(g.mean_power, 4, "W")));
  out.push_back(term("Mass", format_measure(p.mass, 3, "kg")));
  out.push_back(term("Touchdowns per second", fixed(g.contacts_per_second, 2)));
  out.push_back(term("Deepest penetration", format_measure(1000.0 * g.max_penetration, 2, "mm") +
                                                " into the ground (timed phase)"));
  out.push_back(term("Episode", std::string(sim::stop_name(p.episode.stop)) +
                                    (p.episode.reason.empty() ? "" : ": " + p.episode.reason) + ", " +
                                    std::to_string(p.episode.steps) + " steps of " +
                                    core::format_double(p.settings.dt) + " s"));
  out.push_back(term("Highest centre of mass", format_measure(p.episode.max_height, 3, "m")));
  out.push_back(term("Farthest past a hinge stop", fixed(p.episode.max_stop_excess, 2) + " °"));
  return out;
}

Data headline(const DossierPage& p) {
  Data out = list();
  const auto item = [&](const std::string& value, const std::string& label) {
    Data d;
    d.set("value", value);
    d.set("label", label);
    out.push_back(d);
  };
  item(format_measure(p.episode.distance, 3, "m"), "distance");
  item(fixed(p.episode.mean_speed, 3) + " m/s", "mean speed");
  item(p.gait.distance > 0 ? fixed(p.gait.cost_of_transport, 2) : std::string("—"), "cost of transport");
  item(std::to_string(p.paths.size()), "modules");
  if (p.verdict) item(p.verdict->robust ? "robust" : "fragile", "verdict");
  return out;
}

std::string verdict_text(const DossierPage& p) {
  if (!p.verdict) return "Not verified.";
  const DossierVerdict& v = *p.verdict;
  std::string text = std::string(v.robust ? "Robust" : "Fragile") + " (" + v.origin + "): simulated again under " +
                     "reference physics (a quarter of the step, other solver seeds, friction 10 % lower and higher, " +
                     "another heading, and ODE's exact solver where the robot is small enough), the worst distance " +
                     "is " + fixed(v.worst_ratio, 3) + " of the nominal one";
  if (!v.worst_condition.empty()) text += " (" + v.worst_condition + ")";
  return text + ".";
}

Data conditions(const DossierVerdict& v) {
  Data out = list();
  for (const auto& c : v.conditions) {
    Data d;
    d.set("name", c.name);
    d.set("distance", format_measure(c.distance, 3, "m"));
    d.set("ratio", fixed(c.ratio, 3));
    d.set("agrees", c.agrees ? std::string("yes") : "no" + (c.reason.empty() ? std::string() : ": " + c.reason));
    out.push_back(d);
  }
  return out;
}

Data lineage(const DossierLineage& l) {
  Data out = list();
  out.push_back(term("Id in the run", std::to_string(l.id)));
  out.push_back(term("Born in iteration", std::to_string(l.born)));
  out.push_back(term("Made by", l.made_by));
  out.push_back(term("Mother", l.mother ? "robot " + std::to_string(*l.mother) : std::string("none (a random robot)")));
  out.push_back(term("Fitness in the run", format_measure(l.run_fitness, 3, "m")));
  if (l.rank > 0) out.push_back(term("Hall of fame", "rank " + std::to_string(l.rank)));
  return out;
}

Data modules(const DossierPage& p) {
  Data out = list();
  if (!p.robot) return out;
  for (const auto& r : robot::module_rows(*p.robot, p.paths)) {
    Data d;
    d.set("index", r.index);
    d.set("path", r.path);
    d.set("kind", r.kind);
    d.set("parent", r.parent == "-" ? std::string("— (the root)") : r.parent + ", " + r.attach);
    out.push_back(d);
  }
  return out;
}

}  // namespace

std::string render_dossier_page(std::string_view page_template, const DossierPage& p) {
  Data d;
  detail::add_partials(d);
  d.set("name", p.name);
  d.set("source", p.source);
  d.set("generator", p.generator);
  d.set("generated", format_utc(p.generated));
  d.set("stylesheet", p.stylesheet);
  d.set("task", "Distance covered in " + core::format_double(p.settings.seconds) + " s after " +
                    core::format_double(p.settings.settle) + " s of settling, on flat ground.");
  d.set("headline", headline(p));
  Data views = list();
  if (p.views) views.push_back(movie(*p.views));
  d.set("views", views);
  Data movies = list();
  for (const auto& m : p.movies) movies.push_back(movie(m));
  d.set("movies", movies);
  d.set("replay", p.replay);
  d.set("gait", p.gait_svg);
  d.set("has_joints", !p.joints_svg.empty());
  d.set("joints", p.joints_svg);
  d.set("joints_intro", p.joints_svg.empty()
                            ? std::string("The robot has no powered or elastic module, so no hinge moves.")
                            : std::string("Per hinge: the oscillator's target and the actual angle, the torque of "
                                          "its motor or spring, and the mechanical power (torque × angular rate); "
                                          "red marks show where a hinge reached its ±90° stop."));
  d.set("numbers", numbers(p));
  d.set("verdict_text", verdict_text(p));
  d.set("has_conditions", p.verdict && !p.verdict->conditions.empty());
  d.set("conditions", p.verdict ? conditions(*p.verdict) : list());
  d.set("has_lineage", p.lineage.has_value());
  d.set("lineage", p.lineage ? lineage(*p.lineage) : list());
  d.set("script", p.script);
  d.set("script_file", p.script_file);
  d.set("modules", modules(p));
  d.set("downloads", detail::links(p.downloads));
  kainjow::mustache::mustache page{std::string(page_template)};
  return page.render(d);
}

}  // namespace adam::report
