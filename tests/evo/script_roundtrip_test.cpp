// Evolved robots are saved as scripts (best/, hall_of_fame/): each must read back as
// exactly the robot that was evaluated.

#include <gtest/gtest.h>

#include "evo/evolution.h"
#include "evo_test_util.h"
#include "script/script.h"

namespace adam::evo {
namespace {

void expect_reads_back(robot::Robot r, const Config& c) {
  r.name = "evolved";  // the default name "robot" is a keyword of the script
  const std::string text = script::print_robot(r);
  const auto loaded = script::load(text, "evolved.adam", c.geometry, robot::Limits{c.max_modules});
  ASSERT_TRUE(loaded.ok()) << core::format_all(loaded.diagnostics()) << text;
  EXPECT_TRUE(robot::identical(loaded->robot, r)) << text;
}

TEST(EvolvedRobots, PrintAndReadBackIdentically) {
  FunctionEvaluator eval(testing::analytic_fitness);
  Config c = testing::small_config(16, 6);
  c.crossover_rate = 0.7;
  auto run = Evolution::create(c, 77);
  run->initialize(eval);
  while (!run->finished()) run->step(eval);
  for (const auto& ind : run->population()) expect_reads_back(ind.robot, c);
  for (const auto& b : run->bests()) expect_reads_back(b.robot, c);
}

}  // namespace
}  // namespace adam::evo
