// Every input the fuzzers saved (tests/data/fuzz/<target>/), every example and every test
// script, replayed through the fuzzers' checks in the regular build.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "evo/detail/checkpoint.h"
#include "fuzz/checks.h"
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
