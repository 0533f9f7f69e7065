#pragma once
// MP4 with its index first. OpenCV's FFmpeg backend writes the index (moov) after the
// media data (mdat), so a browser must fetch the whole file before it can play; copying
// the streams through libavformat's MP4 muxer with movflags=+faststart moves moov ahead.

#include <string>

namespace adam::video::detail {

struct Remux {
  std::string failure;        ///< empty on success, else why not
  bool input_broken = false;  ///< the failure was in reading `in`, which is then no movie either
};

/// Copies the streams of the MP4 `in` into a new MP4 `out` whose moov precedes its mdat
/// (no re-encoding). On failure `out` may hold a partial file, which the caller removes;
/// `in` still plays (index last) unless the failure says it is broken.
Remux remux_faststart(const std::string& in, const std::string& out);

}  // namespace adam::video::detail
