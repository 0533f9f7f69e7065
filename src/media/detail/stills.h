#pragma once
// The PNG stills of one movie call: written as their frames come, all removed if the call
// fails.

#include <string>
#include <vector>

#include "core/image.h"
#include "core/result.h"
#include "media/movie.h"

namespace adam::media::detail {

class StillWriter {
 public:
  explicit StillWriter(const MovieOptions& options) : m_options(options) {}
  ~StillWriter();
  StillWriter(const StillWriter&) = delete;
  StillWriter& operator=(const StillWriter&) = delete;

  /// Creates the folder of the stills, if any are asked for.
  core::Result<bool> open();

  /// Writes `image` once for every still time that `since_start`, the frame's time since
  /// the movie's start, has reached; the still records the episode time `t`.
  core::Result<bool> offer(const core::Image& image, double since_start, double t);

  /// The stills written, which the destructor then leaves in place.
  std::vector<Still> keep();

 private:
  const MovieOptions& m_options;
  std::vector<Still> m_stills;
  std::size_t m_next = 0;
  bool m_kept = false;
  bool m_made_folder = false;  ///< the folder is this call's own
};

}  // namespace adam::media::detail
