// The baselines are scored as the children they are compared with: verified when the run
// verifies, and judged by verify_agreement as those are.

#include <gtest/gtest.h>

#include "evo/evaluator.h"
#include "runs/run_session.h"

namespace adam::runs {
namespace {

// every robot goes 1 m in its own episodes and half that under the reference conditions
evo::FunctionEvaluator halved() {
  return evo::FunctionEvaluator([](const robot::Robot&) { return evo::Evaluation{1.0, ""}; },
                                evo::one_part([](const robot::Robot&) { return evo::Evaluation{0.5, ""}; }));
}

TEST(Baselines, AreScoredAsTheChildrenTheyAreComparedWith) {
  RunConfig config;
  config.evolution.verify_top = 0;
  auto eval = halved();
  const auto plain = measure_baselines(config, eval);
  ASSERT_TRUE(plain.ok());
  ASSERT_EQ(plain->size(), 2u);
  for (const auto& b : *plain) EXPECT_EQ(b.fitness, 1.0) << b.name;

  config.evolution.verify_top = 10;  // verified: the least distance
  const auto verified = measure_baselines(config, eval);
  ASSERT_TRUE(verified.ok());
  for (const auto& b : *verified) {
    EXPECT_EQ(b.fitness, 0.5) << b.name;
    EXPECT_EQ(b.failure, "") << b.name;
  }

  config.evolution.verify_agreement = 0.75;  // and half the nominal distance is fragile
  const auto judged = measure_baselines(config, eval);
  ASSERT_TRUE(judged.ok());
  for (const auto& b : *judged) {
    EXPECT_EQ(b.fitness, 0.0) << b.name;
    EXPECT_TRUE(evo::is_fragile(b.failure)) << b.name << ": " << b.failure;
  }
}

}  // namespace
}  // namespace adam::runs
