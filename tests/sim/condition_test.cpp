#include "sim/condition.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>

#include "script/script.h"
#include "sim/episode.h"
#include "support/files.h"

namespace adam::sim {
namespace {

robot::Robot example(const std::string& name) {
  auto r = script::load(testing::read_file(testing::source_path("examples/" + name + ".adam")), name);
  EXPECT_TRUE(r.ok());
  return r.ok() ? r->robot : robot::Robot{};
}

TEST(Condition, NamesSayWhatDiffersFromNominal) {
  EXPECT_EQ(condition_name({}), "nominal");
  EXPECT_EQ(condition_name({.solver_seed = 2}), "seed 2");
  EXPECT_EQ(condition_name({.heading = 45}), "heading 45 deg");
  EXPECT_EQ(condition_name({.friction_scale = 0.9}), "friction x0.9");
  EXPECT_EQ(condition_name({.exact_solver = true}), "exact solver");
  EXPECT_EQ(condition_name({.step_divisor = 4}), "dt/4");
  EXPECT_EQ(condition_name({.solver_seed = 7, .heading = -30, .friction_scale = 1.1}),
            "seed 7, heading -30 deg, friction x1.1");
}

TEST(Condition, ApplyScalesBothFrictionsAndDividesTheStep) {
  Settings s;
  const Settings c = apply(s, {.friction_scale = 1.1, .step_divisor = 4});
  EXPECT_DOUBLE_EQ(c.friction, 1.1 * s.friction);
  EXPECT_DOUBLE_EQ(c.self_friction, 1.1 * s.self_friction);
  EXPECT_DOUBLE_EQ(c.dt, s.dt / 4);
  EXPECT_EQ(c.seconds, s.seconds);
}

TEST(Condition, CheckNamesTheValueAndItsRange) {
  EXPECT_EQ(check({}), "");
  EXPECT_EQ(check({.heading = 400}), "heading 400 outside [-360, 360]");
  EXPECT_EQ(check({.friction_scale = 3}), "friction scale 3 outside [0.5, 2]");
  EXPECT_EQ(check({.step_divisor = 0}), "step divisor 0 outside [1, 64]");
  EXPECT_NE(check({.heading = std::nan("")}), "");
}

TEST(Condition, NominalIsTheEpisodeItself) {
  Settings s;
  s.seconds = 2;
  const auto a = simulate(example("caterpillar"), s);
  const auto b = simulate(example("caterpillar"), s, Condition{});
  EXPECT_EQ(std::memcmp(&a.fitness, &b.fitness, sizeof(double)), 0);
  EXPECT_EQ(a.steps, b.steps);
}

TEST(Condition, EachChangesTheNumbersButNotWhatTheCaterpillarDoes) {
  Settings s;
  s.seconds = 4;
  const robot::Robot robot = example("caterpillar");
  const auto nominal = simulate(robot, s);
  for (const Condition& c : {Condition{.solver_seed = 3}, Condition{.heading = 90}, Condition{.friction_scale = 0.9},
                             Condition{.exact_solver = true}, Condition{.step_divisor = 2}}) {
    SCOPED_TRACE(condition_name(c));
    const auto r = simulate(robot, s, c);
    EXPECT_EQ(r.stop, Stop::completed);
    EXPECT_NE(r.distance, nominal.distance);
    EXPECT_NEAR(r.distance, nominal.distance, 0.1 * nominal.distance);
  }
  EXPECT_EQ(simulate(robot, s, {.step_divisor = 2}).steps, 2 * nominal.steps);
}

TEST(Condition, HeadingTurnsTheRobotOnTheGround) {
  Settings s;
  s.seconds = 4;
  const robot::Robot robot = example("caterpillar");
  const auto a = simulate(robot, s);
  const auto b = simulate(robot, s, {.heading = 90});
  // the caterpillar crawls along its length: turned a quarter turn, so is its path
  const core::Vec3 da = a.final_com - a.start_com, db = b.final_com - b.start_com;
  const core::Vec3 turned(-da.y(), da.x(), 0);
  EXPECT_GT(turned.normalized().dot(db.cwiseProduct(core::Vec3(1, 1, 0)).normalized()), 0.98);
}

TEST(Condition, PerturbedConditionsAreDrawnFromTheKeyWithinTheirRanges) {
  std::set<unsigned> seeds;
  double lo_heading = 360, hi_heading = 0, lo_friction = 2, hi_friction = 0;
  for (int k = 1; k <= 2000; ++k) {
    const Condition c = perturbed_condition(12345, k);
    EXPECT_EQ(check(c), "");
    EXPECT_FALSE(c.exact_solver);
    EXPECT_EQ(c.step_divisor, 1);
    EXPECT_GE(c.solver_seed, 1u);
    EXPECT_LE(c.solver_seed, 1000u);
    seeds.insert(c.solver_seed);
    lo_heading = std::min(lo_heading, c.heading);
    hi_heading = std::max(hi_heading, c.heading);
    lo_friction = std::min(lo_friction, c.friction_scale);
    hi_friction = std::max(hi_friction, c.friction_scale);
    // the same key and k give the same condition, another key another one
    const Condition again = perturbed_condition(12345, k);
    EXPECT_EQ(condition_name(again), condition_name(c));
  }
  EXPECT_GT(seeds.size(), 800u);
  EXPECT_GE(lo_heading, 0);
  EXPECT_LT(lo_heading, 5);
  EXPECT_LT(hi_heading, 360);
  EXPECT_GT(hi_heading, 355);
  EXPECT_GE(lo_friction, 0.9);
  EXPECT_LT(lo_friction, 0.905);
  EXPECT_LE(hi_friction, 1.1);
  EXPECT_GT(hi_friction, 1.095);
  EXPECT_NE(condition_name(perturbed_condition(12345, 1)), condition_name(perturbed_condition(12346, 1)));
  EXPECT_NE(condition_name(perturbed_condition(12345, 1)), condition_name(perturbed_condition(12345, 2)));
}

}  // namespace
}  // namespace adam::sim
