// Evolved robots are saved as scripts (best/, hall_of_fame/): each must read back as
// exactly the robot that was evaluated.

#include "runs/saved_robots.h"

#include <gtest/gtest.h>

#include "evo/evo_test_util.h"
#include "evo/evolution.h"
#include "script/script.h"

namespace adam::runs {
namespace {

void expect_reads_back(const std::string& text, const robot::Robot& r, const evo::Config& c) {
  const auto loaded = script::load(text, "evolved.adam", c.geometry, robot::Limits{c.max_modules});
  ASSERT_TRUE(loaded.ok()) << core::format_all(loaded.diagnostics()) << text;
  robot::Robot named = r;
  named.name = loaded->robot.name;
  EXPECT_TRUE(robot::identical(loaded->robot, named)) << text;
}

TEST(SavedRobots, EvolvedRobotsReadBackIdentically) {
  evo::FunctionEvaluator eval(evo::testing::analytic_fitness);
  evo::Config c = evo::testing::small_config(16, 6);
  c.crossover_rate = 0.7;
  auto run = evo::Evolution::create(c, 77);
  run->initialize(eval);
  while (!run->finished()) run->step(eval);
  int rank = 0;
  for (const auto& ind : run->population()) expect_reads_back(fame_script(ind, ++rank, 10.0), ind.robot, c);
  for (const auto& b : run->bests()) expect_reads_back(best_script(b, 77, 10.0), b.robot, c);
}

TEST(SavedRobots, HeaderSaysFitnessAndWhere) {
  evo::NewBest best;
  best.iteration = 7;
  best.id = 123;
  best.fitness = 0.25;
  best.robot.modules.push_back({});
  const std::string text = best_script(best, 5, 10.0);
  EXPECT_NE(text.find("# fitness 0.25 m: the distance covered in 10 s"), std::string::npos) << text;
  EXPECT_NE(text.find("robot best_123"), std::string::npos) << text;
}

}  // namespace
}  // namespace adam::runs
