// `adam report` on a real run: a self-contained folder whose every link resolves, whose
// page and plots parse, whose movie browsers play; and failures that keep what was there.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "app/commands.h"
#include "core/machine.h"
#include "runs/run_files.h"
#include "support/cli_run.h"
#include "support/mp4_boxes.h"
#include "support/report_run.h"
#include "support/video_probe.h"
#include "support/xml_check.h"
#include "video/png.h"

namespace adam::app {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::XmlDocument;

class ReportRun : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(testing::ensure_report_run()) << testing::report_run_log();
    dir = testing::report_run_dir();
    report = dir + "/report";
    html = read_file(report + "/index.html");
    record = nlohmann::json::parse(read_file(dir + "/run.json"));
  }
  void TearDown() override {
    for (const auto& c : copies) fs::remove_all(c);
  }
  // a copy of the run without its report, in a folder of its own that TearDown removes
  std::string copy_without_report() {
    char tmpl[] = "/tmp/adam_report_copy_XXXXXX";
    copies.push_back(mkdtemp(tmpl));
    const std::string copy = copies.back() + "/run";
    fs::copy(dir, copy, fs::copy_options::recursive);
    fs::remove_all(copy + "/report");
    return copy;
  }
  std::string dir, report, html;
  nlohmann::json record;
  std::vector<std::string> copies;
};

// every src, href and poster of the page, and any url(...) of the stylesheet
std::vector<std::string> references(const XmlDocument& doc, const std::string& css) {
  std::vector<std::string> out = doc.values("//@src | //@href | //@poster");
  const std::regex url(R"(url\(([^)]*)\)|@import)");
  for (std::sregex_iterator it(css.begin(), css.end(), url), end; it != end; ++it) out.push_back(it->str());
  return out;
}

TEST_F(ReportRun, EvolveWritesTheReportWhenTheRunEnds) {
  EXPECT_NE(testing::report_run_log().find("report: " + dir + "/report/index.html"), std::string::npos)
      << testing::report_run_log();
  EXPECT_FALSE(fs::exists(dir + "/.report-partial"));
  EXPECT_FALSE(fs::exists(dir + "/.report-old"));
  // the best robot scored again as the run scored it (the least of its robust episodes)
  // gets the fitness the run measured, so the report warns of nothing
  EXPECT_EQ(testing::report_run_log().find("warning"), std::string::npos) << testing::report_run_log();
}

TEST_F(ReportRun, EveryLocalLinkExistsAndNothingIsRemote) {
  XmlDocument doc(html, "index.html");
  ASSERT_TRUE(doc.ok()) << doc.error();
  const auto ids = doc.values("//@id");
  const auto refs = references(doc, read_file(report + "/style.css"));
  EXPECT_GE(refs.size(), 30u);
  const fs::path root = fs::canonical(report);
  for (const auto& ref : refs) {
    SCOPED_TRACE(ref);
    ASSERT_FALSE(ref.empty());
    EXPECT_EQ(ref.find("url("), std::string::npos) << "the stylesheet loads nothing";
    EXPECT_EQ(ref.find("@import"), std::string::npos);
    EXPECT_FALSE(std::regex_search(ref, std::regex("^[a-zA-Z][a-zA-Z0-9+.-]*:|^//"))) << "a URL with a scheme";
    if (ref[0] == '#') {
      EXPECT_NE(std::find(ids.begin(), ids.end(), ref.substr(1)), ids.end()) << "an anchor with no target";
      continue;
    }
    EXPECT_NE(ref[0], '/') << "an absolute path";
    const fs::path target = fs::weakly_canonical(root / ref);
    EXPECT_TRUE(fs::is_regular_file(target));
    EXPECT_GT(fs::is_regular_file(target) ? fs::file_size(target) : 0u, 0u);
    EXPECT_EQ(target.string().rfind(root.string() + "/", 0), 0u) << "a file outside the report's folder";
  }
}

