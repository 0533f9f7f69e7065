#include "sim/verify.h"

#include <gtest/gtest.h>

#include "script/script.h"
#include "support/files.h"

namespace adam::sim {
namespace {

robot::Robot load(const std::string& text) {
  auto r = script::load(text, "test.adam");
  EXPECT_TRUE(r.ok()) << core::format_all(r.diagnostics());
  return r.ok() ? r->robot : robot::Robot{};
}

robot::Robot example(const std::string& name) {
  return load(testing::read_file(testing::source_path("examples/" + name + ".adam")));
}

TEST(Verify, ReferenceConditionsAreTheExactSolverAQuarterStepSeedsFrictionAndHeading) {
  std::vector<std::string> names;
  for (const auto& c : reference_conditions(example("caterpillar"))) names.push_back(condition_name(c));
  EXPECT_EQ(names, (std::vector<std::string>{"exact solver", "dt/4", "seed 1", "seed 2", "seed 3", "friction x0.9",
                                             "friction x1.1", "heading 45 deg"}));
  // a robot of more bodies than kExactMaxBodies is not given to the exact solver
  robot::Robot chain;
  for (int i = 0; i <= kExactMaxBodies; ++i) {
    robot::Module m;
    m.kind = robot::Kind::powered;
    if (i > 0) m = {robot::Kind::powered, 0, 0, 1, 0, i - 1, 5, 0, 1};
    chain.modules.push_back(m);
  }
  const auto conditions = reference_conditions(chain);
  EXPECT_EQ(conditions.size(), names.size() - 1);
  for (const auto& c : conditions) EXPECT_FALSE(c.exact_solver);
}

TEST(Verify, TheCaterpillarIsRobust) {
  Settings s;
  s.seconds = 5;
  const Verification v = verify(example("caterpillar"), s);
  EXPECT_TRUE(v.robust);
  EXPECT_STREQ(verdict_name(v), "robust");
  EXPECT_EQ(v.broken_by, "");
  EXPECT_GE(v.worst_ratio, 0.9);
  EXPECT_EQ(v.conditions.size(), 8u);
  for (const auto& c : v.conditions) {
    EXPECT_TRUE(c.agrees) << c.name;
    EXPECT_NEAR(c.ratio, c.distance / v.nominal, 1e-12) << c.name;
  }
}

TEST(Verify, ALungerThatLivesInTheNumericsIsFragile) {
  // evolved under the old physics: an elastic and a powered module flapping at 2 Hz; its
  // distance changes several-fold with the step and the solver
  const Verification v = verify(load(R"(robot lunger
body {
  module m0 elastic angle -2.29 {
    P9 -> P5 orient 2 : module m1 powered angle -45.67
  }
}
control {
  m1 amplitude 50.96 frequency 2 phase 272.01
})"),
                                 Settings{});
  EXPECT_FALSE(v.robust);
  EXPECT_STREQ(verdict_name(v), "fragile");
  EXPECT_LT(v.worst_ratio, kRobustRatio);
  EXPECT_NE(v.broken_by, "");
  bool named = false;
  for (const auto& c : v.conditions) named |= c.name == v.broken_by && !c.agrees;
  EXPECT_TRUE(named);
}

TEST(Verify, ARobotThatStaysPutAgreesWithItselfWhateverTheRatio) {
  const Verification v = verify(load("robot brick\nbody { module a rigid }"), Settings{});
  EXPECT_LT(v.nominal, kAgreeDistance);
  EXPECT_TRUE(v.robust);
}

}  // namespace
}  // namespace adam::sim
