// Frames per second of the movie pipeline: rendering alone, and rendering plus H.264
// encoding, for the quadruped (20 cubes) and a snake of 20 powered modules (40 cubes),
// at 640x480 and 1280x720. The robots slide across the ground so that the camera and
// the trail change every frame, as in a real movie. fps counts frames per wall-clock
// second; cpu_ms is the CPU time of all the process's threads (GL's and the encoder's)
// per frame, which other work on the machine disturbs less.
//   build/bench/bench_render [--benchmark_filter=...]

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <optional>
#include <fstream>
#include <sstream>
#include <sys/resource.h>
#include <unistd.h>

#include "media/movie.h"
#include "media/scene.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "script/script.h"
#include "support/synthetic_motion.h"
#include "video/caption.h"
#include "video/video_writer.h"

namespace {

using namespace adam;

robot::Robot quadruped() {
  std::ifstream in(std::string(ADAM_SOURCE_DIR) + "/examples/quadruped.adam");
  std::stringstream text;
  text << in.rdbuf();
  auto loaded = script::load(text.str(), "quadruped.adam");
  if (!loaded) std::abort();
  return loaded->robot;
}

// CPU seconds of every thread of the process so far: less disturbed than wall time
// by other work on the machine
double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6; };
  return s(u.ru_utime) + s(u.ru_stime);
}

robot::Robot robot_named(int which) { return which == 0 ? quadruped() : testing::powered_chain(20); }

void run(benchmark::State& state, bool encode) {
  const robot::Robot robot = robot_named(static_cast<int>(state.range(0)));
  const int width = static_cast<int>(state.range(1));
  const int height = static_cast<int>(state.range(2));
  const sim::Trajectory trajectory = testing::synthetic_trajectory(robot, 10.0);

  render::RendererDef def;
  def.width = width;
  def.height = height;
  auto renderer = render::Renderer::create(def, render::builtin_shaders());
  if (!renderer) {
    state.SkipWithError(core::format_all(renderer.diagnostics()).c_str());
    return;
  }
  const std::string path = "/tmp/adam_bench_" + std::to_string(::getpid()) + ".mp4";
  std::optional<video::VideoWriter> writer;
  if (encode) {
    video::VideoDef video_def;
    video_def.width = width;
    video_def.height = height;
    auto opened = video::VideoWriter::open(path, video_def);
    if (!opened) {
      state.SkipWithError(core::format_all(opened.diagnostics()).c_str());
      return;
    }
    writer.emplace(std::move(opened).value());
  }

  render::CameraDef camera_def;
  camera_def.aspect = static_cast<double>(width) / height;
  render::CameraRig rig(camera_def);
  std::vector<core::Vec3> trail;
  std::size_t k = 0;
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  for (auto _ : state) {
    const auto& frame = trajectory.frames[k % trajectory.frames.size()];
    if (k % trajectory.frames.size() == 0) trail.clear();
    trail.push_back(frame.com);
    ++k;
    render::Scene scene = media::make_scene(robot, frame.cubes, trajectory.edge, trail);
    scene.camera = rig.update(render::bounding_sphere(scene.cubes), 1.0 / trajectory.fps);
    auto image = renderer->render(scene);
    if (!image) {
      state.SkipWithError("render failed");
      break;
    }
    if (writer) {
      video::draw_caption(image.value(), media::movie_caption(frame.time, trajectory.settle, 0.0));
      if (!writer->write(*image)) {
        state.SkipWithError("encode failed");
        break;
      }
    }
  }
  // the frames the encoder still holds are part of the cost
  if (writer) {
    (void)writer->finish();
    std::remove(path.c_str());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto frames = static_cast<double>(state.iterations());
  state.counters["fps"] = frames / seconds;
  state.counters["cpu_ms"] = (process_cpu_seconds() - cpu_start) * 1000.0 / frames;
  state.SetLabel(std::string(robot.modules.size() == 10 ? "quadruped" : "snake20") + " " + std::to_string(width) +
                 "x" + std::to_string(height));
}

void BM_Render(benchmark::State& state) { run(state, false); }
void BM_RenderEncode(benchmark::State& state) { run(state, true); }

// args: robot (0 quadruped, 1 snake of 20), width, height
#define ADAM_SIZES ->Args({0, 640, 480})->Args({1, 640, 480})->Args({0, 1280, 720})->Args({1, 1280, 720})
BENCHMARK(BM_Render) ADAM_SIZES->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(BM_RenderEncode) ADAM_SIZES->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

}  // namespace
