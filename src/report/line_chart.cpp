#include "report/line_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "report/svg.h"
#include "report/ticks.h"

namespace adam::report {

namespace {

constexpr double kLeft = 70.0;    // room for y tick labels and the y label
constexpr double kRight = 20.0;
constexpr double kTop = 44.0;     // room for the legend
constexpr double kBottom = 50.0;  // room for x tick labels and the x label
constexpr std::size_t kMarkersUpTo = 40;
const char* const kFrame = "#444";
const char* const kGrid = "#e6e6e6";
const char* const kLabel = "#333";

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
};

// the legend's entries, left to right, wrapping when the row is full
void legend(Svg& svg, const LineChart& chart, double plot_width) {
  struct Entry {
    std::string label;
    Stroke stroke;
  };
  std::vector<Entry> entries;
  for (const auto& s : chart.series) entries.push_back({s.label, {s.colour, s.width, ""}});
  for (const auto& r : chart.references) entries.push_back({r.label, {r.colour, 1.5, r.dash}});
  double x = kLeft;
  double y = 16.0;
  for (const auto& e : entries) {
    const double w = 30.0 + text_width(e.label, 12.0) + 22.0;  // sample + text + gap
    if (x > kLeft && x + w > kLeft + plot_width) {
      x = kLeft;
      y += 17.0;
    }
    svg.line(x, y - 4.0, x + 24.0, y - 4.0, e.stroke);
    svg.text(x + 30.0, y, e.label, {12.0, Anchor::start, kLabel});
    x += w;
  }
}

}  // namespace

std::string draw_line_chart(const LineChart& chart) {
  Svg svg(chart.width, chart.height, chart.title);
  const double pw = chart.width - kLeft - kRight;
  const double ph = chart.height - kTop - kBottom;

  // 1. ranges over every finite value and reference
  Range xr, yr;
  for (const auto& s : chart.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.y[i])) continue;
      xr.add(s.x[i]);
      yr.add(s.y[i]);
    }
  }
  for (const auto& b : chart.bands) {
    const std::size_t n = std::min({b.x.size(), b.lo.size(), b.hi.size()});
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(b.lo[i]) || !std::isfinite(b.hi[i])) continue;
      xr.add(b.x[i]);
      yr.add(b.lo[i]);
      yr.add(b.hi[i]);
    }
  }
  for (const auto& r : chart.references) yr.add(r.y);
  if (xr.empty()) xr = {0.0, 1.0};
  if (yr.empty()) yr = {0.0, 1.0};
  if (chart.y_from_zero) yr.add(0.0);
  const Axis xa = nice_axis(xr.lo, xr.hi, 8, chart.integer_x);
  const Axis ya = nice_axis(yr.lo, yr.hi, 5, chart.integer_y);
  const auto px = [&](double v) { return kLeft + (v - xa.lo) / (xa.hi - xa.lo) * pw; };
  const auto py = [&](double v) { return kTop + ph - (v - ya.lo) / (ya.hi - ya.lo) * ph; };

  // 2. grid, ticks and labels
  const TextStyle tick_text{11.0, Anchor::middle, kLabel};
  for (const double t : xa.ticks) {
    svg.line(px(t), kTop, px(t), kTop + ph, {kGrid, 1.0, ""});
    svg.line(px(t), kTop + ph, px(t), kTop + ph + 5.0, {kFrame, 1.0, ""});
    svg.text(px(t), kTop + ph + 18.0, tick_label(xa, t), tick_text);
  }
  for (const double t : ya.ticks) {
    svg.line(kLeft, py(t), kLeft + pw, py(t), {kGrid, 1.0, ""});
    svg.line(kLeft - 5.0, py(t), kLeft, py(t), {kFrame, 1.0, ""});
    svg.text(kLeft - 8.0, py(t) + 4.0, tick_label(ya, t), {11.0, Anchor::end, kLabel});
  }
  svg.text(kLeft + pw / 2.0, chart.height - 10.0, chart.x_label, {12.5, Anchor::middle, kLabel});
  svg.text(18.0, kTop + ph / 2.0, chart.y_label, {12.5, Anchor::middle, kLabel, false, -90.0});

  // 3. bands and references under the data, then the series
  for (const auto& b : chart.bands) {
    std::vector<Point> upper, lower;
    const std::size_t n = std::min({b.x.size(), b.lo.size(), b.hi.size()});
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(b.lo[i]) || !std::isfinite(b.hi[i]) || !std::isfinite(b.x[i])) continue;
      upper.push_back({px(b.x[i]), py(b.hi[i])});
      lower.push_back({px(b.x[i]), py(b.lo[i])});
    }
    upper.insert(upper.end(), lower.rbegin(), lower.rend());
    svg.polygon(upper, b.colour, b.opacity, "band", b.label);
  }
  for (const auto& r : chart.references)
    svg.line(kLeft, py(r.y), kLeft + pw, py(r.y), {r.colour, 1.5, r.dash});
  for (const auto& s : chart.series) {
    std::vector<Point> points;
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.y[i]) || !std::isfinite(s.x[i])) continue;
      if (s.step && !points.empty()) points.push_back({px(s.x[i]), points.back().y});
      points.push_back({px(s.x[i]), py(s.y[i])});
    }
    svg.polyline(points, {s.colour, s.width, ""}, "series", s.label);
    if (n <= kMarkersUpTo)
      for (std::size_t i = 0; i < n; ++i)
        if (std::isfinite(s.y[i]) && std::isfinite(s.x[i])) svg.circle(px(s.x[i]), py(s.y[i]), 2.5, s.colour);
  }

  // 4. the frame on top, then the legend
  const Stroke frame{kFrame, 1.0, ""};
  svg.line(kLeft, kTop + ph, kLeft + pw, kTop + ph, frame);
  svg.line(kLeft, kTop, kLeft, kTop + ph, frame);
  legend(svg, chart, pw);
  return svg.str();
}

}  // namespace adam::report
