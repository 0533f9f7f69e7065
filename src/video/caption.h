#pragma once
// Text written onto frames: white lines on a translucent dark band in the top-left
// corner, sized to the picture.

#include <string>
#include <vector>

#include "core/image.h"

namespace adam::video {

/// Writes `lines` (ASCII) onto `image`, one under the other.
void draw_caption(core::Image& image, const std::vector<std::string>& lines);

}  // namespace adam::video
