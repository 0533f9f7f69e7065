#include "media/movie.h"

#include <cmath>

#include "core/interrupt.h"
#include "core/numbers.h"
#include "media/detail/frames.h"
#include "media/detail/movie_run.h"
#include "video/caption.h"

namespace adam::media {

std::vector<double> stills_every(double every, double duration) {
  std::vector<double> times;
  if (!(every > 0.0)) return times;
  for (int k = 0; k * every < duration - 1e-9; ++k) times.push_back(k * every);
  return times;
}

std::vector<std::string> movie_caption(double time, double settle, double distance) {
  std::vector<std::string> lines = {"t " + core::format_fixed(time, 2) + " s"};
  if (time < settle)
    lines.push_back("settling");
  else
    lines.push_back("distance " + core::format_fixed(distance, 3) + " m");
  return lines;
}

sim::TrajectoryFrame sample_trajectory(const sim::Trajectory& trajectory, double time) {
  const auto& frames = trajectory.frames;
  const double u = (time - frames.front().time) * trajectory.fps;
  if (!(u > 0.0)) return frames.front();
  const auto last = static_cast<double>(frames.size() - 1);
  if (u >= last) return frames.back();
  const auto i = static_cast<std::size_t>(std::floor(u));
  const double f = u - static_cast<double>(i);
  if (f == 0.0) return frames[i];
  const auto& a = frames[i];
  const auto& b = frames[i + 1];
  sim::TrajectoryFrame out;
  out.time = time;
  out.com = a.com + (b.com - a.com) * f;
  out.cubes.resize(a.cubes.size());
  for (std::size_t c = 0; c < a.cubes.size(); ++c) {
    const Eigen::Quaterniond qa(a.cubes[c].rotation);
    const Eigen::Quaterniond qb(b.cubes[c].rotation);
    out.cubes[c].rotation = qa.slerp(f, qb).toRotationMatrix();
    out.cubes[c].position = a.cubes[c].position + (b.cubes[c].position - a.cubes[c].position) * f;
  }
  return out;
}

core::Result<Movie> write_movie(const robot::Robot& robot, const sim::Trajectory& trajectory, const std::string& path,
                                const MovieOptions& options) {
  // 1. everything that can be checked before any work
  if (auto ok = detail::check_trajectory(robot, trajectory, path); !ok) return ok.diagnostics();
  if (auto ok = detail::check_labels(robot, options.labels, path); !ok) return ok.diagnostics();
  auto run = detail::MovieRun::open(path, options);
  if (!run) return run.diagnostics();

  // 2. the frames, each also offered as a still
  const double start = trajectory.frames.front().time;
  const int count = detail::frame_count(detail::duration_of(trajectory), options.fps);
  detail::EpisodeScenes scenes(robot, trajectory);
  detail::ViewCamera camera(options.camera, static_cast<double>(options.width) / options.height, options.fps,
                            detail::whole_motion(trajectory));
  for (int k = 0; k < count; ++k) {
    if (core::interrupted()) return detail::fail(path, "interrupted: the unfinished movie and its stills were removed");
    const double t = start + k / options.fps;
    auto moment = scenes.at(t);
    moment.scene.camera = camera.next(render::bounding_sphere(moment.scene.cubes));
    auto image = (*run)->renderer().render(moment.scene);
    if (!image) return image.diagnostics();
    video::draw_labels(*image, detail::module_labels(moment.scene.camera, options.width, options.height, moment.frame,
                                                     trajectory.edge, options.labels));
    video::draw_caption(*image, movie_caption(t, trajectory.settle, moment.distance));
    if (auto ok = (*run)->add(std::move(image).value(), t - start, t); !ok) return ok.diagnostics();
  }

  // 3. the movie under its final name
  return (*run)->finish();
}

}  // namespace adam::media
