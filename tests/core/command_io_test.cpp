// The pieces of a command's input and output that live in core: picture sizes, the
// checks of outputs before any work starts, and the progress line's durations.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/image.h"
#include "core/image_size.h"
#include "core/outputs.h"
#include "core/progress.h"
#include "core/text.h"

namespace adam::core {
namespace {

namespace fs = std::filesystem;

TEST(ImageSize, ParsesWidthByHeight) {
  const auto size = parse_image_size("640x480");
  ASSERT_TRUE(size.ok());
  EXPECT_EQ(size->width, 640);
  EXPECT_EQ(size->height, 480);
  EXPECT_EQ(format_image_size(*size), "640x480");
}

TEST(ImageSize, RefusesWhatIsNotASize) {
  for (const char* text : {"", "640", "x480", "640x", "640X480", "-640x480", "640x480x2", "6.4x4.8", "0x0"})
    EXPECT_FALSE(parse_image_size(text).ok()) << text;
  const auto zero = parse_image_size("0x0");
  EXPECT_NE(zero.diagnostics().front().message.find("each side must be in [16, 4096]"), std::string::npos);
  EXPECT_TRUE(parse_image_size(std::to_string(kMaxImageSide) + "x" + std::to_string(kMinImageSide)).ok());
  EXPECT_FALSE(parse_image_size(std::to_string(kMaxImageSide + 1) + "x480").ok());
}

TEST(ImageSize, MoviesNeedEvenSides) {
  EXPECT_TRUE(parse_image_size("641x480").ok());
  const auto odd = parse_image_size("641x480", true);
  ASSERT_FALSE(odd.ok());
  EXPECT_NE(odd.diagnostics().front().message.find("even"), std::string::npos);
}

class Outputs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("adam_outputs_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    input = (dir / "robot.adam").string();
    std::ofstream(input) << "robot r { module a { } }\n";
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string message(const Output& o) {
    const auto checked = check_outputs({input}, {o});
    return checked.ok() ? "" : checked.diagnostics().front().message;
  }
  fs::path dir;
  std::string input;
};

TEST_F(Outputs, AcceptsAFileInAFolderThatExists) {
  EXPECT_EQ(message({"--video", (dir / "m.mp4").string(), {".mp4", ".webm"}}), "");
  EXPECT_EQ(message({"--video", (dir / "M.MP4").string(), {".mp4", ".webm"}}), "");  // case does not matter
  EXPECT_EQ(message({"--frames", (dir / "a/b").string(), {}, true}), "");            // made later
}

TEST_F(Outputs, NamesEachProblem) {
  EXPECT_NE(message({"--out", "", {}}).find("the path is empty"), std::string::npos);
  EXPECT_NE(message({"--png", input, {}}).find("is an input of this command"), std::string::npos);
  EXPECT_NE(message({"--png", (dir / "r.jpg").string(), {".png"}}).find("--png must end in .png"), std::string::npos);
  EXPECT_NE(message({"--video", (dir / "m").string(), {".mp4", ".webm"}}).find("must end in .mp4 or .webm"),
            std::string::npos);
  EXPECT_NE(message({"--png", (dir / "none/r.png").string(), {".png"}}).find("no such folder"), std::string::npos);
  EXPECT_NE(message({"--png", dir.string(), {}}).find("is a folder"), std::string::npos);
  const std::string file = (dir / "frames").string();
  std::ofstream(file) << "not a folder\n";
  EXPECT_NE(message({"--frames", file, {}, true}).find("a folder is needed"), std::string::npos);
}

TEST(Progress, DurationsReadAsAClock) {
  EXPECT_EQ(Progress::duration(0), "0s");
  EXPECT_EQ(Progress::duration(9.4), "9s");
  EXPECT_EQ(Progress::duration(252), "4m12s");
  EXPECT_EQ(Progress::duration(3780), "1h03m");
  EXPECT_EQ(Progress::duration(-5), "0s");
}

TEST(Text, EditDistanceCountsSingleLetterEdits) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("check", "check"), 0u);
  EXPECT_EQ(edit_distance("chek", "check"), 1u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
}

TEST(Text, NearestWordIsOnlyAFewEditsAway) {
  const std::vector<std::string> commands = {"check", "fmt", "simulate", "inspect"};
  EXPECT_EQ(nearest_word("chek", commands), "check");
  EXPECT_EQ(nearest_word("inspekt", commands), "inspect");
  EXPECT_EQ(nearest_word("check", commands), "");       // a word of the list
  EXPECT_EQ(nearest_word("zzzzzzzz", commands), "");    // nothing near
}

}  // namespace
}  // namespace adam::core
