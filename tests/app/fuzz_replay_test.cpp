// Every input the fuzzers saved (tests/data/fuzz/<target>/), every example and every test
// script, replayed through the fuzzers' checks in the regular build.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "evo/detail/checkpoint.h"
#include "fuzz/checks.h"
#include "robot/robot.h"
#include "sim/episode.h"
#include "support/files.h"

namespace adam::fuzz {
namespace {

namespace fs = std::filesystem;

void replay(const fs::path& dir, const std::string& ext, std::string (*check)(const std::uint8_t*, std::size_t),
            int& count) {
  if (!fs::exists(dir)) return;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file() || (!ext.empty() && e.path().extension() != ext)) continue;
    const std::string data = testing::read_file(e.path());
    EXPECT_EQ(check(reinterpret_cast<const std::uint8_t*>(data.data()), data.size()), "") << e.path();
    ++count;
  }
}

TEST(FuzzReplay, Script) {
  const fs::path top(ADAM_SOURCE_DIR);
  int count = 0;
  replay(top / "tests/data/fuzz/script", "", &check_script, count);
  replay(top / "examples", ".adam", &check_script, count);
  replay(top / "tests/data", ".adam", &check_script, count);
  EXPECT_GT(count, 40);
}

TEST(FuzzReplay, Simulation) {
  const fs::path top(ADAM_SOURCE_DIR);
  int count = 0;
  replay(top / "tests/data/fuzz/simulate", "", &check_simulation, count);
  replay(top / "examples", ".adam", &check_simulation, count);
  replay(top / "tests/data", ".adam", &check_simulation, count);
  EXPECT_GT(count, 40);
}

TEST(FuzzReplay, ASimulationCheckPassesRefusedAndSoundScripts) {
  // the script refuses what the physics cannot take, so the check passes it; a robot the
  // script loads is simulated and passes when its episode is sound
  const std::string huge = "robot r body { module a powered } control { default frequency 5e307 amplitude 10 }";
  EXPECT_EQ(check_simulation(reinterpret_cast<const std::uint8_t*>(huge.data()), huge.size()), "");
  const std::string walker = testing::read_file(testing::source_path("examples/caterpillar.adam"));
  EXPECT_EQ(check_simulation(reinterpret_cast<const std::uint8_t*>(walker.data()), walker.size()), "");
}

TEST(FuzzReplay, TheSimulatorRefusesATargetThatIsNotFinite) {
  // a robot made without the script (a checkpoint holds any double) stops with a reason
  // instead of aborting inside ODE
  robot::Robot r;
  r.modules.resize(2);
  r.modules[1].parent = 0;
  r.modules[1].parent_face = 5;
  r.modules[1].kind = robot::Kind::powered;
  r.modules[1].frequency = 5e307;
  r.modules[1].amplitude = 10;
  sim::Settings settings;
  settings.settle = 0.25;
  settings.seconds = 0.75;
  const sim::EpisodeResult result = sim::simulate(r, settings);
  EXPECT_EQ(result.stop, sim::Stop::not_finite);
  EXPECT_EQ(result.reason, "the hinge of module m1 would be driven to a non-finite angle");
  EXPECT_EQ(result.steps, 0);
  EXPECT_EQ(result.fitness, 0.0);
}

TEST(FuzzReplay, Config) {
  const fs::path top(ADAM_SOURCE_DIR);
  int count = 0;
  replay(top / "tests/data/fuzz/config", "", &check_config, count);
  replay(top / "examples", ".toml", &check_config, count);
  EXPECT_GE(count, 1);
}

TEST(FuzzReplay, ChecksPassValidAndRejectedInputs) {
  // a loadable script passes; one that is refused passes too, its error having a position
  const std::string good = "robot r body { module a powered }";
  EXPECT_EQ(check_script(reinterpret_cast<const std::uint8_t*>(good.data()), good.size()), "");
  const std::string bad = "robot r body { module a powered angle 1e999 }";
  EXPECT_EQ(check_script(reinterpret_cast<const std::uint8_t*>(bad.data()), bad.size()), "");
}

TEST(FuzzReplay, Checkpoint) {
  int count = 0;
  replay(testing::source_path("tests/data/fuzz/checkpoint"), "", &check_checkpoint, count);
  EXPECT_GE(count, 1);
}

TEST(FuzzReplay, ASoundCheckpointRoundTrips) {
  // the seed is a real checkpoint: it decodes, and a flipped byte is refused
  std::string bytes = testing::read_file(testing::source_path("tests/data/fuzz/checkpoint/tiny_run.bin"));
  ASSERT_TRUE(evo::decode_checkpoint(bytes).ok());
  bytes[100] = static_cast<char>(bytes[100] ^ 1);
  EXPECT_FALSE(evo::decode_checkpoint(bytes).ok());
  EXPECT_EQ(check_checkpoint(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), "");
}

}  // namespace
}  // namespace adam::fuzz
