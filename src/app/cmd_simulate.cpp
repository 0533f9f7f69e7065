#include <cmath>
#include <ostream>

#include "app/commands.h"
#include "app/plugins.h"
#include "core/atomic_file.h"
#include "core/image_size.h"
#include "core/interrupt_guard.h"
#include "core/numbers.h"
#include "core/outputs.h"
#include "runs/episode_json.h"
#include "runs/robot_file.h"
#include "runs/trajectory_csv.h"
#include "script/script.h"
#include "sim/episode.h"

namespace adam::app {

namespace {

void print_summary(const std::string& name, const sim::EpisodeResult& r, std::ostream& out) {
  const auto f = [](double v, int d = 3) { return core::format_fixed(v, d); };
  out << name << ": " << f(r.distance) << " m in " << f(r.seconds, 1) << " s (" << f(r.mean_speed) << " m/s)";
  out << (r.stop == sim::Stop::completed ? ", completed\n" : ", stopped: " + r.reason + "\n");
  out << "  centre of mass (" << f(r.start_com.x()) << ", " << f(r.start_com.y()) << ") -> (" << f(r.final_com.x())
      << ", " << f(r.final_com.y()) << ") m, path " << f(r.path_length) << " m, highest " << f(r.max_height)
      << " m\n";
  if (r.engine_messages > 0) out << "  the physics engine warned " << r.engine_messages << " times\n";
}

// every output checked before the simulation runs
core::Result<bool> check_simulate_outputs(const SimulateOptions& o) {
  std::vector<core::Output> outputs;
  if (!o.trajectory.empty()) outputs.push_back({"--trajectory", o.trajectory, {".csv"}});
  if (!o.video.empty()) outputs.push_back({"--video", o.video, {".mp4", ".webm"}});
  if (!o.frames.empty()) outputs.push_back({"--frames", o.frames, {}, true});
  return core::check_outputs({o.robot, o.config, o.shaders}, outputs);
}

}  // namespace

int run_simulate(const SimulateOptions& options, std::ostream& out, std::ostream& err) {
  if (auto checked = check_simulate_outputs(options); !checked) return fail(err, checked.diagnostics());
  const auto file = runs::load_robot_file(options.robot, options.config, options.seconds);
  if (!file) return fail(err, file.diagnostics());
  const sim::Settings& settings = file->settings;
  const script::Loaded* loaded = &file->loaded;
  // a movie's inputs are checked before the simulation runs; only a movie opens the media
  // library (app/plugins.h)
  media::MovieOptions movie;
  render::ShaderSources shaders;
  const report::MediaPlugin* media = nullptr;
  if (!options.video.empty()) {
    const auto size = core::parse_image_size(options.size, true);
    const auto camera = render::camera_mode_from_name(options.camera);
    if (!size) return fail(err, size.diagnostics(), kExitUsage);
    const auto opened = media_plugin();
    if (!opened) return fail(err, opened.diagnostics());
    media = *opened;
    auto loaded_shaders = media->load_shaders(options.shaders);
    if (!loaded_shaders) return fail(err, loaded_shaders.diagnostics());
    shaders = std::move(loaded_shaders).value();
    movie = {size->width, size->height, options.fps, camera.value_or(render::CameraMode::chase), options.frames, {},
             &shaders, options.labels ? loaded->paths : std::vector<std::string>{}};
  }

  core::InterruptGuard interrupt;
  const sim::Recording recording{options.fps};
  sim::Trajectory trajectory;
  const bool record = !options.trajectory.empty() || !options.video.empty();
  const auto result =
      sim::simulate(loaded->robot, settings, record ? &recording : nullptr, &trajectory, &loaded->paths);
  if (options.json) out << runs::episode_json(loaded->robot.name, result, settings) << "\n";
  else print_summary(loaded->robot.name, result, out);

  const auto stopped = [&] {
    err << "adam: " << core::interrupt_name(core::InterruptGuard::signal_number()) << "; nothing more was written\n";
    return 128 + core::InterruptGuard::signal_number();
  };
  if (core::InterruptGuard::interrupted()) return stopped();
  if (!options.trajectory.empty()) {
    // frames fall every n physics steps, so the rate asked for may not be the one kept
    if (std::fabs(trajectory.fps - options.fps) > 1e-9 * options.fps) {
      const long n = sim::frame_stride(options.fps, settings.dt);
      err << core::Diagnostic{core::Severity::note, options.trajectory, 0, 0,
                              "frames every " + std::to_string(n) + " physics step" + (n == 1 ? "" : "s") + " of " +
                                  core::format_double(settings.dt) + " s: " + core::format_fixed(trajectory.fps, 3) +
                                  " fps, not the " + core::format_double(options.fps) + " fps asked for"}
                 .format()
          << "\n";
    }
    const auto written = core::write_file_atomic(options.trajectory, runs::trajectory_csv(trajectory));
    if (!written) return fail(err, written.diagnostics());
  }
  if (!options.video.empty()) {
    // the stills span the movie, which lasts as long as the recording
    if (!options.frames.empty())
      movie.still_times = media->stills_every(options.frame_every,
                                              static_cast<double>(trajectory.frames.size()) / trajectory.fps);
    const auto made = media->write_movie(loaded->robot, trajectory, options.video, movie);
    if (core::InterruptGuard::interrupted()) {
      err << core::format_all(made.diagnostics());
      return stopped();
    }
    if (!made) return fail(err, made.diagnostics());
    err << core::format_all(made->notes);
    if (!options.json)
      out << "  movie " << made->path << ": " << made->frames << " frames, " << core::format_fixed(made->seconds, 2)
          << " s" << (made->stills.empty() ? "" : ", " + std::to_string(made->stills.size()) + " stills in " + options.frames)
          << "\n";
  }
  return kExitOk;
}

}  // namespace adam::app
