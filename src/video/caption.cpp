#include "video/caption.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace adam::video {

void draw_caption(core::Image& image, const std::vector<std::string>& lines) {
  if (lines.empty() || image.width <= 0 || image.height <= 0) return;
  cv::Mat picture(image.height, image.width, CV_8UC3, image.rgb.data());
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const double scale = std::max(0.35, image.height / 480.0 * 0.55);
  const int thickness = std::max(1, static_cast<int>(scale * 2.0 + 0.5) - 1);
  const int margin = std::max(4, image.height / 60);

  int baseline = 0;
  int width = 0;
  int line_height = 0;
  for (const auto& line : lines) {
    const cv::Size size = cv::getTextSize(line, font, scale, thickness, &baseline);
    width = std::max(width, size.width);
    line_height = std::max(line_height, size.height + baseline);
  }
  const int gap = line_height / 3;
  const int band_height = static_cast<int>(lines.size()) * (line_height + gap) + gap;
  const cv::Rect band = cv::Rect(margin, margin, width + 2 * gap, band_height) & cv::Rect(0, 0, image.width, image.height);

  // darken the band rather than fill it, so the scene stays faintly visible behind the text
  cv::Mat behind = picture(band);
  behind.convertTo(behind, -1, 0.45, 0.0);
  int y = margin + gap;
  for (const auto& line : lines) {
    y += line_height;
    cv::putText(picture, line, cv::Point(margin + gap, y - baseline), font, scale, cv::Scalar(255, 255, 255),
                thickness, cv::LINE_AA);
    y += gap;
  }
}

}  // namespace adam::video
