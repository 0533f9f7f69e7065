#pragma once
// Text written onto frames: captions, white lines on a translucent dark band in the
// top-left corner, and labels, short texts placed at given points; both sized to the
// picture.

#include <string>
#include <vector>

#include "core/image.h"

namespace adam::video {

/// Writes `lines` (ASCII) onto `image`, one under the other.
void draw_caption(core::Image& image, const std::vector<std::string>& lines);

/// A text whose box is centred horizontally on (x, y) px, with its bottom at y.
struct Label {
  double x = 0.0;  ///< px from the left edge
  double y = 0.0;  ///< px from the top edge
  std::string text;
};

/// Writes each label (ASCII, small, on its own translucent dark box) at its point, moved
/// inside the picture and, when it would cover an earlier label, moved up (or down) past
/// it, so that every label stays legible. Labels whose point lies far outside are left out.
void draw_labels(core::Image& image, const std::vector<Label>& labels);

}  // namespace adam::video
