#include "media/timelapse.h"

#include <algorithm>

#include "core/interrupt.h"
#include "core/numbers.h"
#include "media/detail/frames.h"
#include "media/detail/movie_run.h"
#include "video/caption.h"

namespace adam::media {

namespace {

// s, where an entry's segment starts: the end of its settling, within its recording
double timed_start(const sim::Trajectory& trajectory) {
  return std::max(trajectory.settle, trajectory.frames.front().time);
}

// frames of an entry's segment: round(min(seconds_each, its timed phase) x fps), at least
// 1 so that every new best is seen, the timed phase lasting until the recording's end
int timelapse_frames(const sim::Trajectory& trajectory, double seconds_each, double fps) {
  const double end = trajectory.frames.front().time + detail::duration_of(trajectory);
  return detail::frame_count(std::min(seconds_each, std::max(0.0, end - timed_start(trajectory))), fps);
}

std::vector<std::string> timelapse_caption(const TimelapseEntry& entry, double distance) {
  std::vector<std::string> lines = entry.caption;
  lines.push_back("distance " + core::format_fixed(distance, 3) + " m");
  return lines;
}

}  // namespace

core::Result<Movie> write_timelapse(const std::vector<TimelapseEntry>& entries, const std::string& path,
                                    double seconds_each, const MovieOptions& options) {
  // 1. everything that can be checked before any work
  if (entries.empty()) return detail::fail(path, "a timelapse needs at least one robot");
  if (!(seconds_each > 0.0))
    return detail::fail(path, "the seconds per robot " + core::format_fixed(seconds_each, 3) + " are not positive");
  for (const auto& e : entries)
    if (auto ok = detail::check_trajectory(e.robot, e.trajectory, path); !ok) return ok.diagnostics();
  MovieOptions used;  // of the options only size, rate and shaders: no stills, no labels
  used.width = options.width;
  used.height = options.height;
  used.fps = options.fps;
  used.shaders = options.shaders;
  auto run = detail::MovieRun::open(path, used);
  if (!run) return run.diagnostics();

  // 2. the entries one after the other, each filmed by a camera of its own
  const double aspect = static_cast<double>(used.width) / used.height;
  double since_start = 0.0;
  for (const auto& entry : entries) {
    detail::EpisodeScenes scenes(entry.robot, entry.trajectory);
    detail::ViewCamera camera(render::CameraMode::chase, aspect, used.fps, {});
    const double start = timed_start(entry.trajectory);
    const int count = timelapse_frames(entry.trajectory, seconds_each, used.fps);
    for (int k = 0; k < count; ++k) {
      if (core::interrupted()) return detail::fail(path, "interrupted: the unfinished movie was removed");
      const double t = start + k / used.fps;
      auto moment = scenes.at(t);
      moment.scene.camera = camera.next(render::bounding_sphere(moment.scene.cubes));
      auto image = (*run)->renderer().render(moment.scene);
      if (!image) return image.diagnostics();
      video::draw_caption(*image, timelapse_caption(entry, moment.distance));
      if (auto ok = (*run)->add(std::move(image).value(), since_start, t); !ok) return ok.diagnostics();
      since_start += 1.0 / used.fps;
    }
  }

  // 3. the movie under its final name
  return (*run)->finish();
}

}  // namespace adam::media
