// What the recorder keeps of an episode: frames on an even grid, hinge samples, ground
// contacts, penetration, module paths (also in stop reasons).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/math.h"
#include "script/script.h"
#include "sim/controller.h"
#include "sim/episode.h"
#include "support/files.h"

namespace adam::sim {
namespace {

script::Loaded load(const std::string& text) {
  auto r = script::load(text, "test.adam");
  EXPECT_TRUE(r.ok()) << core::format_all(r.diagnostics());
  return r.ok() ? std::move(r).value() : script::Loaded{};
}

TEST(Recorder, FramesEveryNStepsOnAnEvenGrid) {
  EXPECT_EQ(frame_stride(30, 0.005), 7);  // 200 / 30 = 6.67
  EXPECT_EQ(frame_stride(40, 0.005), 5);
  EXPECT_EQ(frame_stride(1000, 0.005), 1);  // never faster than the physics
  EXPECT_NEAR(recorded_fps(30, 0.005), 200.0 / 7, 1e-9);
  EXPECT_NEAR(recorded_fps(1000, 0.005), 200.0, 1e-9);
  EXPECT_NEAR(recorded_fps(40, 0.005), 40.0, 1e-9);

  Settings s;
  s.seconds = 2;
  const Recording rec{30};
  Trajectory t;
  simulate(load("robot one body { module a rigid }").robot, s, &rec, &t);
  EXPECT_NEAR(t.fps, 200.0 / 7, 1e-9);
  EXPECT_EQ(t.dt, s.dt);
  EXPECT_EQ(t.frames.size(), 600u / 7 + 1);  // 600 steps, a frame every 7 and the first
  for (std::size_t k = 0; k < t.frames.size(); ++k)
    EXPECT_NEAR(t.frames[k].time, static_cast<double>(k) / t.fps, 1e-12) << k;
}

TEST(Recorder, HingeSamplesForPoweredAndElasticModulesOnly) {
  // rigid, powered, elastic, powered
  const auto loaded = load(R"(robot mixed
body { module a rigid { P5 -> P0 : module b powered { P5 -> P0 : module c elastic angle 20 {
  P5 -> P0 : module d powered } } } }
control { default amplitude 30 frequency 1 })");
  Settings s;
  s.settle = 0.5;
  s.seconds = 1;
  const Recording rec{40};
  Trajectory t;
  simulate(loaded.robot, s, &rec, &t, &loaded.paths);
  EXPECT_EQ(t.hinge_modules, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(t.modules, loaded.paths);
  EXPECT_NEAR(t.total_mass, 8 * s.cube_mass, 1e-9);
  EXPECT_EQ(t.gravity, s.gravity);
  ASSERT_FALSE(t.frames.empty());
  double last_work = 0;
  for (const auto& f : t.frames) {
    ASSERT_EQ(f.hinges.size(), 3u);
    // the elastic hinge is pulled toward its initial angle; the powered ones follow the oscillator
    EXPECT_NEAR(f.hinges[1].target, 20.0, 1e-9);
    const HingeControl b{robot::Kind::powered, 0, core::deg_to_rad(30), 1, 0};
    // the sample at a frame is that of the step that ended there, which began dt earlier
    if (f.time > 0) {
      EXPECT_NEAR(f.hinges[0].target, core::rad_to_deg(target_angle(b, f.time - s.dt - s.settle)), 1e-9);
    }
    for (const auto& h : f.hinges) {
      EXPECT_LE(std::fabs(h.torque), std::max(s.torque_limit, 1.0));
      EXPECT_LE(std::fabs(h.angle), 91.0);
    }
    // the work only grows
    EXPECT_GE(f.hinges[0].positive_work, last_work);
    last_work = f.hinges[0].positive_work;
  }
  EXPECT_GT(last_work, 0.0);
  EXPECT_EQ(t.frames.front().hinges[0].torque, 0.0);  // no step yet
  // a moving powered hinge turns: its rate is not always 0 and its torque not either
  double most_rate = 0, most_torque = 0;
  for (const auto& f : t.frames) {
    most_rate = std::max(most_rate, std::fabs(f.hinges[0].rate));
    most_torque = std::max(most_torque, std::fabs(f.hinges[0].torque));
  }
  EXPECT_GT(most_rate, 10.0);
  EXPECT_GT(most_torque, 0.01);
}

TEST(Recorder, ARestingModuleTouchesTheGroundWithBothCubes) {
  Settings s;
  s.settle = 0.5;
  s.seconds = 1;
  const Recording rec{20};
  Trajectory t;
  simulate(load("robot one body { module a rigid }").robot, s, &rec, &t);
  EXPECT_TRUE(t.hinge_modules.empty());
  EXPECT_EQ(t.modules, (std::vector<std::string>{"m0"}));
  EXPECT_TRUE(t.frames.front().ground_contacts.empty());  // nothing has pushed yet
  for (std::size_t k = 1; k < t.frames.size(); ++k) {
    EXPECT_EQ(t.frames[k].ground_contacts, (std::vector<int>{0, 1})) << k;
    EXPECT_TRUE(t.frames[k].hinges.empty());
    EXPECT_GE(t.frames[k].penetration, 0.0);
    EXPECT_LT(t.frames[k].penetration, 0.002);
  }
  EXPECT_GT(t.frames.back().penetration, 0.0);  // the soft contacts hold a cube a hair deep
}

TEST(Recorder, ACubeInTheAirTouchesNothing) {
  // a module standing on end: cube A on the ground, B on top of it
  Settings s;
  s.settle = 0.2;
  s.seconds = 0.3;
  const Recording rec{20};
  Trajectory t;
  const auto loaded = load("robot r body { module a rigid { P4 -> P0 : module b rigid } }");
  simulate(loaded.robot, s, &rec, &t);
  ASSERT_EQ(t.frames.back().cubes.size(), 4u);
  EXPECT_EQ(t.frames.back().ground_contacts.size(), 1u);
  for (std::size_t c = 0; c < 4; ++c) {
    const bool low = t.frames.back().cubes[c].position.z() < 0.05;
    const auto& on = t.frames.back().ground_contacts;
    EXPECT_EQ(std::find(on.begin(), on.end(), static_cast<int>(c)) != on.end(), low) << c;
  }
}

TEST(Recorder, StopReasonsNameTheModuleByItsPath) {
  auto loaded = load(R"(robot r body { module base rigid { P5 -> P0 : module s9 powered } }
control { s9 amplitude 10 frequency 1 })");
  loaded.robot.modules[1].frequency = 5e307;  // as a checkpoint may hold
  Settings s;
  s.settle = 0.1;
  s.seconds = 0.1;
  EXPECT_EQ(simulate(loaded.robot, s, nullptr, nullptr, &loaded.paths).reason,
            "the hinge of module s9 would be driven to a non-finite angle");
  // paths that are not one per module are not used
  const std::vector<std::string> wrong{"x"};
  EXPECT_EQ(simulate(loaded.robot, s, nullptr, nullptr, &wrong).reason,
            "the hinge of module m1 would be driven to a non-finite angle");
  // gains far too high for the step drive a hinge past its stops
  auto chain = load(R"(robot r body { module base powered { P5 -> P0 : module s9 powered {
  P5 -> P0 : module tip powered } } }
control { default amplitude 60 frequency 3 })");
  Settings wild;
  wild.motor_stiffness = 100;
  wild.motor_damping = 0.001;
  wild.torque_limit = 100;
  wild.speed_limit = 1000;
  wild.dt = 0.02;
  const EpisodeResult r = simulate(chain.robot, wild, nullptr, nullptr, &chain.paths);
  ASSERT_EQ(r.stop, Stop::past_stops) << r.reason;
  EXPECT_NE(r.reason.find("the hinge of module "), std::string::npos);
  EXPECT_EQ(r.reason.find("module m"), std::string::npos) << r.reason;
}

}  // namespace
}  // namespace adam::sim
