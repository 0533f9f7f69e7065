#include "media/film.h"

#include <filesystem>

#include "video/video_writer.h"

namespace adam::media {

namespace fs = std::filesystem;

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
  for (int i = 0; i < kFilmstripFrames; ++i) options.still_times.push_back(duration * i / kFilmstripFrames);
  const std::string target = (fs::path(folder) / "best.mp4").string();
  auto movie = write_movie(robot, film.trajectory, target, options);
  if (!movie) return movie.diagnostics();
  if (static_cast<int>(movie->stills.size()) < kFilmstripFrames)
    return core::error_at(target, 0, 0, "the movie of " + std::to_string(movie->frames) + " frames is too short for " +
                                            std::to_string(kFilmstripFrames) + " stills");

  film.movie = fs::path(movie->path).filename().string();
  film.movie_type = video::mime_type(movie->path);
  film.notes = movie->notes;
  for (const Still& s : movie->stills)
    film.filmstrip.push_back({"frames/" + fs::path(s.path).filename().string(), s.time});
  return film;
}

}  // namespace adam::media
