#include <algorithm>
#include <ostream>

#include "app/commands.h"
#include "app/plugins.h"
#include "core/image_size.h"
#include "core/interrupt_guard.h"
#include "core/numbers.h"
#include "core/outputs.h"
#include "runs/robot_file.h"
#include "sim/episode.h"

namespace adam::app {

int run_race(const RaceOptions& options, std::ostream& out, std::ostream& err) {
  std::vector<std::string> inputs = options.robots;
  inputs.push_back(options.config);
  inputs.push_back(options.shaders);
  if (auto checked = core::check_outputs(inputs, {{"--video", options.video, {".mp4", ".webm"}}}); !checked)
    return fail(err, checked.diagnostics());
  const auto size = core::parse_image_size(options.size, true);
  if (!size) return fail(err, size.diagnostics(), kExitUsage);
  // every robot is read before any is simulated, and the media library opened
  std::vector<media::RaceEntry> entries;
  sim::Settings settings;
  for (const auto& robot : options.robots) {
    const auto file = runs::load_robot_file(robot, options.config, options.seconds);
    if (!file) return fail(err, file.diagnostics());
    settings = file->settings;
    entries.push_back({file->loaded.robot, {}, file->loaded.robot.name});
  }
  const auto media = media_plugin();
  if (!media) return fail(err, media.diagnostics());
  const auto shaders = (*media)->load_shaders(options.shaders);
  if (!shaders) return fail(err, shaders.diagnostics());

  // independent episodes, each recorded
  core::InterruptGuard interrupt;
  const sim::Recording recording{options.fps};
  std::vector<sim::EpisodeResult> results;
  for (auto& e : entries) {
    results.push_back(sim::simulate(e.robot, settings, &recording, &e.trajectory));
    if (core::InterruptGuard::interrupted()) break;
  }
  const auto stopped = [&] {
    err << "adam: " << core::interrupt_name(core::InterruptGuard::signal_number()) << "; nothing more was written\n";
    return 128 + core::InterruptGuard::signal_number();
  };
  if (core::InterruptGuard::interrupted()) return stopped();

  // the standings, farthest first
  std::vector<std::size_t> order(entries.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return results[a].distance > results[b].distance; });
  for (std::size_t place = 0; place < order.size(); ++place) {
    const auto& r = results[order[place]];
    out << place + 1 << ". " << entries[order[place]].label << ": " << core::format_fixed(r.distance, 3) << " m in "
        << core::format_fixed(r.seconds, 1) << " s"
        << (r.stop == sim::Stop::completed ? "" : " (stopped: " + r.reason + ")") << "\n";
  }

  media::MovieOptions movie;
  movie.width = size->width;
  movie.height = size->height;
  movie.fps = options.fps;
  movie.shaders = &shaders.value();
  const auto made = (*media)->write_race(entries, options.video, movie);
  if (core::InterruptGuard::interrupted()) {
    err << core::format_all(made.diagnostics());
    return stopped();
  }
  if (!made) return fail(err, made.diagnostics());
  err << core::format_all(made->notes);
  out << "  movie " << made->path << ": " << made->frames << " frames, " << core::format_fixed(made->seconds, 2)
      << " s, " << entries.size() << " lanes\n";
  return kExitOk;
}

}  // namespace adam::app
