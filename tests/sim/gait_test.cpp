#include "sim/gait.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/math.h"
#include "script/script.h"
#include "sim/episode.h"
#include "support/files.h"

namespace adam::sim {
namespace {

robot::Robot load_robot(const std::string& text) {
  auto r = script::load(text, "test.adam");
  EXPECT_TRUE(r.ok()) << core::format_all(r.diagnostics());
  return r.ok() ? r->robot : robot::Robot{};
}

robot::Robot example(const std::string& name) {
  return load_robot(testing::read_file(testing::source_path("examples/" + name + ".adam")));
}

// one module (two cubes 6 cm apart along x) at `fps`, frames 0..n, the COM moving along x
// at `speed` from the settle time on
Trajectory synthetic(double fps, int n, double settle, double speed = 0.0) {
  Trajectory t;
  t.fps = fps;
  t.settle = settle;
  t.edge = 0.06;
  t.dt = 1.0 / fps;
  t.total_mass = 0.5;
  t.gravity = 9.81;
  t.modules = {"body"};
  for (int k = 0; k <= n; ++k) {
    TrajectoryFrame f;
    f.time = k / fps;
    const double x = speed * std::max(0.0, f.time - settle);
    f.com = core::Vec3(x, 0, 0.03);
    f.cubes = {{core::Mat3::Identity(), core::Vec3(x - 0.03, 0, 0.03)},
               {core::Mat3::Identity(), core::Vec3(x + 0.03, 0, 0.03)}};
    t.frames.push_back(f);
  }
  return t;
}

TEST(GaitStats, HalfTheFramesInContactIsADutyFactorOfHalf) {
  Trajectory t = synthetic(10, 10, 0.0);
  // cube 0 down in frames 1..5 (the first half of the phase), cube 1 in every frame
  for (int k = 0; k <= 10; ++k) {
    auto& on = t.frames[static_cast<std::size_t>(k)].ground_contacts;
    if (k >= 1 && k <= 5) on.push_back(0);
    on.push_back(1);
  }
  const GaitStats g = gait_stats(t);
  EXPECT_NEAR(g.seconds, 1.0, 1e-12);
  ASSERT_EQ(g.cubes.size(), 2u);
  EXPECT_NEAR(g.cubes[0].duty_factor, 0.5, 1e-12);
  ASSERT_EQ(g.cubes[0].contacts.size(), 1u);
  EXPECT_NEAR(g.cubes[0].contacts[0].start, 0.0, 1e-12);
  EXPECT_NEAR(g.cubes[0].contacts[0].end, 0.5, 1e-12);
  EXPECT_NEAR(g.cubes[1].duty_factor, 1.0, 1e-12);
  ASSERT_EQ(g.cubes[1].contacts.size(), 1u);
  // cube 0 touched down once; cube 1 was down when timing began, which is no touchdown
  EXPECT_NEAR(g.contacts_per_second, 1.0, 1e-12);
}

TEST(GaitStats, SeparateContactsAreSeparateIntervalsAndOnlyTheTimedPhaseCounts) {
  // settling until 0.5 s: frames 0..5 are before it (frame 5 is the first timed one)
  Trajectory t = synthetic(10, 15, 0.5);
  for (int k : {1, 2, 3, 7, 8, 12}) t.frames[static_cast<std::size_t>(k)].ground_contacts = {0};
  t.frames[2].penetration = 0.01;  // while settling: not counted
  t.frames[8].penetration = 0.001;
  const GaitStats g = gait_stats(t);
  EXPECT_NEAR(g.seconds, 1.0, 1e-12);
  ASSERT_EQ(g.cubes[0].contacts.size(), 2u);
  EXPECT_NEAR(g.cubes[0].contacts[0].start, 0.6, 1e-12);
  EXPECT_NEAR(g.cubes[0].contacts[0].end, 0.8, 1e-12);
  EXPECT_NEAR(g.cubes[0].contacts[1].start, 1.1, 1e-12);
  EXPECT_NEAR(g.cubes[0].contacts[1].end, 1.2, 1e-12);
  EXPECT_NEAR(g.cubes[0].duty_factor, 0.3, 1e-12);
  EXPECT_TRUE(g.cubes[1].contacts.empty());
  EXPECT_EQ(g.cubes[1].duty_factor, 0.0);
  EXPECT_NEAR(g.contacts_per_second, 2.0, 1e-12);
  EXPECT_EQ(g.max_penetration, 0.001);
}

TEST(GaitStats, ConstantSpeedAndBodyLength) {
  const Trajectory t = synthetic(20, 60, 1.0, 0.1);  // 3 s, 2 of them timed
  const GaitStats g = gait_stats(t);
  EXPECT_NEAR(g.seconds, 2.0, 1e-12);
  EXPECT_NEAR(g.distance, 0.2, 1e-12);
  EXPECT_NEAR(g.mean_speed, 0.1, 1e-12);
  // two cubes 6 cm apart, each 6 cm: 12 cm
  EXPECT_NEAR(g.body_length, 0.12, 1e-12);
  EXPECT_NEAR(g.body_lengths_per_second, 0.1 / 0.12, 1e-12);
}

TEST(GaitStats, BodyLengthIsTheLongestHorizontalDistanceBetweenCubesPlusAnEdge) {
  Trajectory t = synthetic(10, 2, 0.0);
  for (auto& f : t.frames)
    f.cubes = {{core::Mat3::Identity(), core::Vec3(0, 0, 0.03)},
               {core::Mat3::Identity(), core::Vec3(0.03, 0.04, 0.03)},
               {core::Mat3::Identity(), core::Vec3(0.01, 0.01, 0.5)}};  // height does not count
  EXPECT_NEAR(gait_stats(t).body_length, 0.05 + 0.06, 1e-12);
}

TEST(GaitStats, ConstantTorqueAndRateGiveTorqueTimesRateTimesTime) {
  Trajectory t = synthetic(50, 150, 1.0, 0.05);  // 2 s timed
  t.hinge_modules = {0};
  const double tau = 0.3, rate_deg = 120;
  const double omega = core::deg_to_rad(rate_deg);
  for (auto& f : t.frames) f.hinges = {{10, 20, rate_deg, tau, 0.0}};
  GaitStats g = gait_stats(t);
  const double work = tau * omega * 2.0;
  EXPECT_NEAR(g.positive_work, work, 1e-12);
  EXPECT_NEAR(g.mean_power, tau * omega, 1e-12);
  EXPECT_NEAR(g.cost_of_transport, work / (0.5 * 9.81 * 0.1), 1e-12);
  // braking (torque against the motion) does no positive work
  for (auto& f : t.frames) f.hinges[0].torque = -tau;
  EXPECT_EQ(gait_stats(t).positive_work, 0.0);
  // the exact per-step sum, where present, is what counts: 1 J per second, settling included
  for (auto& f : t.frames) f.hinges[0].positive_work = f.time;
  g = gait_stats(t);
  EXPECT_NEAR(g.positive_work, 2.0, 1e-12);
  EXPECT_NEAR(g.mean_power, 1.0, 1e-12);
}

TEST(GaitStats, NoMotionGivesNoCostOfTransportAndTooFewFramesGiveZeros) {
  Trajectory t = synthetic(10, 20, 1.0);
  t.hinge_modules = {0};
  for (auto& f : t.frames) f.hinges = {{0, 0, 10, 1, 0.0}};
  const GaitStats g = gait_stats(t);
  EXPECT_GT(g.positive_work, 0.0);
  EXPECT_EQ(g.distance, 0.0);
  EXPECT_EQ(g.cost_of_transport, 0.0);
  const GaitStats none = gait_stats(synthetic(10, 10, 1.0));  // one timed frame
  EXPECT_EQ(none.seconds, 0.0);
  EXPECT_EQ(none.positive_work, 0.0);
  EXPECT_EQ(none.cubes.size(), 2u);
  EXPECT_EQ(gait_stats(Trajectory{}).cubes.size(), 0u);
}

TEST(GaitStats, ARigidModuleAtRestStandsOnBothCubesAndDoesNoWork) {
  Settings s;
  s.seconds = 2;
  const Recording rec{50};
  Trajectory t;
  simulate(load_robot("robot one body { module a rigid }"), s, &rec, &t);
  const GaitStats g = gait_stats(t);
  EXPECT_NEAR(g.seconds, 2.0, 1e-9);
  ASSERT_EQ(g.cubes.size(), 2u);
  for (const auto& c : g.cubes) {
    EXPECT_EQ(c.duty_factor, 1.0);
    ASSERT_EQ(c.contacts.size(), 1u);
  }
  EXPECT_EQ(g.contacts_per_second, 0.0);
  EXPECT_EQ(g.positive_work, 0.0);
  EXPECT_LT(g.distance, 1e-4);
  EXPECT_NEAR(g.body_length, 0.12, 1e-3);
  EXPECT_GT(g.max_penetration, 0.0);
  EXPECT_LT(g.max_penetration, 0.002);
}

TEST(GaitStats, APoweredRobotWorksAndItsWorkIsThatOfEveryStep) {
  Settings s;
  s.seconds = 3;
  const Recording every_step{1000};  // more than the physics rate: a frame every step
  Trajectory t;
  const EpisodeResult r = simulate(example("caterpillar"), s, &every_step, &t);
  ASSERT_EQ(r.stop, Stop::completed);
  const GaitStats g = gait_stats(t);
  EXPECT_NEAR(g.distance, r.distance, 1e-12);
  EXPECT_GT(g.positive_work, 0.01);
  // no more than every servo at full torque and speed all the time
  EXPECT_LT(g.mean_power, 5 * s.torque_limit * s.speed_limit);
  EXPECT_GT(g.cost_of_transport, 0.1);
  EXPECT_LT(g.cost_of_transport, 100.0);
  EXPECT_GT(g.contacts_per_second, 0.0);
  RecordProperty("work", std::to_string(g.positive_work));
  RecordProperty("cost_of_transport", std::to_string(g.cost_of_transport));
  // the frame-rate estimate (the per-step sums removed) of a frame every step is the same sum
  Trajectory estimated = t;
  for (auto& f : estimated.frames)
    for (auto& h : f.hinges) h.positive_work = 0;
  EXPECT_NEAR(gait_stats(estimated).positive_work, g.positive_work, 1e-9 * g.positive_work);
  // and at a frame every other step it is within a few percent
  const Recording half{100};
  Trajectory coarse;
  simulate(example("caterpillar"), s, &half, &coarse);
  ASSERT_EQ(coarse.frames.size(), t.frames.size() / 2 + 1);
  EXPECT_NEAR(gait_stats(coarse).positive_work, g.positive_work, 1e-12 * g.positive_work);
  for (auto& f : coarse.frames)
    for (auto& h : f.hinges) h.positive_work = 0;
  EXPECT_NEAR(gait_stats(coarse).positive_work, g.positive_work, 0.05 * g.positive_work);
}

}  // namespace
}  // namespace adam::sim
