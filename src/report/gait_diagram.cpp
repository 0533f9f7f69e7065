#include "report/gait_diagram.h"

#include <algorithm>
#include <cmath>

#include "core/numbers.h"
#include "report/svg.h"
#include "report/ticks.h"

namespace adam::report {

namespace {

constexpr int kWidth = 760;
constexpr double kRow = 16.0;     // px per cube
constexpr double kBar = 10.0;     // px, height of a contact bar
constexpr double kTop = 12.0;
constexpr double kBottom = 44.0;  // time ticks and the axis label
constexpr double kDuty = 58.0;    // px at the right for the duty factors
const char* const kFrame = "#444";
const char* const kGrid = "#e6e6e6";
const char* const kLabel = "#333";
const char* const kContact = "#1f4e9c";

}  // namespace

std::string gait_diagram_svg(const sim::Trajectory& trajectory, const sim::GaitStats& gait) {
  const std::size_t ncube = gait.cubes.size();
  std::vector<std::string> labels;
  double label_width = 60.0;
  for (std::size_t c = 0; c < ncube; ++c) {
    labels.push_back(sim::module_path(trajectory, c / 2) + (c % 2 ? " B" : " A"));
    label_width = std::max(label_width, text_width(labels.back(), 11.0));
  }
  const double left = std::min(label_width + 14.0, kWidth / 2.0);
  const double pw = kWidth - left - kDuty;
  const double ph = kRow * static_cast<double>(std::max<std::size_t>(ncube, 1));
  const int height = static_cast<int>(std::ceil(kTop + ph + kBottom));
  Svg svg(kWidth, height, "Ground contacts of every cube over the timed phase");

  // the timed phase: from the settle time over the seconds the statistics cover
  const double t0 = trajectory.settle;
  double t1 = t0 + gait.seconds;
  if (!(gait.seconds > 0.0) && !trajectory.frames.empty()) t1 = trajectory.frames.back().time;
  if (!(t1 > t0)) t1 = t0 + 1.0;
  const auto px = [&](double t) { return left + (std::clamp(t, t0, t1) - t0) / (t1 - t0) * pw; };

  const Axis axis = nice_axis(t0, t1, 8);
  for (const double t : axis.ticks) {
    if (t < t0 - 1e-9 || t > t1 + 1e-9) continue;
    svg.line(px(t), kTop, px(t), kTop + ph, {kGrid, 1.0, ""});
    svg.line(px(t), kTop + ph, px(t), kTop + ph + 5.0, {kFrame, 1.0, ""});
    svg.text(px(t), kTop + ph + 18.0, tick_label(axis, t), {11.0, Anchor::middle, kLabel});
  }
  svg.text(left + pw / 2.0, height - 8.0, "time (s)", {12.5, Anchor::middle, kLabel});
  svg.text(left + pw + kDuty - 4.0, kTop - 2.0, "duty", {10.0, Anchor::end, kLabel});

  for (std::size_t c = 0; c < ncube; ++c) {
    const double y = kTop + kRow * static_cast<double>(c);
    if (c % 2 == 0 && c > 0) svg.line(left, y, left + pw, y, {"#c9ced6", 1.0, ""});  // between modules
    svg.text(left - 8.0, y + kRow / 2.0 + 4.0, labels[c], {11.0, Anchor::end, kLabel});
    for (const auto& interval : gait.cubes[c].contacts) {
      const double x0 = px(interval.start), x1 = px(interval.end);
      if (!(x1 > x0)) continue;  // outside the timed phase
      svg.rect(x0, y + (kRow - kBar) / 2.0, x1 - x0, kBar, kContact, nullptr, "contact",
               labels[c] + ": " + core::format_fixed(interval.start, 2) + " to " + core::format_fixed(interval.end, 2) + " s");
    }
    svg.text(left + pw + kDuty - 4.0, y + kRow / 2.0 + 4.0,
             std::to_string(static_cast<int>(std::lround(100.0 * gait.cubes[c].duty_factor))) + " %",
             {11.0, Anchor::end, kLabel});
  }
  const Stroke frame{kFrame, 1.0, ""};
  svg.line(left, kTop + ph, left + pw, kTop + ph, frame);
  svg.line(left, kTop, left, kTop + ph, frame);
  return svg.str();
}

}  // namespace adam::report
