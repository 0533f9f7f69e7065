#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include "robot/assemble.h"
#include "script/script.h"
#include "sim/episode.h"
#include "support/files.h"

namespace adam::sim {
namespace {

namespace fs = std::filesystem;

robot::Robot load_robot(const std::string& text) {
  auto r = script::load(text, "test.adam");
  EXPECT_TRUE(r.ok()) << core::format_all(r.diagnostics());
  return r.ok() ? r->robot : robot::Robot{};
}

std::string example_text(const std::string& name) {
  return testing::read_file(testing::source_path("examples/" + name + ".adam"));
}

robot::Robot example(const std::string& name) { return load_robot(example_text(name)); }

bool same_bits(const Trajectory& a, const Trajectory& b) {
  if (a.frames.size() != b.frames.size()) return false;
  for (std::size_t f = 0; f < a.frames.size(); ++f) {
    const auto& x = a.frames[f];
    const auto& y = b.frames[f];
    if (x.time != y.time || x.cubes.size() != y.cubes.size()) return false;
    if (std::memcmp(x.com.data(), y.com.data(), sizeof(double) * 3) != 0) return false;
    for (std::size_t c = 0; c < x.cubes.size(); ++c) {
      if (std::memcmp(x.cubes[c].position.data(), y.cubes[c].position.data(), sizeof(double) * 3) != 0) return false;
      if (std::memcmp(x.cubes[c].rotation.data(), y.cubes[c].rotation.data(), sizeof(double) * 9) != 0) return false;
    }
  }
  return true;
}

TEST(Episode, RigidRobotAtRestStaysPut) {
  // an L-shaped rigid robot lying on the ground
  const auto robot = load_robot(R"(robot brick
body { module a rigid { P5 -> P0 : module b rigid { P6 -> P2 : module c rigid } } })");
  Trajectory t;
  const Recording rec{10};
  const auto r = simulate(robot, Settings{}, &rec, &t);
  EXPECT_EQ(r.stop, Stop::completed);
  const auto& first = t.frames.front().com;
  const auto& last = t.frames.back().com;
  EXPECT_LT((last - first).norm(), 1e-3) << (last - first).transpose();
  EXPECT_LT(r.distance, 1e-3);
  // neither sinks into the ground nor jitters on it
  double lowest = 1, highest_com = 0;
  for (const auto& f : t.frames) {
    for (const auto& c : f.cubes)
      for (const auto& p : robot::cube_corners(c, t.edge)) lowest = std::min(lowest, p.z());
    highest_com = std::max(highest_com, f.com.z());
  }
  EXPECT_GT(lowest, -1e-3);
  EXPECT_LT(highest_com - first.z(), 1e-4);
}

TEST(Episode, SameRobotTwiceIsBitIdentical) {
  const auto robot = example("quadruped");
  const Recording rec{30};
  Trajectory a, b;
  const auto ra = simulate(robot, Settings{}, &rec, &a);
  // another robot in between must not leave state behind
  simulate(example("snake"), Settings{});
  const auto rb = simulate(robot, Settings{}, &rec, &b);
  EXPECT_TRUE(same_bits(a, b));
  EXPECT_EQ(std::memcmp(&ra.fitness, &rb.fitness, sizeof(double)), 0);
  EXPECT_GT(a.frames.size(), 300u);
}

TEST(Episode, RecordingCoversTheWholeEpisode) {
  Settings s;
  s.settle = 1;
  s.seconds = 2;
  const Recording rec{40};  // a frame every 5 steps of 5 ms
  Trajectory t;
  simulate(example("caterpillar"), s, &rec, &t);
  EXPECT_EQ(t.frames.size(), 121u);  // 3 s at 40 fps, plus the first frame
  EXPECT_EQ(t.frames.front().time, 0.0);
  EXPECT_NEAR(t.frames.back().time, 3.0, 1e-9);
  EXPECT_EQ(t.frames.front().cubes.size(), 10u);
  EXPECT_EQ(t.settle, 1.0);
}

TEST(Episode, DistanceIsMeasuredFromTheEndOfSettling) {
  Settings s;
  s.seconds = 4;
  const auto r = simulate(example("caterpillar"), s);
  EXPECT_EQ(r.stop, Stop::completed);
  EXPECT_NEAR(r.distance, std::hypot(r.final_com.x() - r.start_com.x(), r.final_com.y() - r.start_com.y()), 1e-12);
  EXPECT_EQ(r.fitness, r.distance);
  EXPECT_DOUBLE_EQ(r.seconds, 4.0);
  EXPECT_GE(r.path_length, r.distance);
  EXPECT_NEAR(r.mean_speed, r.distance / 4, 1e-12);
  EXPECT_EQ(r.steps, std::lround((s.settle + s.seconds) / s.dt));
}

constexpr const char* kExamples[] = {"caterpillar", "quadruped", "snake", "star", "biped"};

// every hand-made example locomotes: 0.2 m or more in 10 s, in a steady direction, with
// its cubes no more than 2 mm into the ground and its hinges no more than 1 deg past a stop
TEST(Episode, EveryExampleWalks) {
  for (const char* name : kExamples) {
    SCOPED_TRACE(name);
    Trajectory t;
    const Recording rec{10};
    const auto r = simulate(example(name), Settings{}, &rec, &t);
    EXPECT_EQ(r.stop, Stop::completed) << r.reason;
    EXPECT_GE(r.distance, 0.2);
    // both halves of the timed phase go forward, in about the same direction
    const auto& start = r.start_com;
    const auto& mid = t.frames[t.frames.size() / 2 + 5].com;  // 1 s settle + 5 s
    const core::Vec3 a = (mid - start).cwiseProduct(core::Vec3(1, 1, 0));
    const core::Vec3 b = (r.final_com - mid).cwiseProduct(core::Vec3(1, 1, 0));
    EXPECT_GE(a.norm(), 0.08);
    EXPECT_GE(b.norm(), 0.08);
    EXPECT_GT(a.normalized().dot(b.normalized()), std::cos(core::deg_to_rad(45)));
    EXPECT_LE(r.max_sink, 0.002);
    EXPECT_LE(r.max_stop_excess, 1.0);
    RecordProperty(name, std::to_string(r.distance));
  }
}

// the defaults are converged: half the step changes no example's distance by 10 %
TEST(Episode, HalfTheStepChangesNoExampleByTenPercent) {
  for (const char* name : kExamples) {
    SCOPED_TRACE(name);
    Settings half;
    half.dt /= 2;
    const double d = simulate(example(name), Settings{}).distance;
    EXPECT_NEAR(simulate(example(name), half).distance, d, 0.1 * d);
  }
}

// a walker's direction is its control's: with the modules named by `suffix` (the knees of
// the quadruped, the ankles of the biped) half a period later it walks as far the other
// way, within `off` degrees
void expect_control_sends(const char* name, std::string_view suffix, double off) {
  SCOPED_TRACE(name);
  const auto loaded = script::load(example_text(name), name);
  ASSERT_TRUE(loaded.ok());
  const robot::Robot& forward = loaded->robot;
  robot::Robot backward = forward;
  for (std::size_t i = 0; i < backward.modules.size(); ++i)
    if (loaded->paths[i].ends_with(suffix)) backward.modules[i].phase = std::fmod(backward.modules[i].phase + 180, 360);
  const auto f = simulate(forward, Settings{});
  const auto b = simulate(backward, Settings{});
  const core::Vec3 df = f.final_com - f.start_com, db = b.final_com - b.start_com;
  EXPECT_GT(f.distance, 1.0);
  EXPECT_NEAR(b.distance, f.distance, 0.1 * f.distance);
  EXPECT_LT(df.normalized().dot(db.normalized()), std::cos(core::deg_to_rad(180 - off)));
}

TEST(Episode, QuadrupedWalksWhereItsControlSends) { expect_control_sends("quadruped", ".knee", 10); }

// the biped's shuffle drifts about 10 deg away from its pelvis's second cube whichever
// side it walks to (105 and -99 deg from +x)
TEST(Episode, BipedWalksWhereItsControlSends) { expect_control_sends("biped", ".ankle", 30); }

TEST(Episode, HugeGainsStopWithAReasonNotACrash) {
  Settings s;
  s.motor_stiffness = 100;
  s.motor_damping = 0.001;
  s.torque_limit = 100;
  s.speed_limit = 1000;
  s.dt = 0.02;
  const auto r = simulate(example("snake"), s);
  EXPECT_NE(r.stop, Stop::completed);
  EXPECT_FALSE(r.reason.empty());
  EXPECT_EQ(r.fitness, 0.0);
}

TEST(Episode, StopNames) {
  EXPECT_STREQ(stop_name(Stop::completed), "completed");
  EXPECT_STREQ(stop_name(Stop::too_fast), "too_fast");
}

}  // namespace
}  // namespace adam::sim
