#include "report/summary_builder.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include "core/files.h"
#include "core/limits.h"
#include "core/machine.h"
#include "core/numbers.h"
#include "core/version.h"
#include "media/still.h"
#include "report/format.h"
#include "report/stage.h"
#include "report/summary_page.h"
#include "report/summary_plots.h"
#include "report/templates.h"
#include "runs/config.h"
#include "runs/experiment.h"
#include "runs/run_files.h"
#include "stats/bootstrap.h"
#include "stats/describe.h"
#include "stats/effect_size.h"
#include "stats/rank_test.h"

namespace adam::report {

namespace fs = std::filesystem;

namespace {

using Done = core::Result<bool>;

// Okabe-Ito and a few more, apart for colour-blind readers
const char* const kColours[] = {"#0a5fa8", "#e08a00", "#009e73", "#d55e00", "#8c5aa8",
                                "#56b4e9", "#cc79a7", "#7f6b00", "#333333"};
constexpr std::uint64_t kBootstrapSeed = 1;
// the picture of a winner in its run's report (the first of its hall of fame)
constexpr const char* kReportStill = "stills/fame_1.png";

// a path as a URL path: every byte but unreserved ones and '/' percent-encoded
std::string url_path(const std::string& path) {
  std::string out;
  for (const char c : path) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') {
      out += c;
    } else {
      char code[4];
      std::snprintf(code, sizeof code, "%%%02X", static_cast<unsigned>(u));
      out += code;
    }
  }
  return out;
}

// `target` relative to the folder `from`, whether or not either exists yet
std::string relative(const std::string& target, const std::string& from) {
  return fs::weakly_canonical(target).lexically_relative(fs::weakly_canonical(from)).generic_string();
}

std::vector<double> finals(const runs::VariantRuns& v) {
  std::vector<double> out;
  for (const auto& r : v.runs) out.push_back(r.best);
  return out;
}

class SummaryBuilder {
 public:
  SummaryBuilder(const runs::SummaryRuns& runs, const ReportStage& stage, const std::string& dir)
      : m_runs(runs), m_stage(stage), m_dir(dir) {
    m_data.title = runs.title;
    const sim::Settings& settings = runs.variants.front().config.simulation;
    m_data.task = task_text(settings);
    for (const auto& v : runs.variants)
      if (v.config.simulation.seconds != settings.seconds || v.config.simulation.settle != settings.settle) {
        m_data.task += " The variants run episodes of different lengths (see their keys); this is the first one's.";
        break;
      }
    m_data.resamples = kBootstrapResamples;
    const std::string config = runs::write_config(runs.variants.front().config);
    m_data.base_config = config.substr(config.find('\n') + 1);  // the seed's line left out
    m_data.stylesheet = "style.css";
    m_data.generated = core::utc_now();
    m_data.generator = std::string("adam ") + core::version();
  }

  // what each variant's runs came to, and every pair of variants compared
  Done variants() {
    for (std::size_t k = 0; k < m_runs.variants.size(); ++k) {
      const runs::VariantRuns& v = m_runs.variants[k];
      VariantFacts f;
      f.name = v.name;
      f.colour = kColours[k % std::size(kColours)];
      const auto values = runs::config_values(v.config);
      for (const auto& key : v.keys)
        for (const auto& value : values)
          if (value.key == key) f.keys.push_back(key + " = " + runs::toml_number(value.value, value.integer));
      const std::vector<double> best = finals(v);
      f.runs = static_cast<int>(best.size());
      const stats::FiveNumbers box = stats::five_numbers(best);
      f.median = box.median;
      f.q1 = box.q1;
      f.q3 = box.q3;
      const stats::Interval mean = stats::bootstrap_mean(best, {kBootstrapResamples, 0.95, kBootstrapSeed});
      f.mean = mean.estimate;
      f.mean_lo = mean.lo;
      f.mean_hi = mean.hi;
      std::vector<double> modules, limbs, speed, rigid, elastic, powered;
      const runs::RunDigest* top = nullptr;
      for (const auto& r : v.runs) {
        if (!top || r.best > top->best) top = &r;
        modules.push_back(r.body.modules);
        limbs.push_back(r.body.limbs);
        speed.push_back(r.speed);
        const auto share = [&](robot::Kind kind) {
          return r.body.modules > 0 ? r.body.kinds[static_cast<std::size_t>(kind)] / static_cast<double>(r.body.modules) : 0.0;
        };
        rigid.push_back(share(robot::Kind::rigid));
        elastic.push_back(share(robot::Kind::elastic));
        powered.push_back(share(robot::Kind::powered));
      }
      f.top = top->best;
      f.top_seed = top->seed;
      f.modules = stats::median(modules);
      f.limbs = stats::median(limbs);
      f.speed = stats::median(speed);
      f.rigid = stats::mean(rigid);
      f.elastic = stats::mean(elastic);
      f.powered = stats::mean(powered);
      m_data.variants.push_back(std::move(f));
    }

    std::vector<double> p;
    for (std::size_t i = 0; i < m_runs.variants.size(); ++i)
      for (std::size_t j = i + 1; j < m_runs.variants.size(); ++j) {
        const std::vector<double> a = finals(m_runs.variants[i]), b = finals(m_runs.variants[j]);
        const stats::RankTest t = stats::mann_whitney(a, b);
        Comparison c;
        c.a = m_runs.variants[i].name;
        c.b = m_runs.variants[j].name;
        c.median_a = stats::median(a);
        c.median_b = stats::median(b);
        c.u = t.u;
        c.p = t.p;
        c.method = stats::method_name(t.method);
        c.a12 = stats::vargha_delaney_a12(a, b);
        c.magnitude = stats::magnitude_name(stats::a12_magnitude(c.a12));
        m_data.comparisons.push_back(c);
        p.push_back(t.p);
      }
    const std::vector<double> holm = stats::holm_adjusted(p);
    for (std::size_t i = 0; i < holm.size(); ++i) m_data.comparisons[i].p_holm = holm[i];
    return true;
  }

