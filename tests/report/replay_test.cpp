// The replay folder: the episode script holds every frame, compactly and deterministically,
// the page loads only plain scripts beside it, and the three.js copies are Debian's.

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>

#include "report/quadruped_episode.h"
#include "report/replay.h"
#include "report/templates.h"
#include "support/files.h"
#include "support/synthetic_motion.h"

namespace adam::report {
namespace {

namespace fs = std::filesystem;

// the numbers of the JSON array `"key": [...]` in `script`
std::vector<double> array_of(const std::string& script, const std::string& key) {
  const auto at = script.find("\"" + key + "\": [");
  if (at == std::string::npos) return {};
  const auto open = script.find('[', at);
  const auto close = script.find(']', open);
  std::string body = script.substr(open + 1, close - open - 1);
  for (char& c : body)
    if (c == ',') c = ' ';
  std::istringstream in(body);
  std::vector<double> out;
  double v = 0.0;
  while (in >> v) out.push_back(v);
  return out;
}

TEST(EpisodeScript, HoldsEveryFrameAndModule) {
  const robot::Robot robot = testing::powered_chain(3);
  sim::Trajectory t = testing::synthetic_trajectory(robot, 2.0, 30.0, 0.5);
  t.modules = {"head", "mid", "tail"};
  auto script = episode_script(robot, t);
  ASSERT_TRUE(script.ok());
  EXPECT_NE(script->find("window.ADAM_EPISODE = {"), std::string::npos);
  EXPECT_NE(script->find("\"modules\": [\"head\", \"mid\", \"tail\"]"), std::string::npos);
  EXPECT_NE(script->find("\"kinds\": [\"powered\", \"powered\", \"powered\"]"), std::string::npos);
  EXPECT_NE(script->find("\"settle\": 0.5"), std::string::npos);
  const auto times = array_of(*script, "times");
  ASSERT_EQ(times.size(), t.frames.size());
  EXPECT_NEAR(times[31], t.frames[31].time, 1e-4);
  const auto poses = array_of(*script, "poses");
  ASSERT_EQ(poses.size(), t.frames.size() * 6 * 7);
  // frame 40, cube 5: its position to 5 significant digits and a unit quaternion
  const std::size_t i = (40 * 6 + 5) * 7;
  const core::Pose& p = t.frames[40].cubes[5];
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(poses[i + static_cast<std::size_t>(d)], p.position[d], 1e-4);
  const double norm = std::sqrt(poses[i + 3] * poses[i + 3] + poses[i + 4] * poses[i + 4] + poses[i + 5] * poses[i + 5] +
                                poses[i + 6] * poses[i + 6]);
  EXPECT_NEAR(norm, 1.0, 1e-4);
  const Eigen::Quaterniond q(poses[i + 6], poses[i + 3], poses[i + 4], poses[i + 5]);
  EXPECT_LT((q.normalized().toRotationMatrix() - p.rotation).norm(), 1e-3);
  const auto com = array_of(*script, "com");
  ASSERT_EQ(com.size(), t.frames.size() * 3);
  EXPECT_NEAR(com[3 * 50 + 1], t.frames[50].com.y(), 1e-4);
}

TEST(EpisodeScript, EscapesPathsAndFallsBackToDefaultNames) {
  const robot::Robot robot = testing::powered_chain(2);
  sim::Trajectory t = testing::synthetic_trajectory(robot, 0.2);
  auto plain = episode_script(robot, t);
  ASSERT_TRUE(plain.ok());
  EXPECT_NE(plain->find("\"modules\": [\"m0\", \"m1\"]"), std::string::npos);
  t.modules = {"a\"b\\c", "</script>"};
  auto escaped = episode_script(robot, t);
  ASSERT_TRUE(escaped.ok());
  EXPECT_NE(escaped->find("\"a\\\"b\\\\c\""), std::string::npos);
  EXPECT_EQ(escaped->find("</script"), std::string::npos);
}

TEST(EpisodeScript, RefusesFramesThatDoNotFitTheRobot) {
  const robot::Robot robot = testing::powered_chain(2);
  sim::Trajectory t = testing::synthetic_trajectory(robot, 0.2);
  t.frames[3].cubes.pop_back();
  auto script = episode_script(robot, t);
  ASSERT_FALSE(script.ok());
  EXPECT_NE(core::format_all(script.diagnostics()).find("frame 3 has 3 cubes, expected 4"), std::string::npos);
  EXPECT_FALSE(episode_script(robot, sim::Trajectory{}).ok());
}

TEST(Replay, WritesThePageItsScriptsAndDebiansThreeJs) {
  testing::TempDir dir;
  const fs::path root = dir.path();
  const robot::Robot robot = testing::powered_chain(2);
  const auto t = testing::synthetic_trajectory(robot, 1.0);
  auto page = write_replay((root / "dossier").string(), robot, t);
  ASSERT_TRUE(page.ok()) << core::format_all(page.diagnostics());
  EXPECT_EQ(*page, (root / "dossier" / "replay.html").string());
  for (const auto name : kReplayFiles) EXPECT_TRUE(fs::is_regular_file(root / "dossier" / name)) << name;
  EXPECT_EQ(testing::read_file(root / "dossier/three.min.js"),
            testing::read_file("/usr/share/javascript/three/build/three.min.js"));
  EXPECT_EQ(testing::read_file(root / "dossier/OrbitControls.js"),
            testing::read_file("/usr/share/javascript/three/examples/js/controls/OrbitControls.js"));
  EXPECT_EQ(testing::read_file(root / "dossier/replay.js"), template_text("replay.js"));
  // plain scripts in load order, nothing a file:// page may not do
  const std::string html = testing::read_file(root / "dossier/replay.html");
  std::vector<std::string> sources;
  const std::regex src("<script src=\"([^\"]+)\"></script>");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), src); it != std::sregex_iterator(); ++it)
    sources.push_back((*it)[1]);
  EXPECT_EQ(sources, (std::vector<std::string>{"three.min.js", "OrbitControls.js", "episode.js", "replay.js"}));
  EXPECT_EQ(html.find("type=\"module\""), std::string::npos);
  const std::string js = testing::read_file(root / "dossier/replay.js");
  for (const char* forbidden : {"fetch(", "XMLHttpRequest", "import "}) EXPECT_EQ(js.find(forbidden), std::string::npos);
}

TEST(Replay, RealEpisodeIsCompactAndDeterministic) {
  const auto episode = testing::quadruped_episode();
  ASSERT_EQ(episode.robot.modules.size(), 11u);
  ASSERT_EQ(episode.trajectory.frames.size(), 441u);
  auto a = episode_script(episode.robot, episode.trajectory);
  auto b = episode_script(episode.robot, episode.trajectory);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(*a, *b);
  EXPECT_LT(a->size(), 2'000'000u);
  EXPECT_NE(a->find("\"front_left.hip\""), std::string::npos);
  std::cout << "episode.js of the quadruped (11 modules, 441 frames): " << a->size() << " bytes\n";
}

}  // namespace
}  // namespace adam::report
