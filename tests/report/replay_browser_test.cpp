// The replay page in real browsers (headless Chromium, WebGL through SwiftShader; Firefox
// on a virtual display, WebGL through llvmpipe): the page's self-test (#selftest) renders
// the robot, reads the pixels back, moves the time slider and renders again; the test
// checks what it saw and that the console stayed clean. A screenshot is left in the build
// folder for a person to look at.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <regex>
#include <sstream>

#include "report/quadruped_episode.h"
#include "report/replay.h"
#include "support/chromium.h"
#include "support/files.h"
#include "support/firefox.h"
#include "video/png.h"

namespace adam::report {
namespace {

namespace fs = std::filesystem;

// WebGL without a GPU: ANGLE on SwiftShader, opted into (Chromium warns on the fallback)
const char* const kWebGl = "--use-angle=swiftshader --enable-unsafe-swiftshader";

struct PageRun {
  nlohmann::json result;        ///< what #selftest holds, null when the page wrote nothing
  std::vector<std::string> console;  ///< the page's console lines that are not the driver's chatter
};

class ReplayInBrowser : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    episode = new testing::RecordedEpisode(testing::quadruped_episode());
    folder = fs::current_path() / "replay_browser";  // each test its own folder in it: ctest runs them at once
  }
  static void TearDownTestSuite() { delete episode; }
  void SetUp() override {
    chromium = testing::find_chromium();
    ASSERT_FALSE(chromium.empty()) << "chromium is not installed (Debian package 'chromium'; make test installs it)";
  }

  static fs::path write(const std::string& name) {
    fs::remove_all(folder / name);
    auto page = write_replay((folder / name).string(), episode->robot, episode->trajectory);
    EXPECT_TRUE(page.ok()) << core::format_all(page.diagnostics());
    return page.ok() ? fs::path(*page) : fs::path();
  }

  PageRun run(const fs::path& page, const std::string& log_name) {
    const std::string log = (page.parent_path() / log_name).string();
    const std::string dom = testing::run_chromium(chromium, "file://" + page.string() + "#selftest",
                                                  std::string(kWebGl) + " --window-size=960,600 --enable-logging=stderr "
                                                  "--v=0 --dump-dom", log);
    PageRun out;
    const std::regex pre("<pre id=\"selftest\">([^<]*)</pre>");
    std::smatch m;
    if (std::regex_search(dom, m, pre) && !m[1].str().empty()) {
      std::string text = m[1];
      for (const auto& [entity, c] : std::vector<std::pair<std::string, std::string>>{{"&quot;", "\""}, {"&lt;", "<"},
                                                                                      {"&gt;", ">"}, {"&amp;", "&"}})
        for (auto at = text.find(entity); at != std::string::npos; at = text.find(entity, at + c.size()))
          text.replace(at, entity.size(), c);
      out.result = nlohmann::json::parse(text, nullptr, false);
    }
    std::istringstream lines(testing::read_file(log));
    for (std::string line; std::getline(lines, line);) {
      const bool console = line.find(":CONSOLE") != std::string::npos || line.find("Uncaught") != std::string::npos;
      const bool chatter = line.find("GL Driver Message") != std::string::npos || line.find("adam-selftest") != std::string::npos;
      if (console && !chatter) out.console.push_back(line);
    }
    return out;
  }

  std::string chromium;
  static testing::RecordedEpisode* episode;
  static fs::path folder;
};

testing::RecordedEpisode* ReplayInBrowser::episode = nullptr;
fs::path ReplayInBrowser::folder;

// what the self-test saw, in either browser
void expect_robot_shown(const nlohmann::json& s, const testing::RecordedEpisode& episode) {
  const long pixels = s["width"].get<long>() * s["height"].get<long>();
  EXPECT_EQ(s["frames"].get<long>(), 441);
  EXPECT_EQ(s["cubes"].get<long>(), 22);
  // the robot covers a good part of the picture, drawn in the modules' greys
  EXPECT_GT(s["robot_before"].get<long>(), pixels / 50) << s.dump();
  EXPECT_GT(s["grey_before"].get<long>(), s["robot_before"].get<long>() / 2) << s.dump();
  EXPECT_GT(s["robot_after"].get<long>(), pixels / 50) << s.dump();
  // the background shows around it, and a later time looks different
  EXPECT_GT(s["background"].get<long>(), pixels / 10) << s.dump();
  EXPECT_LT(s["background"].get<long>(), pixels * 9 / 10) << s.dump();
  EXPECT_GT(s["changed"].get<long>(), pixels / 200) << s.dump();
  EXPECT_EQ(s["later_frame"].get<long>(), 330);  // round(0.75 x 441) - 1
  EXPECT_EQ(s["clock"].get<std::string>(), "t = 8.25 s");  // 330 / 40 fps
  EXPECT_TRUE(std::regex_match(s["distance"].get<std::string>(), std::regex("distance [0-9]+\\.[0-9]{3} m")));
  // pointing at cubes names their modules
  EXPECT_GE(s["picks"].get<long>(), 8) << s.dump();
  const std::string tip = s["tip"].get<std::string>();
  bool named = false;
  for (const auto& path : episode.trajectory.modules) named = named || tip.rfind(path + " (", 0) == 0;
  EXPECT_TRUE(named) << tip;
  EXPECT_TRUE(s["errors"].empty()) << s["errors"].dump();
}

