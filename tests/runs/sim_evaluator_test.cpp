// The evaluator the evolution uses: with robust_evaluations = K the least distance of the
// nominal episode and K-1 perturbed ones, drawn from the robot's content alone.

#include "runs/sim_evaluator.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "evo/config.h"
#include "evo/run_log.h"
#include "script/script.h"
#include "sim/episode.h"
#include "sim/verify.h"
#include "support/files.h"
#include "support/sized_robot.h"

namespace adam::runs {
namespace {

robot::Robot example(const std::string& name) {
  auto r = script::load(testing::read_file(testing::source_path("examples/" + name + ".adam")), name);
  EXPECT_TRUE(r.ok());
  return r.ok() ? r->robot : robot::Robot{};
}

sim::Settings short_settings() {
  sim::Settings s;
  s.seconds = 2;
  s.settle = 0.5;
  return s;
}

TEST(SimEvaluator, OneEvaluationIsTheNominalEpisode) {
  const robot::Robot robot = example("snake");
  const auto e = sim_evaluator(short_settings(), 1)(robot);
  EXPECT_EQ(e.fitness, sim::simulate(robot, short_settings()).fitness);
  EXPECT_EQ(e.failure, "");
  ASSERT_EQ(robust_conditions(robot, 1).size(), 1u);
  EXPECT_EQ(sim::condition_name(robust_conditions(robot, 1)[0]), "nominal");
}

TEST(SimEvaluator, KEvaluationsScoreTheLeastOfTheirDistances) {
  const robot::Robot robot = example("snake");
  const auto conditions = robust_conditions(robot, 4);
  ASSERT_EQ(conditions.size(), 4u);
  EXPECT_EQ(sim::condition_name(conditions[0]), "nominal");
  double least = 1e9;
  std::vector<double> distances;
  for (const auto& c : conditions) {
    distances.push_back(sim::simulate(robot, short_settings(), c).fitness);
    least = std::min(least, distances.back());
  }
  // the perturbed conditions change the numbers, so the least is a choice among them
  EXPECT_NE(*std::min_element(distances.begin(), distances.end()),
            *std::max_element(distances.begin(), distances.end()));
  EXPECT_EQ(sim_evaluator(short_settings(), 4)(robot).fitness, least);
  // and they keep the farthest and the nominal one, which verify_agreement compares
  EXPECT_EQ(sim_evaluator(short_settings(), 4)(robot).farthest, *std::max_element(distances.begin(), distances.end()));
  EXPECT_EQ(sim_evaluator(short_settings(), 4)(robot).nominal, distances.front());
  // the first conditions of a longer evaluation are those of a shorter one
  const auto two = robust_conditions(robot, 2);
  EXPECT_EQ(sim::condition_name(two[1]), sim::condition_name(conditions[1]));
}

TEST(SimEvaluator, TheConditionsFollowTheRobotsContentNotItsName) {
  robot::Robot a = example("snake");
  robot::Robot b = a;
  b.name = "another name";
  EXPECT_EQ(robot_key(a), robot_key(b));
  EXPECT_EQ(sim::condition_name(robust_conditions(a, 2)[1]), sim::condition_name(robust_conditions(b, 2)[1]));
  b.modules[1].phase += 1;
  EXPECT_NE(robot_key(a), robot_key(b));
  EXPECT_NE(sim::condition_name(robust_conditions(a, 2)[1]), sim::condition_name(robust_conditions(b, 2)[1]));
}

TEST(SimEvaluator, AnEpisodeThatBlowsUpFailsTheRobotAndSaysUnderWhat) {
  sim::Settings s = short_settings();
  // gains far too high for the step: the hinges fly past their stops
  s.motor_stiffness = 100;
  s.motor_damping = 0.001;
  s.torque_limit = 100;
  s.speed_limit = 1000;
  s.dt = 0.02;
  const robot::Robot robot = example("snake");
  const auto one = sim_evaluator(s, 1)(robot);
  const auto e = sim_evaluator(s, 3)(robot);
  ASSERT_NE(one.failure, "");
  EXPECT_EQ(one.fitness, 0);
  EXPECT_EQ(e.fitness, 0);
  EXPECT_EQ(e.failure, one.failure);  // the nominal episode fails first and is named plainly
}

// what a child of verify_top runs besides its own episodes: the least distance of those
// that `adam verify` compares with the nominal one
TEST(SimEvaluator, TheReferenceEvaluationIsTheLeastDistanceOfVerifysConditions) {
  const robot::Robot robot = example("caterpillar");
  const sim::Verification v = sim::verify(robot, short_settings());
  ASSERT_EQ(v.conditions.size(), sim::reference_conditions(robot).size());
  double least = v.conditions.front().distance, farthest = least;
  for (const auto& c : v.conditions) {
    least = std::min(least, c.distance);
    farthest = std::max(farthest, c.distance);
  }
  const auto e = evo::evaluate_parts(reference_evaluator(short_settings()), robot);
  EXPECT_EQ(e.failure, "");
  EXPECT_EQ(e.fitness, least);
  EXPECT_EQ(e.farthest, farthest);
  EXPECT_LT(least, farthest);  // or the line above would show nothing
  // judged as adam verify judges it
  const evo::Evaluation judged =
      evo::judged_agreement(evo::least_of(sim_evaluator(short_settings(), 1)(robot), e), sim::kRobustRatio);
  EXPECT_EQ(judged.nominal, v.nominal);
  EXPECT_EQ(evo::is_fragile(judged.failure), !v.robust);

  sim::Settings wild = short_settings();  // as above: the hinges fly past their stops
  wild.motor_stiffness = 100;
  wild.motor_damping = 0.001;
  wild.torque_limit = 100;
  wild.speed_limit = 1000;
  wild.dt = 0.02;
  const auto failed = evo::evaluate_parts(reference_evaluator(wild), example("snake"));
  EXPECT_EQ(failed.fitness, 0);
  EXPECT_NE(failed.failure.find(" (under "), std::string::npos) << failed.failure;
}

TEST(SimEvaluator, AVerifiedRobotIsFragileWhereAdamVerifyWouldSayIt) {
  // the same tolerance, so that at kRobustRatio a robot evolution keeps passes `adam verify`
  EXPECT_EQ(evo::kAgreeDistance, sim::kAgreeDistance);
  const evo::Evaluation both = evo::least_of({1.0, ""}, {0.74, "", 0.9});
  EXPECT_EQ(both.farthest, 1.0);
  EXPECT_EQ(both.nominal, 1.0);  // the own evaluation's
  EXPECT_EQ(evo::judged_agreement(both, sim::kRobustRatio).failure,
            "fragile: its episodes went 0.740 to 1.000 m against 1.000 m nominal, outside 0.75 to 1.33 of it");
  EXPECT_EQ(evo::judged_agreement(both, sim::kRobustRatio).fitness, 0.0);
  EXPECT_TRUE(evo::is_fragile(evo::judged_agreement(both, sim::kRobustRatio).failure));
  EXPECT_FALSE(evo::is_fragile("blew up (under dt/4)"));
  EXPECT_EQ(evo::count_fragile({{1, 7, "fragile: its episodes went"}, {2, 9, "blew up"}}), 1);
  EXPECT_EQ(evo::judged_agreement(both, 0.7), both);
  EXPECT_EQ(evo::judged_agreement(both, 0.0), both);
  // too far is fragile too, as for adam verify
  EXPECT_TRUE(evo::is_fragile(evo::judged_agreement(evo::least_of({1.0, ""}, {0.9, "", 1.34}), 0.75).failure));
  EXPECT_EQ(evo::judged_agreement(evo::least_of({1.0, ""}, {0.9, "", 1.33}), 0.75).failure, "");
  // a robot that barely moves has no ratio to judge
  const evo::Evaluation still = evo::least_of({0.001, ""}, {0.019, ""});
  EXPECT_EQ(evo::judged_agreement(still, sim::kRobustRatio), still);
  const evo::Evaluation failed{0.0, "blew up"};
  EXPECT_EQ(evo::judged_agreement(failed, sim::kRobustRatio), failed);
}

// the exact solver in the first perturbed episode, for the robots it takes: the friction
// it computes is another model's, and a gait that needs QuickStep's does not score
TEST(SimEvaluator, TheFirstPerturbedEpisodeIsTheExactSolversWhereItTakesTheRobot) {
  const robot::Robot small = example("caterpillar");
  ASSERT_TRUE(sim::exact_solver_takes(small));
  const auto conditions = robust_conditions(small, 3);
  EXPECT_TRUE(conditions[1].exact_solver);
  EXPECT_EQ(conditions[1].solver_seed, 0u);  // it has no constraint order to draw
  const sim::Condition drawn = sim::perturbed_condition(robot_key(small), 1);
  EXPECT_EQ(conditions[1].heading, drawn.heading);
  EXPECT_EQ(conditions[1].friction_scale, drawn.friction_scale);
  EXPECT_FALSE(conditions[2].exact_solver);
  EXPECT_EQ(sim_evaluator(short_settings(), 2)(small).fitness,
            std::min(sim::simulate(small, short_settings()).fitness,
                     sim::simulate(small, short_settings(), conditions[1]).fitness));

  const robot::Robot big = testing::sized_robot(20);
  ASSERT_FALSE(sim::exact_solver_takes(big));
  EXPECT_FALSE(robust_conditions(big, 2)[1].exact_solver);
  EXPECT_EQ(sim::condition_name(robust_conditions(big, 2)[1]),
            sim::condition_name(sim::perturbed_condition(robot_key(big), 1)));
}

}  // namespace
}  // namespace adam::runs
