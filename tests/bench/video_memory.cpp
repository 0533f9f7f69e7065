// Peak memory of writing a movie through the video library alone (no renderer, no
// physics): how much of a report's memory the H.264 encoder takes by itself.
//   bench_video_memory [WIDTHxHEIGHT] [FRAMES]     (default: 640x480 330, the report's movie)

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "video/video_writer.h"

namespace {

// the peak resident set of this process so far, in MB
double peak_mb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  adam::video::VideoDef def;
  int frames = 330;
  if (argc > 1 && std::sscanf(argv[1], "%dx%d", &def.width, &def.height) != 2) {
    std::fprintf(stderr, "usage: bench_video_memory [WIDTHxHEIGHT] [FRAMES]\n");
    return 2;
  }
  if (argc > 2) frames = std::stoi(argv[2]);
  std::printf("libraries loaded        %7.1f MB\n", peak_mb());
  const std::string target =
      (std::filesystem::temp_directory_path() / ("bench_video_memory." + std::to_string(::getpid()) + ".mp4")).string();
  auto writer = adam::video::VideoWriter::open(target, def);
  if (!writer) {
    std::fprintf(stderr, "cannot open the movie\n");
    return 1;
  }
  std::printf("encoder open            %7.1f MB\n", peak_mb());
  // a bright square sweeping over a gradient: motion for the encoder to work on
  for (int k = 0; k < frames; ++k) {
    adam::core::Image image(def.width, def.height);
    for (int y = 0; y < def.height; ++y)
      for (int x = 0; x < def.width; ++x) {
        std::uint8_t* p = image.pixel(x, y);
        const bool square = (x - 3 * k) % def.width < 60 && y > def.height / 3 && y < def.height / 3 + 60;
        p[0] = square ? 255 : static_cast<std::uint8_t>(x * 255 / def.width);
        p[1] = square ? 255 : static_cast<std::uint8_t>(y * 255 / def.height);
        p[2] = square ? 255 : 90;
      }
    if (!writer->write(std::move(image))) return 1;
  }
  auto done = writer->finish();
  if (!done) return 1;
  std::printf("%d frames %dx%d encoded %7.1f MB peak (%s)\n", frames, def.width, def.height, peak_mb(), done->c_str());
  std::remove(done->c_str());
  return 0;
}
