#include "video/caption.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace adam::video {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

// darken rather than fill, so that the scene stays faintly visible behind the text
void darken(cv::Mat& picture, const cv::Rect& box, double keep) {
  const cv::Rect inside = box & cv::Rect(0, 0, picture.cols, picture.rows);
  if (inside.empty()) return;
  cv::Mat behind = picture(inside);
  behind.convertTo(behind, -1, keep, 0.0);
}

int thickness_for(double scale) { return std::max(1, static_cast<int>(scale * 2.0 + 0.5) - 1); }

}  // namespace

void draw_caption(core::Image& image, const std::vector<std::string>& lines) {
  if (lines.empty() || image.width <= 0 || image.height <= 0) return;
  cv::Mat picture(image.height, image.width, CV_8UC3, image.rgb.data());
  const double scale = std::max(0.35, image.height / 480.0 * 0.55);
  const int thickness = thickness_for(scale);
  const int margin = std::max(4, image.height / 60);

  int baseline = 0;
  int width = 0;
  int line_height = 0;
  for (const auto& line : lines) {
    const cv::Size size = cv::getTextSize(line, kFont, scale, thickness, &baseline);
    width = std::max(width, size.width);
    line_height = std::max(line_height, size.height + baseline);
  }
  const int gap = line_height / 3;
  const int band_height = static_cast<int>(lines.size()) * (line_height + gap) + gap;
  darken(picture, cv::Rect(margin, margin, width + 2 * gap, band_height), 0.45);
  int y = margin + gap;
  for (const auto& line : lines) {
    y += line_height;
    cv::putText(picture, line, cv::Point(margin + gap, y - baseline), kFont, scale, cv::Scalar(255, 255, 255),
                thickness, cv::LINE_AA);
    y += gap;
  }
}

void draw_labels(core::Image& image, const std::vector<Label>& labels) {
  if (labels.empty() || image.width <= 0 || image.height <= 0) return;
  cv::Mat picture(image.height, image.width, CV_8UC3, image.rgb.data());
  const double scale = std::max(0.3, image.height / 480.0 * 0.4);
  const int thickness = thickness_for(scale * 0.8);
  std::vector<cv::Rect> taken;
  for (const auto& label : labels) {
    if (label.text.empty() || !std::isfinite(label.x) || !std::isfinite(label.y)) continue;
    if (label.x < -image.width || label.x > 2.0 * image.width || label.y < -image.height ||
        label.y > 2.0 * image.height)
      continue;
    int baseline = 0;
    const cv::Size size = cv::getTextSize(label.text, kFont, scale, thickness, &baseline);
    const int pad = std::max(1, size.height / 4);
    const int w = size.width + 2 * pad;
    const int h = size.height + baseline + 2 * pad;
    cv::Rect box(static_cast<int>(std::lround(label.x)) - w / 2, static_cast<int>(std::lround(label.y)) - h, w, h);
    box.x = std::clamp(box.x, 0, std::max(0, image.width - w));
    box.y = std::clamp(box.y, 0, std::max(0, image.height - h));
    // up past the labels it covers, or down when there is no room above
    const auto covers = [&](const cv::Rect& b) {
      return std::any_of(taken.begin(), taken.end(), [&](const cv::Rect& t) { return !(b & t).empty(); });
    };
    for (int tries = 0; covers(box) && tries < 64; ++tries) box.y -= h / 2 + 1;
    if (box.y < 0 || covers(box)) {
      box.y = std::clamp(static_cast<int>(std::lround(label.y)) - h, 0, std::max(0, image.height - h));
      for (int tries = 0; covers(box) && tries < 64 && box.y + h < image.height; ++tries) box.y += h / 2 + 1;
    }
    taken.push_back(box);
    darken(picture, box, 0.35);
    cv::putText(picture, label.text, cv::Point(box.x + pad, box.y + pad + size.height), kFont, scale,
                cv::Scalar(255, 255, 255), thickness, cv::LINE_AA);
  }
}

}  // namespace adam::video
