#include "report/box_plot.h"

#include <algorithm>
#include <cmath>

#include "report/svg.h"
#include "report/ticks.h"
#include "stats/describe.h"

namespace adam::report {

namespace {

constexpr double kLeft = 70.0;    // room for y tick labels and the y label
constexpr double kRight = 20.0;
constexpr double kTop = 44.0;     // room for the legend
constexpr double kBottom = 50.0;  // room for the group labels
const char* const kFrame = "#444";
const char* const kGrid = "#e6e6e6";
const char* const kLabel = "#333";

std::vector<double> finite(const std::vector<double>& values) {
  std::vector<double> out;
  for (const double v : values)
    if (std::isfinite(v)) out.push_back(v);
  return out;
}

// a label cut to the width it has, with an ellipsis
std::string fitted(const std::string& label, double width, double size) {
  if (text_width(label, size) <= width) return label;
  std::string cut = label;
  while (!cut.empty() && text_width(cut + "\u2026", size) > width) {
    // drop the last letter: its UTF-8 continuation bytes, then its first byte
    while (!cut.empty() && (static_cast<unsigned char>(cut.back()) & 0xC0) == 0x80) cut.pop_back();
    if (!cut.empty()) cut.pop_back();
  }
  return cut + "\u2026";
}

}  // namespace

std::string draw_box_plot(const BoxPlot& plot) {
  Svg svg(plot.width, plot.height, plot.title);
  const double pw = plot.width - kLeft - kRight;
  const double ph = plot.height - kTop - kBottom;

  // 1. the y range over every value and reference
  std::vector<double> all;
  for (const auto& g : plot.groups)
    for (const double v : finite(g.values)) all.push_back(v);
  for (const auto& r : plot.references) all.push_back(r.y);
  if (plot.y_from_zero || all.empty()) all.push_back(0.0);
  const auto [lo, hi] = std::minmax_element(all.begin(), all.end());
  const Axis ya = nice_axis(*lo, *hi, 5, false);
  const auto py = [&](double v) { return kTop + ph - (v - ya.lo) / (ya.hi - ya.lo) * ph; };

  // 2. grid, ticks and the y label
  for (const double t : ya.ticks) {
    svg.line(kLeft, py(t), kLeft + pw, py(t), {kGrid, 1.0, ""});
    svg.line(kLeft - 5.0, py(t), kLeft, py(t), {kFrame, 1.0, ""});
    svg.text(kLeft - 8.0, py(t) + 4.0, tick_label(ya, t), {11.0, Anchor::end, kLabel});
  }
  svg.text(18.0, kTop + ph / 2.0, plot.y_label, {12.5, Anchor::middle, kLabel, false, -90.0});
  for (const auto& r : plot.references) svg.line(kLeft, py(r.y), kLeft + pw, py(r.y), {r.colour, 1.5, r.dash});

  // 3. a box, its whiskers and its points per group
  const double slot = pw / static_cast<double>(std::max<std::size_t>(1, plot.groups.size()));
  const double box = std::min(90.0, slot * 0.45);
  for (std::size_t k = 0; k < plot.groups.size(); ++k) {
    const BoxGroup& g = plot.groups[k];
    const double cx = kLeft + slot * (static_cast<double>(k) + 0.5);
    svg.text(cx, kTop + ph + 20.0, fitted(g.label, slot - 8.0, 12.5), {12.5, Anchor::middle, kLabel});
    const std::vector<double> values = finite(g.values);
    svg.text(cx, kTop + ph + 36.0, std::to_string(values.size()) + (values.size() == 1 ? " run" : " runs"),
             {11.0, Anchor::middle, "#666"});
    if (values.empty()) continue;
    const stats::FiveNumbers f = stats::five_numbers(values);
    const Stroke edge{g.colour, 1.5, ""};
    svg.line(cx, py(f.low_whisker), cx, py(f.q1), edge);
    svg.line(cx, py(f.q3), cx, py(f.high_whisker), edge);
    svg.line(cx - box / 4.0, py(f.low_whisker), cx + box / 4.0, py(f.low_whisker), edge);
    svg.line(cx - box / 4.0, py(f.high_whisker), cx + box / 4.0, py(f.high_whisker), edge);
    svg.rect(cx - box / 2.0, py(f.q3), box, std::max(0.0, py(f.q1) - py(f.q3)), "#ffffff", &edge, "box", g.label);
    svg.line(cx - box / 2.0, py(f.median), cx + box / 2.0, py(f.median), {g.colour, 3.0, ""});
    // points in the golden-ratio sequence across the box: spread evenly, the same every time
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double spread = std::fmod(static_cast<double>(i) * 0.6180339887498949, 1.0) - 0.5;
      const Stroke ring{"#ffffff", 0.8, ""};
      svg.circle(cx + spread * box * 0.8, py(values[i]), 3.6, g.colour, &ring, "point", g.label);
    }
  }

  // 4. the frame, then the legend of the references
  const Stroke frame{kFrame, 1.0, ""};
  svg.line(kLeft, kTop + ph, kLeft + pw, kTop + ph, frame);
  svg.line(kLeft, kTop, kLeft, kTop + ph, frame);
  double x = kLeft;
  for (const auto& r : plot.references) {
    svg.line(x, 12.0, x + 24.0, 12.0, {r.colour, 1.5, r.dash});
    svg.text(x + 30.0, 16.0, r.label, {12.0, Anchor::start, kLabel});
    x += 30.0 + text_width(r.label, 12.0) + 22.0;
  }
  return svg.str();
}

}  // namespace adam::report