TEST_F(ReplayInBrowser, ShowsTheRobotAndFollowsTheSlider) {
  const fs::path page = write("selftest");
  const PageRun r = run(page, "chromium.log");
  ASSERT_TRUE(r.result.is_object()) << "the page wrote no self-test result; console:\n"
                                    << (r.console.empty() ? "" : r.console.front());
  ASSERT_TRUE(r.result["ok"].get<bool>()) << r.result.dump();
  EXPECT_EQ(r.result["width"].get<long>(), 960);
  expect_robot_shown(r.result, *episode);
  for (const auto& line : r.console) ADD_FAILURE() << "console: " << line;
}

TEST_F(ReplayInBrowser, ABrokenScriptFails) {
  const fs::path page = write("broken");
  std::string js = testing::read_file(page.parent_path() / "replay.js");
  js.replace(js.find("var ncube"), 9, "var ncube = ;");
  testing::write_file(page.parent_path() / "replay.js", js);
  const PageRun r = run(page, "chromium.log");
  ASSERT_TRUE(r.result.is_object()) << "the page's own error handler wrote nothing";
  EXPECT_FALSE(r.result["ok"].get<bool>());
  // browsers mute the messages of file:// scripts ("Script error."); the console has it
  EXPECT_EQ(r.result["error"].get<std::string>().rfind("The replay failed: ", 0), 0u) << r.result.dump();
  bool uncaught = false;
  for (const auto& line : r.console) uncaught = uncaught || line.find("Uncaught SyntaxError") != std::string::npos;
  EXPECT_TRUE(uncaught);
}

TEST_F(ReplayInBrowser, Screenshot) {
  const fs::path page = write("screenshot");
  const fs::path png = page.parent_path() / "replay.png";
  fs::remove(png);
  testing::run_chromium(chromium, "file://" + page.string() + "#t=6", std::string(kWebGl) +
                                      " --window-size=1280,800 --screenshot='" + png.string() + "'");
  auto image = video::decode_png(testing::read_file(png));
  ASSERT_TRUE(image.ok()) << png;
  EXPECT_EQ(image->width, 1280);
  // not one colour: the ground, the robot and the controls
  std::map<int, int> colours;
  for (std::size_t i = 0; i + 2 < image->rgb.size(); i += 3 * 97)
    ++colours[(image->rgb[i] >> 4) << 8 | (image->rgb[i + 1] >> 4) << 4 | (image->rgb[i + 2] >> 4)];
  EXPECT_GT(colours.size(), 8u);
  std::cout << "screenshot: " << png.string() << "\n";
}


// the same self-test in Firefox, which prints the page's console on its stdout
// (`console.log: "adam-selftest {…}"`, a quoted string); a script that fails to load is
// caught by the page's own error handler, which logs it the same way
class ReplayInFirefox : public ReplayInBrowser {
 protected:
  void SetUp() override {
    firefox = testing::find_firefox();
    ASSERT_FALSE(firefox.empty()) << "firefox-esr or xvfb-run is not installed (make test installs them)";
  }
  // the self-test's result the page logged, null when it logged none; Firefox's stderr is
  // left in `log`
  nlohmann::json selftest(const fs::path& page) {
    log = (page.parent_path() / "firefox.log").string();
    const std::string out = testing::run_firefox(firefox, "file://" + page.string() + "#selftest", "adam-selftest", log);
    const auto at = out.find("\"adam-selftest ");
    if (at == std::string::npos) return nullptr;
    const nlohmann::json quoted = nlohmann::json::parse(out.substr(at, out.find('\n', at) - at), nullptr, false);
    if (!quoted.is_string()) return nullptr;
    return nlohmann::json::parse(quoted.get<std::string>().substr(std::string("adam-selftest ").size()), nullptr, false);
  }
  std::string firefox, log;
};

TEST_F(ReplayInFirefox, ShowsTheRobotAndFollowsTheSlider) {
  const nlohmann::json s = selftest(write("firefox"));
  ASSERT_TRUE(s.is_object()) << "the page logged no self-test result; Firefox said:\n" << testing::read_file(log);
  ASSERT_TRUE(s["ok"].get<bool>()) << s.dump();
  expect_robot_shown(s, *episode);  // with no error the page caught
}

TEST_F(ReplayInFirefox, ABrokenScriptIsReported) {
  const fs::path page = write("firefox_broken");
  std::string js = testing::read_file(page.parent_path() / "replay.js");
  js.replace(js.find("var ncube"), 9, "var ncube = ;");
  testing::write_file(page.parent_path() / "replay.js", js);
  const nlohmann::json s = selftest(page);
  ASSERT_TRUE(s.is_object()) << "the page logged no failure; Firefox said:\n" << testing::read_file(log);
  EXPECT_FALSE(s["ok"].get<bool>());
  EXPECT_EQ(s["error"].get<std::string>().rfind("The replay failed: ", 0), 0u) << s.dump();
}

}  // namespace
}  // namespace adam::report