TEST_F(ReportRun, ThePageAndItsPlotsParseAndThePlotsHaveData) {
  XmlDocument doc(html, "index.html");
  ASSERT_TRUE(doc.ok()) << doc.error();
  const int rows = record["iterations"].get<int>() + 1;  // iteration 0 included
  const auto plots = doc.values("//img[contains(@src, '.svg')]/@src");
  EXPECT_EQ(plots.size(), 5u);
  for (const auto& src : plots) {
    SCOPED_TRACE(src);
    XmlDocument svg(read_file(report + "/" + src), src);
    ASSERT_TRUE(svg.ok()) << svg.error();
    EXPECT_EQ(svg.count("/*[local-name()='svg']"), 1u);
    const auto series = svg.values("//*[local-name()='polyline'][@class='series']/@points");
    ASSERT_FALSE(series.empty());
    for (const auto& points : series) EXPECT_GE(testing::polyline_vertices(points), 1);
    if (src == "plots/fitness.svg") {
      ASSERT_EQ(series.size(), 3u);
      for (const auto& points : series) EXPECT_EQ(testing::polyline_vertices(points), rows);
    }
    if (src == "plots/path.svg") {
      int vertices = 0;
      for (const auto& points : series) vertices += testing::polyline_vertices(points);
      EXPECT_GE(vertices, 85) << "3 s at a frame every 7 steps of 5 ms (28.6 frames per second)";
    }
  }
}

TEST_F(ReportRun, TheMovieIsH264WithAPosterAndAFilmstrip) {
  XmlDocument doc(html);
  const auto sources = doc.values("//section[@id='best']//video/source/@src");
  ASSERT_EQ(sources.size(), 1u);
  EXPECT_EQ(doc.values("//section[@id='best']//video/source/@type"), std::vector<std::string>{"video/mp4"});
  // the hall of fame's race, H.264 that starts at once, as long as the episodes
  const auto race = doc.values("//section[@id='fame']//video/source/@src");
  ASSERT_EQ(race, std::vector<std::string>{"race.mp4"});
  const std::string race_boxes = testing::box_types(testing::mp4_top_level_boxes(report + "/race.mp4"));
  EXPECT_LT(race_boxes.find("moov"), race_boxes.find("mdat")) << race_boxes;
  EXPECT_EQ(testing::ffprobe_codec(report + "/race.mp4"), "h264");
  // the timelapse: each new best (at most 12) for 2 s of its timed phase at 30 fps
  const auto timelapse = doc.values("//section[@id='progress']//video/source/@src");
  ASSERT_EQ(timelapse, std::vector<std::string>{"timelapse.mp4"});
  std::size_t bests = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir + "/best")) ++bests;
  const auto lapse = testing::probe_movie(report + "/timelapse.mp4");
  ASSERT_TRUE(lapse.opened);
  EXPECT_EQ(lapse.frames, static_cast<int>(std::min<std::size_t>(bests, 12) * 60));
  const std::string lapse_boxes = testing::box_types(testing::mp4_top_level_boxes(report + "/timelapse.mp4"));
  EXPECT_LT(lapse_boxes.find("moov"), lapse_boxes.find("mdat")) << lapse_boxes;
  const std::string movie = report + "/" + sources[0];
  EXPECT_EQ(testing::ffprobe_codec(movie), "h264");
  const auto info = testing::probe_movie(movie);
  ASSERT_TRUE(info.opened);
  EXPECT_EQ(info.width, 640);
  EXPECT_EQ(info.height, 480);
  EXPECT_NEAR(info.frames, 90, 1) << "1 s of settling and 2 s timed, at 30 fps";
  EXPECT_GT(testing::mean_difference(info.first, info.last), 1.0) << "the robot moves";

  std::vector<std::string> pictures = doc.values("//video/@poster");
  for (const auto& src : doc.values("//figure[@class='filmstrip']//img/@src")) pictures.push_back(src);
  ASSERT_EQ(pictures.size(), 9u);
  for (const auto& src : pictures) {
    const auto png = video::decode_png(read_file(report + "/" + src));
    ASSERT_TRUE(png.ok()) << src;
    EXPECT_EQ(png->width, 640);
    EXPECT_EQ(png->height, 480);
  }
}

