#include "runs/config.h"

#include <gtest/gtest.h>

namespace adam::runs {
namespace {

std::string errors(const std::string& text) {
  const auto r = parse_config(text, "c.toml");
  EXPECT_FALSE(r.ok()) << text;
  return core::format_all(r.diagnostics());
}

TEST(Config, DefaultsWhenEmpty) {
  const auto r = parse_config("", "c.toml");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->seed, 1u);
  EXPECT_EQ(r->simulation.seconds, sim::Settings{}.seconds);
}

TEST(Config, ReadsSeedAndSimulation) {
  const auto r = parse_config("seed = 7\n[simulation]\nseconds = 5\ndt = 0.005\nsolver_iterations = 30\n", "c.toml");
  ASSERT_TRUE(r.ok()) << core::format_all(r.diagnostics());
  EXPECT_EQ(r->seed, 7u);
  EXPECT_EQ(r->simulation.seconds, 5.0);
  EXPECT_EQ(r->simulation.dt, 0.005);
  EXPECT_EQ(r->simulation.solver_iterations, 30);
}

TEST(Config, ErrorsNameKeyValueRangeAndPosition) {
  EXPECT_EQ(errors("[simulation]\ndt = 0.5\n"), "c.toml:2:6: error: simulation.dt: value 0.5 outside [0.0005, 0.02]\n");
  EXPECT_EQ(errors("[simulation]\nfriction = -1\n"),
            "c.toml:2:12: error: simulation.friction: value -1 outside [0, 10]\n");
  EXPECT_EQ(errors("[simulation]\nsolver_iterations = 2.5\n"),
            "c.toml:2:21: error: simulation.solver_iterations: expected a whole number in [1, 1000], found number 2.5\n");
  EXPECT_EQ(errors("[simulation]\nseconds = \"ten\"\n"),
            "c.toml:2:11: error: simulation.seconds: expected a number in [0.1, 3600], found a string\n");
  const std::string unknown = errors("[simulation]\nsecs = 3\n");
  EXPECT_NE(unknown.find("c.toml:2:8: error: unknown key 'simulation.secs' (known: seconds, settle, dt"), std::string::npos)
      << unknown;
  EXPECT_NE(errors("colour = 3\n").find("c.toml:1:10: error: unknown key 'colour'"), std::string::npos);
  EXPECT_NE(errors("seed = -4\n").find("seed: value -4 outside"), std::string::npos);
}

TEST(Config, SyntaxErrorsHaveAPosition) {
  const std::string e = errors("[simulation\nseconds = 3\n");
  EXPECT_EQ(e.rfind("c.toml:1:", 0), 0u) << e;
}

TEST(Config, WrittenConfigReadsBackTheSame) {
  RunConfig c;
  c.seed = 99;
  c.simulation.seconds = 2.5;
  c.simulation.gravity = 3;
  const std::string text = write_config(c);
  const auto back = parse_config(text, "w.toml");
  ASSERT_TRUE(back.ok()) << core::format_all(back.diagnostics()) << text;
  EXPECT_EQ(back->seed, 99u);
  EXPECT_EQ(back->simulation.seconds, 2.5);
  EXPECT_EQ(back->simulation.gravity, 3.0);
  EXPECT_EQ(write_config(*back), text);
}

}  // namespace
}  // namespace adam::runs
