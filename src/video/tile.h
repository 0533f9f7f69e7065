#pragma once
// Several pictures in one: each scaled into its cell of a grid, for movies that show a
// scene through more than one camera.

#include <vector>

#include "core/image.h"

namespace adam::video {

/// A `width` x `height` picture of `columns` x `rows` cells of (width / columns) x
/// (height / rows) px, filled row by row from `cells`; each cell's picture is scaled to
/// fit (area averaging), a null or missing cell stays black.
core::Image tile(const std::vector<const core::Image*>& cells, int columns, int rows, int width, int height);

}  // namespace adam::video