TEST_F(ReportRun, ShowsTheRunsRobots) {
  XmlDocument doc(html);
  // the best robot, its script and its line of mothers
  const std::string best = std::to_string(record["best"]["id"].get<int>());
  const auto lineage = doc.values("//table[contains(@class,'lineage')]/tbody/tr/td[2]");
  ASSERT_FALSE(lineage.empty());
  EXPECT_EQ(lineage.front(), best);
  const auto born = doc.values("//table[contains(@class,'lineage')]/tbody/tr/td[3]");
  const auto made_by = doc.values("//table[contains(@class,'lineage')]/tbody/tr/td[4]");
  EXPECT_TRUE(born.back() == "0" || made_by.back() == "replaced-invalid") << "the line ends where it started";
  const std::string script = read_file(report + "/robots/best_" + best + ".adam");
  EXPECT_NE(script.find("robot best_" + best), std::string::npos);
  EXPECT_EQ(doc.values("//figure[@class='script']/pre").at(0), script);

  // the hall of fame: the whole of hall_of_fame/, in order, each with a dossier
  std::vector<std::string> fame_files;
  for (const auto& e : fs::directory_iterator(dir + "/hall_of_fame")) fame_files.push_back(e.path().filename());
  std::sort(fame_files.begin(), fame_files.end());
  ASSERT_GT(fame_files.size(), 1u);
  static_assert(runs::kDossiersByDefault == runs::kHallOfFame, "the check below expects a dossier for each");
  const auto fame = doc.values("//section[@id='fame']//h3");
  ASSERT_EQ(fame.size(), fame_files.size());
  for (std::size_t i = 0; i < fame.size(); ++i) {
    const std::string id = std::to_string(std::stoi(fame_files[i].substr(fame_files[i].find("_id") + 3)));
    EXPECT_EQ(fame[i], "#" + std::to_string(i + 1) + " robot " + id);
    const std::size_t links = doc.count("//section[@id='fame']//li[" + std::to_string(i + 1) +
                                        "]//a[@href='dossiers/" + id + "/index.html']");
    EXPECT_EQ(links, 1u) << "robot " << id;
  }
  EXPECT_EQ(doc.count("//section[@id='fame']//img"), fame_files.size());

  // the baselines with the distances the run measured
  const auto distances = doc.values("//section[@id='baselines']//p[@class='big']");
  ASSERT_EQ(distances.size(), 2u);
  std::ostringstream caterpillar;
  caterpillar.precision(3);
  caterpillar << std::fixed << record["baselines"]["caterpillar"]["fitness"].get<double>() << " m";
  EXPECT_EQ(distances[0], caterpillar.str());
}

