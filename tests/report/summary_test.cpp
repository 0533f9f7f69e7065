// The summary's pieces: the box plot draws every value, the line chart its bands, the page
// says what it compares and how, and make_summary writes a whole folder from real runs.

#include <gtest/gtest.h>

#include <filesystem>

#include "evo/evo_test_util.h"
#include "report/box_plot.h"
#include "report/line_chart.h"
#include "report/summary_builder.h"
#include "report/summary_page.h"
#include "report/templates.h"
#include "runs/experiment_folder.h"
#include "runs/run_session.h"
#include "stats/rank_test.h"
#include "support/files.h"
#include "support/xml_check.h"

namespace adam::report {
namespace {

namespace fs = std::filesystem;
using testing::XmlDocument;

TEST(BoxPlot, DrawsEveryValueOverItsBox) {
  BoxPlot p;
  p.title = "final";
  p.y_label = "m";
  p.groups = {{"a <b>", {0.1, 0.2, 0.2, 0.2, 0.5, 2.0}, "#123456"}, {"empty", {}, "#654321"}, {"c", {0.3}, "#000000"}};
  p.references = {{"caterpillar 0.5 m", 0.5, "#555", "4 2"}};
  const XmlDocument svg(draw_box_plot(p), "box.svg");
  ASSERT_TRUE(svg.ok()) << svg.error();
  EXPECT_EQ(svg.count("//*[local-name()='circle'][@class='point'][@data-label='a <b>']"), 6u) << "ties included";
  EXPECT_EQ(svg.count("//*[local-name()='circle'][@class='point'][@data-label='c']"), 1u);
  EXPECT_EQ(svg.count("//*[local-name()='rect'][@class='box']"), 2u) << "no box for no values";
  const auto texts = svg.values("//*[local-name()='text']");
  EXPECT_NE(std::find(texts.begin(), texts.end(), "a <b>"), texts.end());
  EXPECT_NE(std::find(texts.begin(), texts.end(), "6 runs"), texts.end());
  EXPECT_NE(std::find(texts.begin(), texts.end(), "caterpillar 0.5 m"), texts.end());
  // the six points sit at six different offsets across the box, so equal values stay apart
  const auto xs = svg.values("//*[local-name()='circle'][@class='point'][@data-label='a <b>']/@cx");
  EXPECT_EQ(std::set<std::string>(xs.begin(), xs.end()).size(), 6u);
}

TEST(BoxPlot, ALabelTooLongForItsPlaceIsCutBetweenLetters) {
  BoxPlot p;
  std::string long_label;
  for (int i = 0; i < 60; ++i) long_label += "\u00fc";  // two bytes each
  for (int i = 0; i < 6; ++i) p.groups.push_back({long_label, {1.0}, "#000"});
  const XmlDocument svg(draw_box_plot(p), "box.svg");
  ASSERT_TRUE(svg.ok()) << svg.error() << " (cut inside a letter?)";
  const auto texts = svg.values("//*[local-name()='text']");
  const auto cut = std::find_if(texts.begin(), texts.end(), [](const std::string& t) { return t.rfind("\u00fc", 0) == 0; });
  ASSERT_NE(cut, texts.end());
  EXPECT_LT(cut->size(), long_label.size());
  EXPECT_EQ(cut->substr(cut->size() - 3), "\u2026");
}

TEST(LineChart, ABandIsOnePolygonAlongBothBounds) {
  LineChart c;
  c.series.push_back({"mean", {0, 1, 2, 3}, {1, 2, 3, 4}, "#000", 2.0, false});
  c.bands.push_back({"interval", {0, 1, 2, 3}, {0.5, 1.5, NAN, 3.5}, {1.5, 2.5, 3.5, 9.0}, "#000", 0.2});
  const XmlDocument svg(draw_line_chart(c), "chart.svg");
  ASSERT_TRUE(svg.ok()) << svg.error();
  const auto points = svg.values("//*[local-name()='polygon'][@class='band']/@points");
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(std::count(points[0].begin(), points[0].end(), ','), 6) << "three points up and three back";
  const auto ticks = svg.values("//*[local-name()='text']");
  EXPECT_NE(std::find(ticks.begin(), ticks.end(), "10"), ticks.end()) << "the axis reaches the band's top, 9";
}

// a few runs made with the evo tests' fitness (no physics), as an experiment folder
std::string small_experiment(const std::string& dir) {
  const auto e = runs::parse_experiment(R"(name = "small"
seeds = 2
[base.evolution]
population = 6
iterations = 2
[[variant]]
name = "high"
[[variant]]
name = "low <1>"
evolution.crossover_rate = 0.0
evolution.mutation.grow_rate = 0.0
)",
                                        "small.toml");
  EXPECT_TRUE(e.ok()) << core::format_all(e.diagnostics());
  EXPECT_TRUE(runs::create_experiment_folder(dir, *e).ok());
  for (const auto seed : e->seeds)
    for (const auto& v : e->variants) {
      auto s = runs::RunSession::start(runs::experiment_run_dir(dir, v, seed), runs::run_config(v, seed), v.name);
      EXPECT_TRUE(s.ok());
      s->set_baselines({{"caterpillar", 0.4, ""}, {"quadruped", 0.2, ""}});
      evo::FunctionEvaluator evaluator(evo::testing::analytic_fitness, evo::one_part(evo::testing::analytic_fitness));
      while (!s->evolution().finished()) EXPECT_TRUE(s->step(evaluator).ok());
      EXPECT_TRUE(s->finish().ok());
    }
  return dir;
}

TEST(Summary, WritesTheWholeFolderFromItsRuns) {
  testing::TempDir tmp;
  const std::string dir = small_experiment(tmp / "small");
  const auto runs = runs::read_summary_runs({dir});
  ASSERT_TRUE(runs.ok()) << core::format_all(runs.diagnostics());
  const auto made = make_summary(*runs, dir + "/summary");
  ASSERT_TRUE(made.ok()) << core::format_all(made.diagnostics());
  EXPECT_EQ(made->index, dir + "/summary/index.html");
  EXPECT_EQ(made->drawn, 4) << "no run has a report: every still is drawn";
  for (const char* f : {"index.html", "style.css", "summary.csv", "curves.csv", "data/experiment.toml", "plots/curves.svg",
                        "plots/final.svg", "stills/1_high_seed1.png", "stills/2_low-1_seed2.png"})
    EXPECT_TRUE(fs::exists(dir + "/summary/" + f)) << f;
  EXPECT_EQ(testing::read_file(dir + "/summary/summary.csv"), runs::summary_csv(*runs, dir + "/summary"));

  const XmlDocument page(testing::read_file(dir + "/summary/index.html"), "index.html");
  ASSERT_TRUE(page.ok()) << page.error();
  // one comparison, its method stated; every winner's verdict not yet given
  EXPECT_EQ(page.count("//table[contains(@class,'tests')]/tbody/tr"), 1u);
  const auto row = page.values("//table[contains(@class,'tests')]/tbody/tr/td");
  ASSERT_EQ(row.size(), 11u);
  EXPECT_EQ(row[0], "high");
  EXPECT_EQ(row[1], "low <1>") << "escaped, and shown as written";
  std::vector<double> high, low;
  for (const auto& r : runs->variants[0].runs) high.push_back(r.best);
  for (const auto& r : runs->variants[1].runs) low.push_back(r.best);
  EXPECT_EQ(row[7], stats::method_name(stats::mann_whitney(high, low).method));
  EXPECT_EQ(page.count("//td[.='not verified']"), 4u);
  // every run's winner in the gallery, none linked: no run has a report
  EXPECT_EQ(page.count("//ol[contains(@class,'gallery')]/li"), 4u);
  EXPECT_EQ(page.count("//ol[contains(@class,'gallery')]//a"), 0u);
  for (const auto& src : page.values("//img/@src")) EXPECT_TRUE(fs::exists(dir + "/summary/" + src)) << src;
  const XmlDocument curves(testing::read_file(dir + "/summary/plots/curves.svg"), "curves.svg");
  EXPECT_EQ(curves.count("//*[local-name()='polygon'][@class='band']"), 2u);
  EXPECT_EQ(curves.count("//*[local-name()='polyline'][@class='series']"), 2u);

  // a run's report gives its still and the links to it and its movie
  const std::string run = dir + "/runs/high/seed-2";
  fs::create_directories(run + "/report/stills");
  testing::write_file(run + "/report/index.html", "<html/>");
  testing::write_file(run + "/report/best.mp4", "movie");
  fs::copy_file(dir + "/summary/stills/1_high_seed2.png", run + "/report/stills/fame_1.png");
  const auto again = make_summary(*runs, dir + "/summary");
  ASSERT_TRUE(again.ok()) << core::format_all(again.diagnostics());
  EXPECT_EQ(again->drawn, 3);
  const XmlDocument linked(testing::read_file(dir + "/summary/index.html"), "index.html");
  const auto hrefs = linked.values("//ol[contains(@class,'gallery')]//a/@href");
  EXPECT_EQ(hrefs, (std::vector<std::string>{"../runs/high/seed-2/report/index.html", "../runs/high/seed-2/report/index.html",
                                             "../runs/high/seed-2/report/best.mp4"}));
  EXPECT_FALSE(fs::exists(dir + "/.summary-partial"));
}

TEST(SummaryPage, SaysWhichVariantIsAheadAndHowSure) {
  SummaryData d;
  d.title = "t";
  d.variants = {{"a", "#000", {"evolution.crossover_rate = 0"}}, {"b", "#111", {}}};
  Comparison c;
  c.a = "a";
  c.b = "b";
  c.p = 0.0004;
  c.p_holm = 0.0004;
  c.a12 = 0.2;
  c.method = "exact";
  c.magnitude = "large";
  d.comparisons = {c};
  const auto html = render_summary_page(template_text("summary.html"), d);
  ASSERT_TRUE(html.ok());
  const XmlDocument page(*html, "page");
  ASSERT_TRUE(page.ok()) << page.error();
  const auto row = page.values("//table[contains(@class,'tests')]/tbody/tr/td");
  ASSERT_EQ(row.size(), 11u);
  EXPECT_EQ(row[5], "4.0e-04");
  EXPECT_EQ(row[10], "b") << "A12 below one half: the second variant is ahead";
  EXPECT_EQ(page.count("//table[contains(@class,'tests')]/tbody/tr[@class='best']"), 1u);
  EXPECT_EQ(page.values("//table[contains(@class,'variants')]/tbody/tr[2]/td[2]")[0], "the base, unchanged");
}

}  // namespace
}  // namespace adam::report
