#include "report/summary_page.h"

#include <cmath>
#include <cstdio>
#include <kainjow/mustache.hpp>

#include "core/numbers.h"
#include "report/detail/page_data.h"
#include "report/format.h"

namespace adam::report {

namespace {

using detail::Data;
using detail::list;
using detail::picture;

std::string fixed(double v, int decimals) { return core::format_fixed(v, decimals); }
std::string metres(double v) { return format_measure(v, 3, "m"); }
std::string percent(double share) { return fixed(100.0 * share, 0) + " %"; }

// three decimals, or two significant digits below 0.001
std::string p_value(double p) {
  if (p >= 0.001) return fixed(p, 3);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1e", p);
  return buf;
}

Data headline(const SummaryData& s) {
  Data cards = list();
  const auto card = [&](const std::string& value, const std::string& label) {
    Data c;
    c.set("value", value);
    c.set("label", label);
    cards.push_back(c);
  };
  card(std::to_string(s.runs.size()), "runs: " + std::to_string(s.variants.size()) + " variant" +
                                          (s.variants.size() == 1 ? "" : "s"));
  const VariantFacts* lead = nullptr;
  for (const auto& v : s.variants)
    if (!lead || v.median > lead->median) lead = &v;
  if (lead) card(metres(lead->median), "the highest median final best: " + lead->name);
  std::int64_t evaluations = 0;
  double wall = 0.0;
  for (const auto& r : s.runs) {
    evaluations += r.evaluations;
    wall += r.wall_seconds;
  }
  card(format_count(evaluations), "robots evaluated");
  card(format_duration(wall), "wall time of the runs, added up");
  return cards;
}

Data variants(const SummaryData& s) {
  Data rows = list();
  for (const auto& v : s.variants) {
    Data d;
    d.set("name", v.name);
    d.set("colour", v.colour);
    Data keys = list();
    for (const auto& k : v.keys) keys.push_back(Data(k));
    d.set("keys", keys);
    d.set("unchanged", v.keys.empty());
    d.set("runs", std::to_string(v.runs));
    d.set("median", fixed(v.median, 3));
    d.set("quartiles", fixed(v.q1, 3) + "\u2013" + fixed(v.q3, 3));
    d.set("mean", fixed(v.mean, 3));
    d.set("interval", fixed(v.mean_lo, 3) + "\u2013" + fixed(v.mean_hi, 3));
    d.set("top", fixed(v.top, 3));
    d.set("top_seed", std::to_string(v.top_seed));
    d.set("modules", fixed(v.modules, 1));
    d.set("limbs", fixed(v.limbs, 1));
    d.set("speed", fixed(v.speed, 3));
    d.set("powered", percent(v.powered));
    d.set("elastic", percent(v.elastic));
    d.set("rigid", percent(v.rigid));
    rows.push_back(d);
  }
  return rows;
}

Data comparisons(const SummaryData& s) {
  Data rows = list();
  for (const auto& c : s.comparisons) {
    Data d;
    d.set("a", c.a);
    d.set("b", c.b);
    d.set("median_a", fixed(c.median_a, 3));
    d.set("median_b", fixed(c.median_b, 3));
    d.set("u", core::format_double(c.u));
    d.set("p", p_value(c.p));
    d.set("p_holm", p_value(c.p_holm));
    d.set("method", c.method);
    d.set("a12", fixed(c.a12, 2));
    d.set("magnitude", c.magnitude);
    d.set("significant", c.p_holm < 0.05);
    d.set("ahead", c.a12 > 0.5 ? c.a : c.a12 < 0.5 ? c.b : std::string("neither"));
    rows.push_back(d);
  }
  return rows;
}

Data run_line(const RunLine& r) {
  Data d;
  d.set("variant", r.variant);
  d.set("colour", r.colour);
  d.set("seed", std::to_string(r.seed));
  d.set("best", fixed(r.best, 3));
  d.set("found", std::to_string(r.found));
  d.set("modules", std::to_string(r.modules));
  d.set("rigid", std::to_string(r.rigid));
  d.set("elastic", std::to_string(r.elastic));
  d.set("powered", std::to_string(r.powered));
  d.set("limbs", std::to_string(r.limbs));
  d.set("body_length", fixed(r.body_length, 3));
  d.set("speed", fixed(r.speed, 3));
  d.set("verdict", r.verdict);
  d.set("still", picture(r.still));
  d.set("has_report", !r.report.empty());
  d.set("report", r.report);
  d.set("has_movie", !r.movie.empty());
  d.set("movie", r.movie);
  d.set("evaluations", format_count(r.evaluations));
  d.set("wall", format_duration(r.wall_seconds));
  d.set("rate", fixed(r.evaluations_per_second, 1));
  d.set("workers", std::to_string(r.workers));
  d.set("sessions", std::to_string(r.sessions));
  d.set("machine", r.machine);
  d.set("version", r.version);
  d.set("folder", r.folder);
  return d;
}

// the winners' cards, a row per variant
Data gallery(const SummaryData& s) {
  Data rows = list();
  for (const auto& v : s.variants) {
    Data row;
    row.set("name", v.name);
    row.set("colour", v.colour);
    Data cards = list();
    for (const auto& r : s.runs)
      if (r.variant == v.name) cards.push_back(run_line(r));
    row.set("cards", cards);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

core::Result<std::string> render_summary_page(std::string_view page_template, const SummaryData& s) {
  kainjow::mustache::mustache page{std::string(page_template)};
  if (!page.is_valid()) return core::error_at("summary template", 0, 0, page.error_message());
  Data d;
  detail::add_partials(d);
  d.set("title", s.title);
  d.set("task", s.task);
  d.set("stylesheet", s.stylesheet);
  d.set("headline", headline(s));
  d.set("variants", variants(s));
  d.set("variant_count", std::to_string(s.variants.size()));
  std::string baselines;
  for (const auto& b : s.baselines) baselines += (baselines.empty() ? "" : "; ") + b;
  d.set("baselines", baselines.empty() ? std::string("none measured") : baselines);
  d.set("curves_plot", picture(s.curves_plot));
  d.set("final_plot", picture(s.final_plot));
  d.set("has_comparisons", !s.comparisons.empty());
  d.set("comparisons", comparisons(s));
  d.set("pairs", std::to_string(s.comparisons.size()) + (s.comparisons.size() == 1 ? " pair" : " pairs"));
  Data runs = list();
  for (const auto& r : s.runs) runs.push_back(run_line(r));
  d.set("runs", runs);
  d.set("gallery", gallery(s));
  d.set("resamples", format_count(s.resamples));
  d.set("base_config", s.base_config);
  d.set("downloads", detail::links(s.downloads));
  d.set("generated", format_utc(s.generated));
  d.set("generator", s.generator);
  std::string html = page.render(d);
  if (!page.is_valid()) return core::error_at("summary template", 0, 0, page.error_message());
  return html;
}

}  // namespace adam::report
