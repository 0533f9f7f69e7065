// What VideoWriter does when the copy that puts an MP4's index first fails. This test
// executable defines detail::remux_faststart itself, so the linker takes it instead of
// adam_video's (video/detail/faststart.cpp), and the copy fails as the test asks.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/files.h"
#include "support/mp4_boxes.h"
#include "support/video_probe.h"
#include "video/detail/faststart.h"
#include "video/video_writer.h"

namespace adam::video::detail {

// how the next copy fails
Remux g_failure;

Remux remux_faststart(const std::string& /*in*/, const std::string& out) {
  std::ofstream(out) << "a partial copy, which the caller removes";
  return g_failure;
}

}  // namespace adam::video::detail

namespace adam::video {
namespace {

namespace fs = std::filesystem;

class FastStartFailure : public ::testing::Test {
 protected:
  // a 20-frame movie through a copy that fails with `failure`
  core::Result<std::string> film(const detail::Remux& failure, const std::string& path,
                                 core::Diagnostics* notes = nullptr) {
    detail::g_failure = failure;
    auto writer = VideoWriter::open(path, VideoDef{.width = 160, .height = 120, .fps = 20.0});
    if (!writer) return writer.diagnostics();
    for (int k = 0; k < 20; ++k) {
      core::Image image(160, 120);
      for (int y = 0; y < 120; ++y)
        for (int x = 0; x < 160; ++x) image.pixel(x, y)[0] = static_cast<std::uint8_t>((x + 5 * k) % 160);
      if (auto ok = writer->write(std::move(image)); !ok) return ok.diagnostics();
    }
    auto done = writer->finish();
    if (notes) *notes = writer->notes();
    return done;
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
    return out;
  }
  const testing::TempDir tmp;
  const std::string dir = tmp.path();
};

TEST_F(FastStartFailure, AFailedCopyKeepsTheEncodedMovieAndWarns) {
  const std::string path = dir + "/movie.mp4";
  core::Diagnostics notes;
  auto made = film({"cannot write a packet of the movie: No space left on device", false}, path, &notes);
  ASSERT_TRUE(made.ok()) << core::format_all(made.diagnostics());
  EXPECT_EQ(entries(), std::vector<std::string>{"movie.mp4"}) << "the temp files are gone";
  const auto info = testing::probe_movie(path);
  ASSERT_TRUE(info.opened);
  EXPECT_EQ(info.frames, 20);
  // the encoder's own file: its index after the media data
  const std::string types = testing::box_types(testing::mp4_top_level_boxes(path));
  ASSERT_NE(types.find("moov"), std::string::npos) << types;
  EXPECT_GT(types.find("moov"), types.find("mdat")) << types;
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0].severity, core::Severity::warning);
  EXPECT_EQ(notes[0].file, path);
  EXPECT_NE(notes[0].message.find("No space left on device"), std::string::npos) << notes[0].message;
  EXPECT_NE(notes[0].message.find("index at the end"), std::string::npos) << notes[0].message;
}

TEST_F(FastStartFailure, AnEncodedMovieThatCannotBeReadIsNotKept) {
  const std::string path = dir + "/movie.mp4";
  auto made = film({"cannot read a packet of the encoded movie: Invalid data found", true}, path);
  ASSERT_FALSE(made.ok());
  EXPECT_NE(core::format_all(made.diagnostics()).find("the movie was not written"), std::string::npos);
  EXPECT_TRUE(entries().empty()) << "no movie and no temp file";
}

}  // namespace
}  // namespace adam::video
