// The report in a real browser (headless Chromium): the movie loads and decodes, every
// picture shows, and a screenshot of the whole page is left in the build folder for a
// person to look at. A machine without Chromium fails these tests: `make test` installs it.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/chromium.h"
#include "support/report_run.h"
#include "support/xml_check.h"
#include "video/png.h"

namespace adam::app {
namespace {

namespace fs = std::filesystem;

// reports, once the page has loaded and the best robot's video has data (or failed, or 8 s passed),
// what the browser made of them
const char* const kProbe = R"(<script>
(function () {
  var video = document.querySelector('#best video');
  var loaded = false, done = false, failed = false;
  function finish() {
    if (done) return;
    done = true;
    var lines = ['video ' + video.readyState + ' ' + (video.error ? video.error.code : (failed ? -1 : 0)) + ' ' +
                 video.videoWidth + ' ' + video.videoHeight];
    for (var i = 0; i < document.images.length; ++i)
      lines.push('img ' + document.images[i].naturalWidth + ' ' + document.images[i].getAttribute('src'));
    lines.push('height ' + document.documentElement.scrollHeight);
    var pre = document.createElement('pre');
    pre.id = 'probe';
    pre.textContent = lines.join('\n');
    document.body.appendChild(pre);
  }
  function check() { if (loaded && (video.readyState >= 2 || video.error || failed)) finish(); }
  video.addEventListener('loadeddata', check);
  video.addEventListener('error', check);
  video.querySelector('source').addEventListener('error', function () { failed = true; check(); });
  window.addEventListener('load', function () { loaded = true; check(); setTimeout(finish, 8000); });
})();
</script>
)";

const char* const kWidth = "1280";  // px, the width of the screenshot

struct Probe {
  int ready_state = -1;
  int error = -1;
  int video_width = 0;
  std::vector<std::pair<int, std::string>> images;  ///< natural width, src
  int height = 0;
  std::string raw;
};

class ReportInBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    chromium = testing::find_chromium();
    ASSERT_FALSE(chromium.empty()) << "chromium is not installed (Debian package 'chromium'; make test installs it)";
    ASSERT_TRUE(testing::ensure_report_run()) << testing::report_run_log();
    report = fs::canonical(testing::report_run_dir() + "/report").string();
    char tmpl[] = "/tmp/adam_probe_XXXXXX";
    probe_dir = mkdtemp(tmpl);
  }
  void TearDown() override { fs::remove_all(probe_dir); }

  // the report's page with a <base> at the report's folder and the probe script, laid
  // out at the screenshot's width
  Probe probe() {
    std::string page = testing::read_file(report + "/index.html");
    const auto head = page.find("<head>");
    const auto body_end = page.rfind("</body>");
    EXPECT_NE(head, std::string::npos);
    EXPECT_NE(body_end, std::string::npos);
    page.insert(body_end, kProbe);
    page.insert(head + 6, "\n<base href=\"file://" + report + "/\" />");
    const std::string path = probe_dir + "/probe.html";
    std::ofstream(path) << page;

    Probe p;
    const std::string dom = testing::run_chromium(chromium, "file://" + path, std::string("--dump-dom --window-size=") + kWidth + ",900");
    const auto start = dom.find("<pre id=\"probe\">");
    const auto end = dom.find("</pre>", start);
    if (start == std::string::npos || end == std::string::npos) return p;
    p.raw = dom.substr(start + 16, end - start - 16);
    std::istringstream in(p.raw);
    std::string word;
    while (in >> word) {
      if (word == "video") in >> p.ready_state >> p.error >> p.video_width >> word;
      else if (word == "img") {
        int width = 0;
        std::string src;
        in >> width >> src;
        p.images.push_back({width, src});
      } else if (word == "height")
        in >> p.height;
    }
    return p;
  }

  std::string chromium, report, probe_dir;
};

TEST_F(ReportInBrowser, PlaysTheMovieAndShowsEveryPicture) {
  const Probe p = probe();
  ASSERT_FALSE(p.raw.empty()) << "the probe did not run";
  EXPECT_GE(p.ready_state, 2) << p.raw;
  EXPECT_EQ(p.error, 0) << p.raw;
  EXPECT_EQ(p.video_width, 640) << p.raw;
  testing::XmlDocument doc(testing::read_file(report + "/index.html"));
  EXPECT_EQ(p.images.size(), doc.count("//img")) << p.raw;
  EXPECT_EQ(p.images.size(), 23u) << "5 plots, 8 frames, 2 baselines, the 8 of the hall of fame";
  for (const auto& [width, src] : p.images) EXPECT_GT(width, 0) << src << " did not load";
}

TEST_F(ReportInBrowser, LeavesAScreenshotOfTheWholePage) {
  const Probe p = probe();
  ASSERT_GT(p.height, 2000) << p.raw;
  const std::string shot = (fs::path(ADAM_BINARY).parent_path() / "report_screenshot.png").string();
  fs::remove(shot);
  testing::run_chromium(chromium, "file://" + report + "/index.html",
                        "--window-size=" + std::string(kWidth) + "," + std::to_string(p.height) + " --screenshot='" + shot + "'");
  const auto png = video::decode_png(testing::read_file(shot));
  ASSERT_TRUE(png.ok()) << shot;
  EXPECT_EQ(png->width, 1280);
  EXPECT_EQ(png->height, p.height);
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
