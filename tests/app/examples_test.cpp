// Every robot in examples/ is valid, canonical, and says what it is.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "script/script.h"
#include "support/files.h"

namespace adam {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> example_robots() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(ADAM_SOURCE_DIR) / "examples"))
    if (e.path().extension() == ".adam") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(Examples, TheRequiredOnesExist) {
  for (const char* name : {"caterpillar", "quadruped", "snake", "star", "biped"})
    EXPECT_TRUE(fs::exists(fs::path(ADAM_SOURCE_DIR) / "examples" / (std::string(name) + ".adam"))) << name;
  EXPECT_GE(example_robots().size(), 5u);
}

TEST(Examples, EachIsValidCanonicalAndCommented) {
  for (const auto& path : example_robots()) {
    SCOPED_TRACE(path.filename().string());
    const std::string text = testing::read_file(path);
    EXPECT_EQ(text.rfind("# ", 0), 0u) << "starts with a comment that says what it is";
    const auto formatted = script::format(text, path.string());
    ASSERT_TRUE(formatted.ok()) << core::format_all(formatted.diagnostics());
    EXPECT_EQ(*formatted, text) << "not in canonical form";
    const auto loaded = script::load(text, path.string());
    ASSERT_TRUE(loaded.ok());
    EXPECT_EQ(loaded->robot.name, path.stem().string());
  }
}

}  // namespace
}  // namespace adam

namespace adam {
namespace {

TEST(Examples, AdamCheckAcceptsAll) {
  std::string cmd = std::string(ADAM_BINARY) + " check";
  for (const auto& path : example_robots()) cmd += " " + path.string();
  EXPECT_EQ(std::system((cmd + " >/dev/null").c_str()), 0) << cmd;
}

}  // namespace
}  // namespace adam
