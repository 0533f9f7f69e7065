#include "media/detail/movie_run.h"

namespace adam::media::detail {

core::Result<std::unique_ptr<MovieRun>> MovieRun::open(const std::string& path, const MovieOptions& options) {
  const video::VideoDef def = video_def(options, options.width, options.height);
  if (auto ok = video::check_video_def(def, path); !ok) return ok.diagnostics();
  auto renderer = open_renderer(options);
  if (!renderer) return renderer.diagnostics();
  std::unique_ptr<MovieRun> run(new MovieRun(std::move(renderer).value(), options));
  if (auto ok = run->m_stills.open(); !ok) return ok.diagnostics();
  auto file = MovieFile::open(path, def);
  if (!file) return file.diagnostics();
  run->m_file.emplace(std::move(file).value());
  return run;
}

core::Result<bool> MovieRun::add(core::Image frame, double since_start, double t) {
  if (auto ok = m_stills.offer(frame, since_start, t); !ok) return ok;
  return m_file->write(std::move(frame));
}

core::Result<Movie> MovieRun::finish() {
  auto movie = m_file->finish();
  if (!movie) return movie.diagnostics();
  movie->stills = m_stills.keep();
  return movie;
}

}  // namespace adam::media::detail
