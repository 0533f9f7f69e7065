#include "video/tile.h"

#include <opencv2/imgproc.hpp>

namespace adam::video {

core::Image tile(const std::vector<const core::Image*>& cells, int columns, int rows, int width, int height) {
  core::Image out(width, height);
  if (columns <= 0 || rows <= 0) return out;
  const int cell_w = width / columns;
  const int cell_h = height / rows;
  if (cell_w <= 0 || cell_h <= 0) return out;
  cv::Mat picture(height, width, CV_8UC3, out.rgb.data());
  for (std::size_t i = 0; i < cells.size() && i < static_cast<std::size_t>(columns * rows); ++i) {
    const core::Image* cell = cells[i];
    if (!cell || cell->width <= 0 || cell->height <= 0) continue;
    const int column = static_cast<int>(i) % columns;
    const int row = static_cast<int>(i) / columns;
    // OpenCV only reads the cell's pixels
    const cv::Mat from(cell->height, cell->width, CV_8UC3, const_cast<std::uint8_t*>(cell->rgb.data()));
    cv::Mat into = picture(cv::Rect(column * cell_w, row * cell_h, cell_w, cell_h));
    cv::resize(from, into, into.size(), 0.0, 0.0, cv::INTER_AREA);
  }
  return out;
}

}  // namespace adam::video
