// `adam inspect`: the dossier of a script and of a robot of a run. A self-contained folder
// whose every link resolves, whose movies start at once, whose numbers are the episode's,
// which headless Chromium opens from file:// without a console error; and clear failures.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "support/chromium.h"
#include "support/cli_run.h"
#include "support/mp4_boxes.h"
#include "support/video_probe.h"
#include "support/report_run.h"
#include "support/xml_check.h"

namespace adam::app {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::XmlDocument;

const std::string kCaterpillar = std::string(ADAM_SOURCE_DIR) + "/examples/caterpillar.adam";

class Inspect : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/adam_inspect_XXXXXX";
    dir = mkdtemp(tmpl);
    config = dir + "/short.toml";
    std::ofstream(config) << "[simulation]\nseconds = 2.0\n";
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string dir, config;
};

// every src and href of the page that is not an anchor
std::vector<std::string> references(const XmlDocument& doc) {
  std::vector<std::string> out;
  for (const auto& ref : doc.values("//@src | //@href"))
    if (!ref.starts_with("#")) out.push_back(ref);
  return out;
}

void expect_self_contained(const std::string& folder) {
  const std::string html = read_file(folder + "/index.html");
  XmlDocument doc(html, "index.html");
  ASSERT_TRUE(doc.ok()) << doc.error();
  const auto refs = references(doc);
  EXPECT_GE(refs.size(), 10u);
  for (const auto& ref : refs) {
    EXPECT_EQ(ref.find("://"), std::string::npos) << ref;
    EXPECT_TRUE(fs::is_regular_file(folder + "/" + ref)) << ref;
  }
  for (const char* movie : {"views.mp4", "chase.mp4", "side.mp4", "top.mp4"}) {
    EXPECT_EQ(doc.values(std::string("//source[@src='") + movie + "']/@type"), std::vector<std::string>{"video/mp4"})
        << movie;
    const std::string boxes = testing::box_types(testing::mp4_top_level_boxes(folder + "/" + movie));
    ASSERT_NE(boxes.find("moov"), std::string::npos) << movie << ": " << boxes;
    EXPECT_LT(boxes.find("moov"), boxes.find("mdat")) << movie << ": " << boxes;
    // 480x360 at 25 fps: every second frame of the 50 fps recording
    const auto info = testing::probe_movie(folder + "/" + movie);
    ASSERT_TRUE(info.opened) << movie;
    EXPECT_EQ(info.width, 480) << movie;
    EXPECT_EQ(info.height, 360) << movie;
    EXPECT_NEAR(info.fps, 25.0, 0.01) << movie;
  }
}

TEST_F(Inspect, AScriptGetsAWholeDossier) {
  const std::string out = dir + "/dossier";
  const auto run = testing::run_cli({"inspect", kCaterpillar, "--config", config, "--out", out});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("dossier: " + out + "/index.html"), std::string::npos) << run.out;
  for (const char* file : {"index.html", "style.css", "replay.html", "replay.js", "episode.js", "three.min.js",
                           "OrbitControls.js", "gait.svg", "joints.svg", "trajectory.csv", "robot.adam"})
    EXPECT_TRUE(fs::is_regular_file(out + "/" + file)) << file;
  expect_self_contained(out);
  EXPECT_EQ(read_file(out + "/robot.adam"), read_file(kCaterpillar));
  EXPECT_FALSE(fs::exists(dir + "/.dossier-partial"));

  // the numbers are those of `adam simulate` under the same settings
  const auto simulated = testing::run_cli({"simulate", kCaterpillar, "--config", config});
  ASSERT_EQ(simulated.code, 0) << simulated.err;
  const std::smatch distance = [&] {
    std::smatch m;
    std::regex_search(simulated.out, m, std::regex(R"(: ([0-9.]+) m in)"));
    return m;
  }();
  ASSERT_EQ(distance.size(), 2u) << simulated.out;
  XmlDocument doc(read_file(out + "/index.html"), "index.html");
  const auto numbers = doc.values("//section[@id='numbers']//dd");
  ASSERT_FALSE(numbers.empty());
  EXPECT_EQ(numbers.front().rfind(distance[1].str() + " m in 2.00 s", 0), 0u) << numbers.front();
  const auto verdict = doc.values("//section[@id='numbers']/p");
  ASSERT_FALSE(verdict.empty());
  EXPECT_NE(verdict.front().find("measured for this dossier"), std::string::npos) << verdict.front();
  EXPECT_GE(doc.count("//section[@id='numbers']//table//tr"), 4u);  // the verification's conditions
  // the module table names the script's modules
  EXPECT_EQ(doc.count("//section[@id='script']//tbody/tr"), 5u);
}

