#include "sim/settings.h"

#include <gtest/gtest.h>

#include <set>

namespace adam::sim {
namespace {

TEST(Settings, DefaultsAreInRange) { EXPECT_TRUE(validate(Settings{}).empty()); }

TEST(Settings, OutOfRangeNamesKeyValueAndRange) {
  Settings s;
  s.dt = 0.5;
  s.solver_iterations = 0;
  const auto d = validate(s, "c.toml");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].format(), "c.toml: error: simulation.dt: value 0.5 outside [0.0005, 0.02]");
  EXPECT_EQ(d[1].message, "simulation.solver_iterations: value 0 outside [1, 1000]");
}

TEST(Settings, FieldTableCoversEverySetting) {
  std::set<std::string> keys;
  Settings s;
  for (const auto& f : setting_fields()) {
    EXPECT_TRUE(keys.insert(f.key).second) << f.key;
    set(s, f, f.max);
    EXPECT_EQ(get(s, f), f.max) << f.key;
  }
  EXPECT_EQ(keys.size(), 20u);
  EXPECT_EQ(s.seconds, 3600);
  EXPECT_EQ(s.solver_iterations, 1000);
}

}  // namespace
}  // namespace adam::sim
