#include "media/views.h"

#include <filesystem>
#include <set>

#include "core/interrupt.h"
#include "media/detail/frames.h"
#include "media/detail/movie_run.h"
#include "video/caption.h"
#include "video/tile.h"

namespace adam::media {

namespace {

core::Result<bool> check_views(const std::vector<View>& views, const std::string& composite) {
  if (views.empty() || views.size() > kMaxViews)
    return detail::fail(composite, std::to_string(views.size()) + " views; a composite shows 1 to " +
                                       std::to_string(kMaxViews));
  std::set<std::string> paths = {composite};
  for (const auto& v : views)
    if (!paths.insert(v.path).second) return detail::fail(v.path, "two movies of the views would have this name");
  return true;
}

// the caption cell of the composite: the caption and the names of the views on black
core::Image caption_cell(int width, int height, const std::vector<std::string>& caption,
                         const std::string& robot_name) {
  core::Image cell(width, height);
  std::vector<std::string> lines = {robot_name};
  lines.insert(lines.end(), caption.begin(), caption.end());
  video::draw_caption(cell, lines);
  return cell;
}

}  // namespace

core::Result<Views> write_views(const robot::Robot& robot, const sim::Trajectory& trajectory,
                                const std::vector<View>& views, const std::string& composite,
                                const MovieOptions& options) {
  // 1. everything that can be checked before any work
  if (auto ok = check_views(views, composite); !ok) return ok.diagnostics();
  if (auto ok = detail::check_trajectory(robot, trajectory, composite); !ok) return ok.diagnostics();
  if (auto ok = detail::check_labels(robot, options.labels, composite); !ok) return ok.diagnostics();
  // the composite, with its renderer and stills, then the views; a failure destroys
  // those opened already
  auto tiled = detail::MovieRun::open(composite, options);
  if (!tiled) return tiled.diagnostics();
  const video::VideoDef def = detail::video_def(options, options.width, options.height);
  std::vector<detail::MovieFile> files;
  std::vector<detail::ViewCamera> cameras;
  const double aspect = static_cast<double>(options.width) / options.height;
  const render::Sphere everywhere = detail::whole_motion(trajectory);
  for (const auto& v : views) {
    auto file = detail::MovieFile::open(v.path, def);
    if (!file) return file.diagnostics();
    files.push_back(std::move(file).value());
    cameras.emplace_back(v.camera, aspect, options.fps, everywhere);
  }

  // 2. each moment drawn once per view; the cells are the views before their captions
  const double start = trajectory.frames.front().time;
  const int count = detail::frame_count(detail::duration_of(trajectory), options.fps);
  detail::EpisodeScenes scenes(robot, trajectory);
  const int cell_w = options.width / 2;
  const int cell_h = options.height / 2;
  for (int k = 0; k < count; ++k) {
    if (core::interrupted()) return detail::fail(composite, "interrupted: the unfinished movies were removed");
    const double t = start + k / options.fps;
    auto moment = scenes.at(t);
    const render::Sphere subject = render::bounding_sphere(moment.scene.cubes);
    const std::vector<std::string> caption = movie_caption(t, trajectory.settle, moment.distance);
    std::vector<core::Image> cells;
    for (std::size_t v = 0; v < views.size(); ++v) {
      moment.scene.camera = cameras[v].next(subject);
      auto image = (*tiled)->renderer().render(moment.scene);
      if (!image) return image.diagnostics();
      const auto labels = detail::module_labels(moment.scene.camera, options.width, options.height, moment.frame,
                                                trajectory.edge, options.labels);
      core::Image cell = video::tile({&image.value()}, 1, 1, cell_w, cell_h);
      video::draw_labels(cell, detail::scaled(labels, 0.5));
      video::draw_labels(cell, {{cell_w / 2.0, cell_h - 2.0, std::string(render::camera_mode_name(views[v].camera))}});
      cells.push_back(std::move(cell));
      video::draw_labels(*image, labels);
      video::draw_caption(*image, caption);
      if (auto written = files[v].write(std::move(image).value()); !written) return written.diagnostics();
    }
    cells.resize(3);  // black where there are fewer views
    cells.push_back(caption_cell(cell_w, cell_h, caption, robot.name));
    core::Image frame = video::tile({&cells[0], &cells[1], &cells[2], &cells[3]}, 2, 2, options.width, options.height);
    if (auto ok = (*tiled)->add(std::move(frame), t - start, t); !ok) return ok.diagnostics();
  }

  // 3. the movies under their final names; if one cannot be had, none is kept
  Views out;
  const auto undo = [&](core::Diagnostics why) {
    std::error_code ignored;
    for (const auto& m : out.movies) std::filesystem::remove(m.path, ignored);
    return why;
  };
  for (auto& f : files) {
    auto movie = f.finish();
    if (!movie) return undo(movie.diagnostics());
    out.movies.push_back(std::move(movie).value());
  }
  auto movie = (*tiled)->finish();
  if (!movie) return undo(movie.diagnostics());
  out.composite = std::move(movie).value();
  return out;
}

}  // namespace adam::media
