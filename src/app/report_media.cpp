#include "app/report_media.h"

#include <filesystem>

#include "app/movie.h"
#include "app/still.h"
#include "core/numbers.h"
#include "render/shaders.h"
#include "video/png.h"

namespace adam::app {

namespace fs = std::filesystem;

namespace {

constexpr double kStillElevation = 30.0;  // deg
constexpr double kStillTilt = 4.0;        // deg
constexpr double kStillMargin = 1.05;     // the whole bounding sphere in view, little more

}  // namespace

core::Result<Film> film_robot(const robot::Robot& robot, const sim::Settings& settings, const std::string& folder) {
  Film film;
  const sim::Recording recording{30.0};
  film.episode = sim::simulate(robot, settings, &recording, &film.trajectory);

  MovieOptions options;
  options.width = kMovieWidth;
  options.height = kMovieHeight;
  options.fps = 30.0;
  options.frames_dir = (fs::path(folder) / "frames").string();
  // stills at 0, T/8, ..., 7T/8 of the movie's length T
  const double duration = static_cast<double>(film.trajectory.frames.size()) / film.trajectory.fps;
  options.frame_every = duration / kFilmstripFrames;
  const std::string target = (fs::path(folder) / "best.mp4").string();
  auto movie = write_movie(robot, film.trajectory, target, options);
  if (!movie) return movie.diagnostics();
  if (static_cast<int>(movie->stills.size()) < kFilmstripFrames)
    return core::error_at(target, 0, 0, "the movie gave " + std::to_string(movie->stills.size()) + " stills, " +
                                            std::to_string(kFilmstripFrames) + " were asked for");

  film.movie = fs::path(movie->path).filename().string();
  film.movie_type = fs::path(movie->path).extension() == ".webm" ? "video/webm" : "video/mp4";
  film.notes = movie->notes;
  for (int i = 0; i < kFilmstripFrames; ++i) {
    const Still& s = movie->stills[static_cast<std::size_t>(i)];
    const std::string src = "frames/" + fs::path(s.path).filename().string();
    film.filmstrip.push_back({{src, kMovieWidth, kMovieHeight, "the best robot at " + core::format_fixed(s.time, 2) + " s"},
                              s.time});
  }
  for (std::size_t i = kFilmstripFrames; i < movie->stills.size(); ++i) {
    std::error_code ignored;
    fs::remove(movie->stills[i].path, ignored);
  }
  film.poster = film.filmstrip[kFilmstripFrames / 2].picture;
  return film;
}

core::Result<StillCamera> StillCamera::create() {
  render::RendererDef def;
  def.width = kStillWidth;
  def.height = kStillHeight;
  auto renderer = render::Renderer::create(def, render::builtin_shaders());
  if (!renderer) return renderer.diagnostics();
  return StillCamera(std::move(renderer).value());
}

core::Result<std::string> StillCamera::png(const robot::Robot& robot, const robot::Geometry& geometry) {
  // closer and a little higher than the movie's camera: a card shows the body, not the ground
  render::CameraDef camera;
  camera.elevation = kStillElevation;
  camera.tilt = kStillTilt;
  camera.margin = kStillMargin;
  camera.min_radius = 2.0 * geometry.edge;
  auto image = render_still(m_renderer, robot, camera, geometry);
  if (!image) return image.diagnostics();
  return video::encode_png(*image);
}

}  // namespace adam::app