// a copy of the shared run, for tests that change it
class ReportCommand : public ReportRun {
 protected:
  void SetUp() override {
    ReportRun::SetUp();
    char tmpl[] = "/tmp/adam_report_XXXXXX";
    copy = std::string(mkdtemp(tmpl)) + "/run";
    fs::copy(dir, copy, fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(fs::path(copy).parent_path()); }
  // one dossier: the shared run's report has them all, and these tests are about the rest
  int report_of(const std::string& folder) {
    out.str("");
    err.str("");
    const char* argv[] = {"adam", "report", folder.c_str(), "--dossiers", "1"};
    return run_cli(5, argv, out, err);
  }
  std::string copy;
  std::ostringstream out, err;
};

TEST_F(ReportCommand, NamesWithMarkupShowAsText) {
  const std::string evil = "<script>alert(\"pwned\")</script>";
  nlohmann::json j = nlohmann::json::parse(read_file(copy + "/run.json"));
  j["config"] = evil;
  j["machine"]["hostname"] = evil;
  std::ofstream(copy + "/run.json") << j.dump(2);
  ASSERT_EQ(report_of(copy), kExitOk) << err.str();
  const std::string page = read_file(copy + "/report/index.html");
  XmlDocument doc(page);
  ASSERT_TRUE(doc.ok()) << doc.error();
  EXPECT_EQ(doc.count("//script"), 0u);
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_EQ(doc.values("//h1/span[@class='name']"), std::vector<std::string>{evil});
  EXPECT_NE(page.find("&lt;script&gt;alert(&quot;pwned&quot;)&lt;/script&gt;"), std::string::npos);
}

TEST_F(ReportCommand, RebuildingReplacesTheWholeFolder) {
  std::ofstream(copy + "/report/stale.txt") << "from an older report";
  ASSERT_EQ(report_of(copy), kExitOk) << err.str();
  EXPECT_NE(out.str().find("report: " + copy + "/report/index.html"), std::string::npos) << out.str();
  EXPECT_TRUE(fs::exists(copy + "/report/index.html"));
  EXPECT_FALSE(fs::exists(copy + "/report/stale.txt"));
  EXPECT_FALSE(fs::exists(copy + "/.report-partial"));
  EXPECT_FALSE(fs::exists(copy + "/.report-old"));
}

TEST_F(ReportCommand, AFailureKeepsThePreviousReportAndSaysWhy) {
  const std::string before = read_file(copy + "/report/index.html");
  std::ofstream(copy + "/checkpoint.bin", std::ios::trunc) << "not a checkpoint";
  EXPECT_EQ(report_of(copy), kExitInvalid);
  EXPECT_NE(err.str().find("checkpoint.bin"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("no report was written"), std::string::npos) << err.str();
  EXPECT_EQ(read_file(copy + "/report/index.html"), before);
  EXPECT_FALSE(fs::exists(copy + "/.report-partial"));
}

TEST_F(ReportCommand, AFolderThatIsNotARunFails) {
  EXPECT_EQ(report_of(copy + "/no-such-run"), kExitInvalid);
  EXPECT_NE(err.str().find("no-such-run"), std::string::npos) << err.str();
  fs::remove(copy + "/run.json");
  EXPECT_EQ(report_of(copy), kExitInvalid);
  EXPECT_NE(err.str().find("run.json: error: is missing"), std::string::npos) << err.str();
  const char* argv[] = {"adam", "report"};
  EXPECT_EQ(run_cli(2, argv, out, err), kExitUsage);
}

TEST_F(ReportRun, NoTimelapseLeavesItOut) {
  const std::string copy = copy_without_report();
  std::ostringstream out, err;
  ASSERT_EQ(run_report({copy, true}, out, err), kExitOk) << err.str();
  EXPECT_FALSE(fs::exists(copy + "/report/timelapse.mp4"));
  EXPECT_TRUE(fs::exists(copy + "/report/race.mp4"));
  EXPECT_EQ(XmlDocument(read_file(copy + "/report/index.html")).count("//section[@id='progress']//video"), 0u);
}

// what an experiment's runs get: the report without the hall of fame's films
TEST_F(ReportRun, NoDossiersLeavesOutTheDossiersAndTheRace) {
  const std::string copy = copy_without_report();
  std::ostringstream out, err;
  ASSERT_EQ(run_report({copy, true, 0}, out, err), kExitOk) << err.str();
  EXPECT_FALSE(fs::exists(copy + "/report/dossiers"));
  EXPECT_FALSE(fs::exists(copy + "/report/race.mp4"));
  EXPECT_TRUE(fs::exists(copy + "/report/best.mp4"));
  const XmlDocument page(read_file(copy + "/report/index.html"));
  EXPECT_EQ(page.count("//a[contains(@href, 'dossiers/')]"), 0u);
  EXPECT_GE(page.count("//section[@id='fame']//img"), 1u) << "the hall of fame is still shown, as stills";
}

// the dossiers a report makes in its worker processes are those `adam inspect` makes in
// its own process, file for file
TEST_F(ReportRun, DossiersFromTheWorkersAreThoseOfAdamInspect) {
  const std::string copy = copy_without_report();
  std::ostringstream out, err;
  ASSERT_EQ(run_report({copy, true, 2}, out, err), kExitOk) << err.str();
  if (core::processor_count() > 1) {
    EXPECT_NE(out.str().find("2 dossiers in " + std::to_string(core::processor_count()) + " worker processes"),
              std::string::npos)
        << out.str();
  }
  const XmlDocument page(read_file(copy + "/report/index.html"));
  const auto links = page.values("//section[@id='fame']//a[contains(@href, 'dossiers/')]/@href");
  ASSERT_EQ(links.size(), 2u);
  EXPECT_TRUE(fs::exists(copy + "/report/race.mp4"));
  for (const std::string& link : links) {
    const std::string id = link.substr(9, link.find('/', 9) - 9);
    const std::string alone = copies.back() + "/alone_" + id;
    const auto inspected = testing::run_cli({"inspect", copy, "--id", id, "--out", alone});
    ASSERT_EQ(inspected.code, kExitOk) << inspected.err;
    const std::string made = copy + "/report/dossiers/" + id;
    for (const char* file : {"trajectory.csv", "robot.adam", "episode.js", "gait.svg"})
      EXPECT_EQ(read_file(made + "/" + file), read_file(alone + "/" + file)) << id << " " << file;
    for (const char* movie : {"views.mp4", "chase.mp4", "side.mp4", "top.mp4"})
      EXPECT_GT(fs::file_size(made + "/" + movie), 10000u) << id << " " << movie;
  }
}

TEST_F(ReportCommand, DossiersOutOfRangeAreAUsageError) {
  const auto many = testing::run_cli({"report", copy, "--dossiers", "11"});
  EXPECT_EQ(many.code, 2);
  EXPECT_NE(many.err.find("--dossiers"), std::string::npos) << many.err;
  const auto both = testing::run_cli({"report", copy, "--dossiers", "3", "--no-dossiers"});
  EXPECT_EQ(both.code, 2);
  EXPECT_NE(both.err.find("excludes"), std::string::npos) << both.err;
}

}  // namespace
}  // namespace adam::app