  // the curves with their bands, and the final bests
  Done plots() {
    std::vector<BaselineLine> baselines = baseline_lines();
    std::vector<VariantCurve> curves;
    std::vector<BoxGroup> groups;
    for (std::size_t k = 0; k < m_runs.variants.size(); ++k) {
      const runs::VariantRuns& v = m_runs.variants[k];
      std::size_t length = v.runs.front().log.size();
      for (const auto& r : v.runs) length = std::min(length, r.log.size());
      std::vector<std::vector<double>> rows;
      for (const auto& r : v.runs) {
        rows.emplace_back();
        for (std::size_t i = 0; i < length; ++i) rows.back().push_back(r.log[i].best);
      }
      VariantCurve curve{v.name, m_data.variants[k].colour, {}, {}};
      for (std::size_t i = 0; i < length; ++i) curve.iterations.push_back(v.runs.front().log[i].iteration);
      curve.band = stats::bootstrap_mean_band(rows, {kBootstrapResamples, 0.95, kBootstrapSeed});
      curves.push_back(std::move(curve));
      groups.push_back({v.name, finals(v), m_data.variants[k].colour});
    }
    if (auto w = plot("curves", curves_plot(curves, baselines), "Mean best fitness per iteration with 95 % bands",
                      m_data.curves_plot);
        !w)
      return w;
    return plot("final", final_best_plot(groups, baselines), "Final best fitness of every run", m_data.final_plot);
  }

  // each run's line: its winner, its still and links, how it went
  Done runs() {
    for (std::size_t k = 0; k < m_runs.variants.size(); ++k) {
      const runs::VariantRuns& v = m_runs.variants[k];
      for (const auto& r : v.runs) {
        RunLine line;
        line.variant = v.name;
        line.colour = m_data.variants[k].colour;
        line.seed = r.seed;
        line.best = r.best;
        line.found = r.best_found;
        line.modules = r.body.modules;
        line.rigid = r.body.kinds[static_cast<int>(robot::Kind::rigid)];
        line.elastic = r.body.kinds[static_cast<int>(robot::Kind::elastic)];
        line.powered = r.body.kinds[static_cast<int>(robot::Kind::powered)];
        line.limbs = r.body.limbs;
        line.body_length = r.body.body_length;
        line.speed = r.speed;
        line.verdict = r.verdict;
        line.evaluations = r.evaluations;
        line.wall_seconds = r.record.clock.wall_seconds;
        line.evaluations_per_second =
            r.record.clock.wall_seconds > 0 ? static_cast<double>(r.evaluations) / r.record.clock.wall_seconds : 0.0;
        line.workers = r.record.clock.workers;
        line.sessions = r.record.clock.sessions;
        line.machine = format_machine(r.record.machine);
        line.version = r.record.version;
        line.folder = relative(r.dir, m_dir);
        if (auto s = still(k, r, line); !s) return s;
        m_data.runs.push_back(std::move(line));
      }
    }
    return true;
  }

  // the tables for pandas or R, and the experiment files
  Done files() {
    const std::vector<std::pair<std::string, std::string>> tables = {
        {runs::kSummaryFile, runs::summary_csv(m_runs, m_dir)}, {runs::kCurvesFile, runs::curves_csv(m_runs)}};
    for (const auto& [name, text] : tables) {
      if (auto w = m_stage.write(name, text); !w) return w;
      m_data.downloads.push_back({name, name});
    }
    for (std::size_t i = 0; i < m_runs.experiment_files.size(); ++i) {
      auto text = core::read_text_file(m_runs.experiment_files[i], core::kMaxConfigBytes);
      if (!text) return text.diagnostics();
      const std::string name = "data/" + (m_runs.experiment_files.size() == 1 ? std::string("")
                                                                               : std::to_string(i + 1) + "_") +
                               runs::kExperimentFile;
      if (auto w = m_stage.write(name, *text); !w) return w;
      m_data.downloads.push_back({name, name.substr(5)});
    }
    return true;
  }

