#pragma once
// A movie of MovieOptions in the making: its renderer, its file and its stills, opened in
// that order after the request is checked. Destroyed before finish(), it leaves nothing
// behind.

#include <memory>
#include <optional>
#include <string>

#include "core/result.h"
#include "media/detail/frames.h"
#include "media/detail/stills.h"
#include "media/movie.h"
#include "render/renderer.h"

namespace adam::media::detail {

class MovieRun {
 public:
  static core::Result<std::unique_ptr<MovieRun>> open(const std::string& path, const MovieOptions& options);

  render::Renderer& renderer() { return m_renderer; }

  /// Appends `frame`, drawn `since_start` s after the movie's first frame at episode time
  /// `t`, and writes it as the stills whose time it has reached.
  core::Result<bool> add(core::Image frame, double since_start, double t);

  /// The movie under its final name, with its stills.
  core::Result<Movie> finish();

 private:
  MovieRun(render::Renderer renderer, const MovieOptions& options)
      : m_renderer(std::move(renderer)), m_stills(options) {}
  render::Renderer m_renderer;
  StillWriter m_stills;
  std::optional<MovieFile> m_file;
};

}  // namespace adam::media::detail
