#include "report/timelapse_film.h"

#include <filesystem>

#include "core/numbers.h"
#include "media/timelapse.h"
#include "sim/episode.h"

namespace adam::report {

core::Result<std::string> film_timelapse(const runs::RunFolder& folder, const ReportStage& stage) {
  const auto& bests = folder.run->bests();
  if (bests.empty()) return core::error_at(folder.dir, 0, 0, "the run has no new best robot to film");
  // evenly spread over the run when it found more than the movie shows
  const std::size_t n = bests.size();
  const std::size_t shown = std::min<std::size_t>(n, kTimelapseRobots);
  sim::Settings settings = folder.config.simulation;
  settings.seconds = std::min(settings.seconds, kTimelapseSecondsEach);
  std::vector<media::TimelapseEntry> entries;
  for (std::size_t k = 0; k < shown; ++k) {
    const std::size_t i = shown == 1 ? n - 1 : k * (n - 1) / (shown - 1);
    const evo::NewBest& best = bests[i];
    media::TimelapseEntry e{best.robot, {}, {}};
    // 40 fps divides the usual physics rate (200 Hz), so the recording reaches the end of
    // the timed phase; the movie resamples it to its 30 fps
    const sim::Recording recording{40.0};
    sim::simulate(best.robot, settings, &recording, &e.trajectory);
    e.caption = {"new best " + std::to_string(i + 1) + " of " + std::to_string(n),
                 "iteration " + std::to_string(best.iteration),
                 "robot " + std::to_string(best.id) + ": " + core::format_fixed(best.fitness, 3) + " m in the run"};
    entries.push_back(std::move(e));
  }
  auto path = stage.path("timelapse.mp4");
  if (!path) return path.diagnostics();
  media::MovieOptions options;
  options.width = 480;
  options.height = 360;
  auto movie = media::write_timelapse(entries, *path, kTimelapseSecondsEach, options);
  if (!movie) return movie.diagnostics();
  return std::filesystem::path(movie->path).filename().string();
}

}  // namespace adam::report
