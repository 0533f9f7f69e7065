// Races: robots in lanes that never overlap, ranked by how far they have come, filmed as
// long as the longest episode.

#include "media/race.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "script/script.h"
#include "support/synthetic_motion.h"
#include "support/video_probe.h"

namespace adam::media {
namespace {

namespace fs = std::filesystem;

robot::Robot load(const std::string& text) {
  auto loaded = script::load(text, "r");
  EXPECT_TRUE(loaded.ok()) << core::format_all(loaded.diagnostics());
  return loaded->robot;
}

// a straight chain along x and a cross, which reaches further sideways
std::vector<RaceEntry> two_entries(double seconds_a, double seconds_b) {
  std::vector<RaceEntry> entries;
  const robot::Robot chain = testing::powered_chain(4);
  const robot::Robot cross = load(
      "robot cross body { module hub rigid { P1 -> P0 : module l rigid  P2 -> P0 : module r rigid "
      "P5 -> P0 : module f powered } }");
  entries.push_back({chain, testing::synthetic_trajectory(chain, seconds_a, 30.0, 0.5, 0.2), "chain"});
  entries.push_back({cross, testing::synthetic_trajectory(cross, seconds_b, 30.0, 0.5, 0.4), "cross"});
  return entries;
}

// the least and greatest y any cube of entry i reaches in its lane
std::pair<double, double> reach(const RaceEntry& e, double lane) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const auto& f : e.trajectory.frames)
    for (const auto& c : f.cubes) {
      lo = std::min(lo, c.position.y() + lane - e.trajectory.edge);
      hi = std::max(hi, c.position.y() + lane + e.trajectory.edge);
    }
  return {lo, hi};
}

TEST(Race, LanesNeverOverlap) {
  const auto entries = two_entries(2.0, 2.0);
  const std::vector<double> lanes = race_lanes(entries);
  ASSERT_EQ(lanes.size(), 2u);
  const auto a = reach(entries[0], lanes[0]);
  const auto b = reach(entries[1], lanes[1]);
  EXPECT_LT(a.second, b.first) << "the first lane lies wholly on the -y side of the second";
  EXPECT_LT(b.first - a.second, 0.5) << "but not far from it";
  // the scene holds both robots, each at its lane
  const render::Scene scene = race_scene(entries, lanes, 1.0);
  ASSERT_EQ(scene.cubes.size(), 2 * (entries[0].robot.modules.size() + entries[1].robot.modules.size()));
  const std::size_t first = 2 * entries[0].robot.modules.size();
  for (std::size_t i = 0; i < scene.cubes.size(); ++i) {
    const double y = scene.cubes[i].pose.position.y();
    if (i < first)
      EXPECT_LE(y, a.second);
    else
      EXPECT_GE(y, b.first);
  }
}

TEST(Race, EveryRobotRunsAlongPlusX) {
  const robot::Robot chain = testing::powered_chain(3);
  // the synthetic robot heads 16.7 degrees left of +x and turns as it goes
  RaceEntry entry{chain, testing::synthetic_trajectory(chain, 2.0, 30.0, 0.5, 0.2), "chain"};
  const auto settled = [](const sim::Trajectory& t) {
    return std::find_if(t.frames.begin(), t.frames.end(), [&](const auto& f) { return f.time >= t.settle; })->com;
  };
  const core::Vec3 before = entry.trajectory.frames.back().com - settled(entry.trajectory);
  ASSERT_GT(std::abs(before.y()), 0.05);
  const RaceEntry turned = heading_along_x(entry);
  const core::Vec3 after = turned.trajectory.frames.back().com - settled(turned.trajectory);
  EXPECT_NEAR(after.y(), 0.0, 1e-12);
  EXPECT_NEAR(after.x(), std::hypot(before.x(), before.y()), 1e-12) << "the same distance, along +x";
  EXPECT_NEAR(after.z(), before.z(), 1e-12);
  // a rigid turn: the cubes keep their distances and their heights
  for (std::size_t k = 0; k < turned.trajectory.frames.size(); k += 7) {
    const auto& a = entry.trajectory.frames[k].cubes;
    const auto& b = turned.trajectory.frames[k].cubes;
    EXPECT_NEAR((b[0].position - b[3].position).norm(), (a[0].position - a[3].position).norm(), 1e-12);
    EXPECT_NEAR(b[2].position.z(), a[2].position.z(), 1e-12);
  }
  // a robot that goes nowhere is left as it is
  RaceEntry still{chain, testing::synthetic_trajectory(chain, 0.4, 30.0, 0.5, 0.2), "still"};
  EXPECT_EQ(heading_along_x(still).trajectory.frames.back().com, still.trajectory.frames.back().com);
}

TEST(Race, RanksGoToTheFarthest) {
  EXPECT_EQ(race_ranks({0.1, 0.5, 0.3}), (std::vector<int>{3, 1, 2}));
  EXPECT_EQ(race_ranks({0.2, 0.2}), (std::vector<int>{1, 2}));
  EXPECT_TRUE(race_ranks({}).empty());
}

class RaceMovie : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/adam_race_XXXXXX";
    dir = mkdtemp(tmpl);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string dir;
};

TEST_F(RaceMovie, LastsAsLongAsTheLongestEpisode) {
  MovieOptions options;
  options.width = 192;
  options.height = 144;
  options.frames_dir = dir + "/frames";
  options.still_times = {1.4};
  const auto movie = write_race(two_entries(1.0, 1.5), dir + "/race.mp4", options);
  ASSERT_TRUE(movie.ok()) << core::format_all(movie.diagnostics());
  EXPECT_EQ(movie->frames, 45);
  const auto info = testing::probe_movie(movie->path);
  ASSERT_TRUE(info.opened);
  EXPECT_EQ(info.frames, 45);
  EXPECT_EQ(movie->stills.size(), 1u);
}

TEST_F(RaceMovie, BadRacesFailAndWriteNothing) {
  EXPECT_FALSE(write_race({}, dir + "/race.mp4").ok());
  auto entries = two_entries(0.2, 0.2);
  entries[1].trajectory.frames[0].cubes.pop_back();  // a frame short of a cube
  const auto bad = write_race(entries, dir + "/race.mp4");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(core::format_all(bad.diagnostics()).find("cube poses"), std::string::npos);
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace adam::media
