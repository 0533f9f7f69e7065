// The summary of an experiment in a real browser (headless Chromium): it loads with no
// console message and no resource that fails, every picture shows, every local link
// resolves (to the runs' reports and movies where they have them), and a screenshot of the
// whole page is left in the build folder for a person to look at.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/chromium.h"
#include "support/run_folder.h"
#include "support/xml_check.h"
#include "video/png.h"

namespace adam::app {
namespace {

namespace fs = std::filesystem;
using namespace adam::testing;

const char* const kBase = "seed = 3\n[evolution]\npopulation = 4\niterations = 2\nworkers = 2\n[simulation]\nseconds = 1.0\nsettle = 0.5\n";
const char* const kExperiment = R"(name = "browsed"
seeds = 2
base = "base.toml"
[[variant]]
name = "crossover"
[[variant]]
name = "mutation <only>"
evolution.crossover_rate = 0.0
)";

// reports what the browser made of the page once it has loaded: the resources that
// failed, every picture's width, the stylesheet's effect and the page's height
const char* const kProbe = R"(<script>
(function () {
  var failed = [];
  window.addEventListener('error', function (e) {
    var t = e.target || {};
    failed.push((t.tagName || 'script') + ' ' + (t.src || t.href || e.message));
  }, true);
  window.addEventListener('load', function () {
    var lines = ['failed ' + failed.length];
    for (var i = 0; i < failed.length; ++i) lines.push('failure ' + failed[i]);
    for (var k = 0; k < document.images.length; ++k)
      lines.push('img ' + document.images[k].naturalWidth + ' ' + document.images[k].getAttribute('src'));
    lines.push('styled ' + (getComputedStyle(document.querySelector('.headline')).display === 'grid' ? 1 : 0));
    lines.push('height ' + document.documentElement.scrollHeight);
    var pre = document.createElement('pre');
    pre.id = 'probe';
    pre.textContent = lines.join('\n');
    document.body.appendChild(pre);
  });
})();
</script>
)";

// "%20" back to " "
std::string url_decoded(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size()) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// the page with the probe, laid out at the screenshot's width; what it reported
std::string probe(const std::string& chromium, const std::string& summary, const std::string& extra = "") {
  std::string page = read_file(summary + "/index.html");
  page.insert(page.rfind("</body>"), kProbe);
  write_file(summary + "/probe.html", page);  // beside the page, so that its relative links hold
  const std::string dom = run_chromium(chromium, "file://" + summary + "/probe.html", "--dump-dom --window-size=1280,900 " + extra,
                                       summary + "/../chromium.log");
  fs::remove(summary + "/probe.html");
  const auto start = dom.find("<pre id=\"probe\">");
  if (start == std::string::npos) return "";
  return dom.substr(start, dom.find("</pre>", start) - start);
}

// an experiment whose runs have no reports but one, so that the gallery has both kinds
// of card (ctest runs each test in a process of its own: one test makes it once)
class SummaryInBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    chromium = find_chromium();
    ASSERT_FALSE(chromium.empty()) << "chromium is not installed (Debian package 'chromium'; make test installs it)";
    write_file(tmp / "base.toml", kBase);
    write_file(tmp / "browsed.toml", kExperiment);
    ASSERT_EQ(run_adam({"experiment", tmp / "browsed.toml", "--out", tmp / "exp", "--quiet", "--no-report"}, tmp / "exp.log"), 0)
        << read_file(tmp / "exp.log");
    ASSERT_EQ(run_adam({"report", tmp / "exp/runs/crossover/seed-2"}, tmp / "report.log"), 0) << read_file(tmp / "report.log");
    ASSERT_EQ(run_adam({"summary", tmp / "exp"}, tmp / "summary.log"), 0) << read_file(tmp / "summary.log");
    summary = fs::canonical(tmp / "exp/summary").string();
  }

  std::string chromium, summary;
  TempDir tmp;
};

TEST_F(SummaryInBrowser, LoadsWithNoErrorShowsEveryPictureAndEveryLinkResolves) {
  const std::string probe = adam::app::probe(chromium, summary, "--enable-logging=stderr --v=0");
  ASSERT_FALSE(probe.empty()) << "the probe did not run";
  EXPECT_NE(probe.find("failed 0"), std::string::npos) << probe;
  EXPECT_NE(probe.find("styled 1"), std::string::npos) << "the stylesheet applies\n" << probe;
  std::istringstream lines(probe);
  int images = 0;
  for (std::string word; lines >> word;)
    if (word == "img") {
      int width = 0;
      std::string src;
      lines >> width >> src;
      ++images;
      EXPECT_GT(width, 0) << src << " did not load";
    }
  EXPECT_EQ(images, 2 + 4) << "two plots and the four winners";
  std::string console;
  std::istringstream chromium_log(read_file(summary + "/../chromium.log"));
  for (std::string line; std::getline(chromium_log, line);)
    if (line.find(":CONSOLE") != std::string::npos) console += line + "\n";
  EXPECT_EQ(console, "") << "the page's console";

  // every local link and source of the page is a file (or an anchor of the page)
  XmlDocument doc(read_file(summary + "/index.html"), "index.html");
  ASSERT_TRUE(doc.ok()) << doc.error();
  const auto ids = doc.values("//@id");
  int checked = 0;
  for (const auto& target : doc.values("//@href | //@src")) {
    SCOPED_TRACE(target);
    EXPECT_EQ(target.find("://"), std::string::npos) << "nothing from the network";
    if (target[0] == '#') {
      EXPECT_NE(std::find(ids.begin(), ids.end(), target.substr(1)), ids.end());
      continue;
    }
    EXPECT_TRUE(fs::is_regular_file(fs::path(summary) / url_decoded(target)));
    ++checked;
  }
  EXPECT_GT(checked, 10);
  // the run with a report is linked, to it and its movie; the others are not
  const auto links = doc.values("//ol[contains(@class,'gallery')]//a/@href");
  EXPECT_EQ(links, (std::vector<std::string>{"../runs/crossover/seed-2/report/index.html",
                                             "../runs/crossover/seed-2/report/index.html",
                                             "../runs/crossover/seed-2/report/best.mp4"}));

  // a screenshot of the whole page, for a person to look at
  const auto at = probe.find("height ");
  ASSERT_NE(at, std::string::npos) << probe;
  const int height = std::stoi(probe.substr(at + 7));
  ASSERT_GT(height, 2000);
  const std::string shot = (fs::path(ADAM_BINARY).parent_path() / "summary_screenshot.png").string();
  fs::remove(shot);
  run_chromium(chromium, "file://" + summary + "/index.html",
               "--window-size=1280," + std::to_string(height) + " --screenshot='" + shot + "'");
  const auto png = video::decode_png(read_file(shot));
  ASSERT_TRUE(png.ok()) << shot;
  EXPECT_EQ(png->width, 1280);
  // mostly white paper with dark text on it, not a blank or an error page
  long light = 0, dark = 0;
  for (std::size_t i = 0; i + 2 < png->rgb.size(); i += 3) {
    const int sum = png->rgb[i] + png->rgb[i + 1] + png->rgb[i + 2];
    light += sum > 700;
    dark += sum < 150;
  }
  const long total = static_cast<long>(png->rgb.size() / 3);
  EXPECT_GT(light, total / 3);
  EXPECT_GT(dark, total / 500);
}

}  // namespace
}  // namespace adam::app