TEST_F(Inspect, ChromiumOpensTheDossierWithoutAConsoleError) {
  const std::string out = dir + "/dossier";
  ASSERT_EQ(testing::run_cli({"inspect", kCaterpillar, "--config", config, "--out", out}).code, 0);
  const std::string chromium = testing::find_chromium();
  ASSERT_FALSE(chromium.empty()) << "chromium is not installed (make test installs it)";
  const std::string log = dir + "/chromium.log";
  const std::string dom =
      testing::run_chromium(chromium, "file://" + out + "/index.html",
                            "--use-angle=swiftshader --enable-unsafe-swiftshader --enable-logging=stderr --v=0 "
                            "--dump-dom --window-size=1280,900",
                            log);
  EXPECT_NE(dom.find("Robot <span class=\"name\">caterpillar</span>"), std::string::npos) << dom.substr(0, 400);
  EXPECT_NE(dom.find("<iframe class=\"replay\" src=\"replay.html\""), std::string::npos);
  std::ifstream in(log);
  for (std::string line; std::getline(in, line);)
    if (line.find("CONSOLE") != std::string::npos && line.find("GL Driver Message") == std::string::npos)
      ADD_FAILURE() << line;
}

TEST_F(Inspect, ARobotOfARunShowsWhereItComesFrom) {
  ASSERT_TRUE(testing::ensure_report_run()) << testing::report_run_log();
  const std::string out = dir + "/best";
  const auto run = testing::run_cli({"inspect", testing::report_run_dir(), "--best", "--out", out});
  ASSERT_EQ(run.code, 0) << run.err;
  expect_self_contained(out);
  XmlDocument doc(read_file(out + "/index.html"), "index.html");
  // named as hall_of_fame/ names it, not by the genotype's placeholder
  const auto name = doc.values("//h1/span[@class='name']");
  ASSERT_EQ(name.size(), 1u);
  EXPECT_TRUE(name[0].starts_with("fame_")) << name[0];
  EXPECT_NE(read_file(out + "/robot.adam").find("robot " + name[0] + "\n"), std::string::npos);
  const auto origin = doc.values("//section[@id='numbers']//dl[2]//dt");
  EXPECT_NE(std::find(origin.begin(), origin.end(), "Born in iteration"), origin.end());
  EXPECT_NE(std::find(origin.begin(), origin.end(), "Mother"), origin.end());
  const auto verdict = doc.values("//section[@id='numbers']/p");
  ASSERT_FALSE(verdict.empty());
  EXPECT_NE(verdict.front().find("recorded by the run"), std::string::npos) << verdict.front();

  const auto missing = testing::run_cli({"inspect", testing::report_run_dir(), "--id", "999999", "--out", out});
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("the run holds no robot 999999"), std::string::npos) << missing.err;
  EXPECT_TRUE(fs::is_regular_file(out + "/index.html")) << "a failed dossier keeps the previous one";
}

TEST_F(Inspect, BadRequestsSayWhatIsWrong) {
  const auto id = testing::run_cli({"inspect", kCaterpillar, "--id", "3"});
  EXPECT_EQ(id.code, 2);
  EXPECT_NE(id.err.find("--id and --best choose a robot of a run folder"), std::string::npos) << id.err;
  std::ofstream(dir + "/broken.adam") << "robot r { module a { kind = wobbly } }\n";
  const auto broken = testing::run_cli({"inspect", dir + "/broken.adam", "--out", dir + "/d"});
  EXPECT_EQ(broken.code, 1);
  EXPECT_NE(broken.err.find("broken.adam:1:"), std::string::npos) << broken.err;
  EXPECT_FALSE(fs::exists(dir + "/d"));
}

TEST_F(Inspect, OutNeverReplacesAnInputOrAFolderThatIsNoDossier) {
  const std::string script = dir + "/robot.adam";
  fs::copy_file(kCaterpillar, script);
  const auto onto_script = testing::run_cli({"inspect", script, "--config", config, "--out", script});
  EXPECT_EQ(onto_script.code, 1);
  EXPECT_NE(onto_script.err.find("which the dossier would replace"), std::string::npos) << onto_script.err;
  const auto around_script = testing::run_cli({"inspect", script, "--config", config, "--out", dir});
  EXPECT_EQ(around_script.code, 1);
  EXPECT_EQ(read_file(script), read_file(kCaterpillar));
  fs::create_directories(dir + "/papers");
  std::ofstream(dir + "/papers/notes.txt") << "keep me\n";
  const auto onto_folder = testing::run_cli({"inspect", script, "--config", config, "--out", dir + "/papers"});
  EXPECT_EQ(onto_folder.code, 1);
  EXPECT_NE(onto_folder.err.find("is not a dossier"), std::string::npos) << onto_folder.err;
  EXPECT_TRUE(fs::exists(dir + "/papers/notes.txt"));
  // an earlier dossier is replaced
  ASSERT_EQ(testing::run_cli({"inspect", script, "--config", config, "--out", dir + "/d"}).code, 0);
  EXPECT_EQ(testing::run_cli({"inspect", script, "--config", config, "--out", dir + "/d"}).code, 0);
}

}  // namespace
}  // namespace adam::app
