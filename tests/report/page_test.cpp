// The page template filled with a run's data: well-formed, in the order a reader
// expects, with every user string shown as text and no field left empty.

#include "report/page.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "support/xml_check.h"

namespace adam::report {
namespace {

using testing::XmlDocument;

std::string read(const std::string& relative) {
  std::ifstream in(std::string(ADAM_SOURCE_DIR) + "/" + relative);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Picture pic(const std::string& src) { return {src, 640, 480, "a picture"}; }

ReportData sample() {
  ReportData d;
  d.run.name = "demo";
  d.run.seed = 7;
  d.run.config_text = "seed = 7\n[evolution]\npopulation = 8\n";
  d.run.version = "0.1.0";
  d.run.machine = "vm \u00b7 2 CPUs \u00b7 Linux";
  d.run.started = "2026-12-12T10:00:00Z";
  d.run.ended = "2026-12-12T10:00:12Z";
  d.run.wall_seconds = 11.7;
  d.run.evaluations = 2440;
  d.run.evaluations_per_second = 208.5;
  d.run.invalid_children = 88;
  d.run.failed_evaluations = 1;
  d.run.iterations = 60;
  d.run.iterations_planned = 60;
  d.run.population = 40;
  d.run.workers = 2;
  d.fitness_plot = pic("plots/fitness.svg");
  d.modules_plot = pic("plots/modules.svg");
  d.diversity_plot = pic("plots/diversity.svg");
  d.lineage_plot = pic("plots/lineage.svg");
  BestRobot& b = d.best;
  b.id = 1794;
  b.iteration_found = 44;
  b.fitness = 1.2657;
  b.movie = "best.mp4";
  b.movie_type = "video/mp4";
  b.poster = pic("frames/frame_0004.png");
  for (int i = 0; i < 8; ++i) b.filmstrip.push_back({pic("frames/frame_000" + std::to_string(i) + ".png"), 0.875 * i});
  b.path_plot = pic("plots/path.svg");
  b.script_text = "robot best_1794\nbody { module m0 powered }\n";
  b.script_file = "robots/best_1794.adam";
  b.stats.modules = 4;
  b.stats.mass = 1.2;
  b.episode.distance = 1.2657;
  b.episode.seconds = 6.0;
  d.baselines = {{"caterpillar", 0.339, "", 5, pic("stills/caterpillar.png"), "robots/caterpillar.adam"},
                 {"quadruped", 0.373, "", 10, pic("stills/quadruped.png"), "robots/quadruped.adam"}};
  for (int r = 1; r <= 5; ++r)
    d.hall_of_fame.push_back({r, static_cast<std::uint64_t>(100 + r), 1.3 - 0.1 * r, 10 * r, "mutation", 3,
                              pic("stills/fame_" + std::to_string(r) + ".png"),
                              "robots/fame_" + std::to_string(r) + ".adam",
                              r == 2 ? "fragile" : "robust", r == 2 ? 0.412 : 0.9, r == 2 ? "exact solver" : "seed 2",
                              "dossiers/" + std::to_string(100 + r) + "/index.html"});
  d.race = "race.mp4";
  d.lineage = {{1794, {1646}, evo::Operator::mutation, 44, 1.2657},
               {1646, {1343, 1591}, evo::Operator::crossover_mutation, 41, 1.18},
               {1343, {}, evo::Operator::random, 0, 0.2}};
  d.failures = {{3, 77, "a body moved faster than 50 m/s"}};
  d.failures_total = 1;
  d.downloads = {{"data/log.csv", "log.csv"}};
  d.stylesheet = "style.css";
  d.generated = "2026-12-12T10:01:00Z";
  d.generator = "adam 0.1.0";
  return d;
}

std::string render(const ReportData& d) {
  auto html = render_page(read("templates/report.html"), d);
  EXPECT_TRUE(html.ok()) << core::format_all(html.diagnostics());
  return html.ok() ? *html : std::string();
}

TEST(Page, IsWellFormedAndHasTheSectionsInOrder) {
  const std::string html = render(sample());
  XmlDocument doc(html, "index.html");
  ASSERT_TRUE(doc.ok()) << doc.error();
  EXPECT_EQ(doc.values("//section/@id"),
            (std::vector<std::string>{"summary", "progress", "best", "baselines", "fame", "lineage"}));
  EXPECT_EQ(html.find("{{"), std::string::npos);
}

TEST(Page, ShowsTheRunsFacts) {
  const std::string html = render(sample());
  XmlDocument doc(html);
  const auto terms = doc.values("//dl[@class='facts']//dt");
  for (const char* t : {"Task", "Seed", "Evaluations", "Evaluations per second", "Wall time", "Invalid children",
                        "Failed evaluations", "Started", "Ended", "Machine", "Version"})
    EXPECT_NE(std::find(terms.begin(), terms.end(), t), terms.end()) << t;
  EXPECT_EQ(doc.values("//details/pre").at(0), sample().run.config_text);
  EXPECT_NE(html.find("2026-12-12 10:00:12 UTC"), std::string::npos);
  EXPECT_NE(html.find("3.39\u00d7"), std::string::npos) << "1.266 m against the quadruped's 0.373 m";
}

TEST(Page, SaysHowManyRobotsWereVerifiedWhenTheRunDid) {
  const auto shows_it = [](const std::vector<std::string>& terms) {
    return std::find(terms.begin(), terms.end(), "Verified") != terms.end();
  };
  ReportData d = sample();  // verify_top 0
  EXPECT_FALSE(shows_it(XmlDocument(render(d)).values("//dl[@class='facts']//dt")));
  d.run.verify_top = 10;
  d.run.verified_robots = 122;
  const std::string html = render(d);
  EXPECT_TRUE(shows_it(XmlDocument(html).values("//dl[@class='facts']//dt")));
  EXPECT_NE(html.find("122 (5.0 %), the children that would rank among the 10 best and the members that climbed"), std::string::npos) << "122 of 2,440";
  EXPECT_EQ(html.find("of them fragile"), std::string::npos);
  d.run.fragile_robots = 31;
  EXPECT_NE(render(d).find(" episodes; 31 of them fragile, an episode too far from the nominal one, and scored 0"),
            std::string::npos);
}

TEST(Page, LinksEveryPictureAndFile) {
  XmlDocument doc(render(sample()));
  EXPECT_EQ(doc.count("//video/source[@src='best.mp4'][@type='video/mp4']"), 1u);
  EXPECT_EQ(doc.values("//video/@poster"), std::vector<std::string>{"frames/frame_0004.png"});
  EXPECT_EQ(doc.count("//figure[@class='filmstrip']//img"), 8u);
  EXPECT_EQ(doc.count("//section[@id='baselines']//img"), 2u);
  EXPECT_EQ(doc.count("//section[@id='fame']//li"), 5u);
  EXPECT_EQ(doc.count("//a[@href='robots/best_1794.adam']"), 1u);
  EXPECT_EQ(doc.count("//link[@rel='stylesheet'][@href='style.css']"), 1u);
  // each famous robot links its dossier; the race plays above them
  for (int r = 1; r <= 5; ++r)
    EXPECT_EQ(doc.count("//section[@id='fame']//li//a[@href='dossiers/" + std::to_string(100 + r) + "/index.html']"),
              1u);
  EXPECT_EQ(doc.count("//section[@id='fame']//video/source[@src='race.mp4']"), 1u);
  for (const auto& alt : doc.values("//img/@alt")) EXPECT_FALSE(alt.empty());
}

TEST(Page, EachFamousRobotShowsItsVerdictAndWorstRatio) {
  XmlDocument doc(render(sample()));
  const auto verdicts = doc.values("//section[@id='fame']//li/p[contains(@class,'verdict')]");
  ASSERT_EQ(verdicts.size(), 5u);
  EXPECT_EQ(verdicts[0], "robust \u00b7 worst ratio 0.90 (seed 2)");
  EXPECT_EQ(verdicts[1], "fragile \u00b7 worst ratio 0.41 (exact solver)");
  EXPECT_EQ(doc.count("//section[@id='fame']//p[@class='verdict fragile']"), 1u);
  // a run without verdicts (made before verification) shows none
  ReportData old = sample();
  for (auto& f : old.hall_of_fame) f.verdict.clear();
  EXPECT_EQ(XmlDocument(render(old)).count("//section[@id='fame']//p[contains(@class,'verdict')]"), 0u);
}

TEST(Page, ListsTheLineageNewestFirst) {
  XmlDocument doc(render(sample()));
  const auto ids = doc.values("//table[contains(@class,'lineage')]/tbody/tr/td[2]");
  EXPECT_EQ(ids, (std::vector<std::string>{"1794", "1646", "1343"}));
  EXPECT_EQ(doc.values("//table[contains(@class,'lineage')]/tbody/tr/td[6]").at(1), "1343 \u00d7 1591");
  EXPECT_EQ(doc.values("//table[contains(@class,'lineage')]/tbody/tr/td[4]").at(2), "random");
}

TEST(Page, UserStringsShowAsText) {
  ReportData d = sample();
  const std::string evil = "<script>alert('x')</script>";
  d.run.name = evil;
  d.run.machine = evil;
  d.baselines[0].name = evil;
  d.best.script_text = "# " + evil + "\nrobot r\n";
  d.failures[0].reason = evil;
  const std::string html = render(d);
  XmlDocument doc(html);
  ASSERT_TRUE(doc.ok()) << doc.error();
  EXPECT_EQ(doc.count("//script"), 0u);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(&apos;x&apos;)&lt;/script&gt;"), std::string::npos);
  EXPECT_EQ(doc.values("//h1/span[@class='name']"), std::vector<std::string>{evil});
}

TEST(Page, TheTemplateEscapesEverything) {
  const std::string page = read("templates/report.html");
  ASSERT_FALSE(page.empty());
  EXPECT_EQ(page.find("{{{"), std::string::npos) << "no unescaped variables";
  EXPECT_EQ(page.find("{{&"), std::string::npos) << "no unescaped variables";
}

TEST(Page, NoFieldIsLeftEmpty) {
  const std::string html = render(sample());
  for (const char* empty : {"<td></td>", "<dd></dd>", "<th></th>", "src=\"\"", "href=\"\"", "<h3></h3>",
                            "<span class=\"value\"></span>"})
    EXPECT_EQ(html.find(empty), std::string::npos) << empty;
}

TEST(Page, ABrokenTemplateIsADiagnostic) {
  const auto html = render_page("<p>{{#best}}unclosed</p>", sample());
  ASSERT_FALSE(html.ok());
  EXPECT_NE(core::format_all(html.diagnostics()).find("report template"), std::string::npos);
}

// a movie that fell back to VP9 (.webm) is announced as what it is, or browsers skip it
TEST(Page, EachMovieIsAnnouncedWithItsOwnType) {
  ReportData d = sample();
  d.timelapse = "timelapse.webm";
  d.race = "race.mp4";
  d.best.movie = "best.webm";
  d.best.movie_type = "video/webm";
  XmlDocument doc(render(d), "index.html");
  ASSERT_TRUE(doc.ok()) << doc.error();
  EXPECT_EQ(doc.values("//source[@src='timelapse.webm']/@type"), std::vector<std::string>{"video/webm"});
  EXPECT_EQ(doc.values("//source[@src='race.mp4']/@type"), std::vector<std::string>{"video/mp4"});
  EXPECT_EQ(doc.values("//source[@src='best.webm']/@type"), std::vector<std::string>{"video/webm"});
}

TEST(Page, TheTaskSaysWhatWasMeasured) {
  sim::Settings s;
  s.seconds = 6.0;
  s.settle = 1.0;
  const std::string t = task_text(s);
  EXPECT_NE(t.find("6 s"), std::string::npos);
  EXPECT_NE(t.find("1 s"), std::string::npos);
  EXPECT_NE(t.find("centre of mass"), std::string::npos);
}

}  // namespace
}  // namespace adam::report