  Done page() {
    auto html = render_summary_page(template_text("summary.html"), m_data);
    if (!html) return html.diagnostics();
    if (auto w = m_stage.write("style.css", std::string(template_text("style.css"))); !w) return w;
    return m_stage.write("index.html", *html);
  }

  int drawn() const { return m_drawn; }

 private:
  // the baselines as the runs measured them: once when every run agrees, else per variant
  std::vector<BaselineLine> baseline_lines() {
    std::map<std::string, std::vector<std::pair<std::string, double>>> measured;  // name -> (variant, m)
    std::vector<std::string> names;
    for (const auto& v : m_runs.variants)
      for (const auto& b : v.runs.front().record.baselines) {
        if (!measured.count(b.name)) names.push_back(b.name);
        measured[b.name].push_back({v.name, b.fitness});
      }
    bool all_agree = true;
    for (const auto& v : m_runs.variants)
      for (const auto& r : v.runs)
        for (const auto& b : r.record.baselines)
          all_agree = all_agree && b.fitness == measured[b.name].front().second;
    std::vector<BaselineLine> lines;
    for (const auto& name : names) {
      const auto& m = measured[name];
      if (all_agree) lines.push_back({name, m.front().second});
      else
        for (const auto& [variant, distance] : m) lines.push_back({name + " (" + variant + ")", distance});
    }
    for (const auto& l : lines) m_data.baselines.push_back(l.name + " " + format_measure(l.distance, 3, "m"));
    return lines;
  }

  Done plot(const std::string& name, const Plot& p, const std::string& alt, Picture& into) {
    into = {"plots/" + name + ".svg", p.width, p.height, alt};
    return m_stage.write(into.src, p.svg);
  }

  // the winner's still from its run's report, or drawn here; links to the report and movie
  Done still(std::size_t variant, const runs::RunDigest& r, RunLine& line) {
    const std::string name = "stills/" + std::to_string(variant + 1) + "_" + runs::folder_name(line.variant) +
                             "_seed" + std::to_string(r.seed) + ".png";
    line.still = {name, media::kStillWidth, media::kStillHeight,
                  "the winner of " + line.variant + ", seed " + std::to_string(r.seed) + ", at rest"};
    const std::string report = r.dir + "/" + runs::kReportDir;
    std::error_code ec;
    if (fs::exists(report + "/index.html", ec) && fs::exists(report + "/" + kReportStill, ec)) {
      auto png = core::read_text_file(report + "/" + kReportStill, core::kMaxPictureBytes);
      if (!png) return png.diagnostics();
      line.report = url_path(relative(report + "/index.html", m_dir));
      for (const char* movie : {"best.mp4", "best.webm"})
        if (line.movie.empty() && fs::exists(report + "/" + movie, ec))
          line.movie = url_path(relative(report + "/" + movie, m_dir));
      return m_stage.write(name, *png);
    }
    if (!m_camera) {
      auto camera = media::StillCamera::create();
      if (!camera) return camera.diagnostics();
      m_camera.emplace(std::move(camera).value());
    }
    auto png = m_camera->png(r.winner, r.config.evolution.geometry);
    if (!png) return png.diagnostics();
    ++m_drawn;
    return m_stage.write(name, *png);
  }

  const runs::SummaryRuns& m_runs;
  const ReportStage& m_stage;
  std::string m_dir;
  SummaryData m_data;
  std::optional<media::StillCamera> m_camera;  ///< made when a run has no report
  int m_drawn = 0;
};

}  // namespace

core::Result<MadeSummary> make_summary(const runs::SummaryRuns& runs, const std::string& dir) {
  if (runs.variants.empty()) return core::error_at(dir, 0, 0, "no runs to summarise");
  auto stage = ReportStage::open_folder(dir);
  if (!stage) return stage.diagnostics();
  SummaryBuilder builder(runs, *stage, dir);
  for (Done (SummaryBuilder::*step)() :
       {&SummaryBuilder::variants, &SummaryBuilder::plots, &SummaryBuilder::runs, &SummaryBuilder::files,
        &SummaryBuilder::page})
    if (auto done = (builder.*step)(); !done) return done.diagnostics();
  auto index = stage->commit();
  if (!index) return index.diagnostics();
  return MadeSummary{*index, builder.drawn()};
}

}  // namespace adam::report
