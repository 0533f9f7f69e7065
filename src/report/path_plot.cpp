#include "report/path_plot.h"

#include <algorithm>
#include <cmath>

#include "core/numbers.h"
#include "report/svg.h"
#include "report/ticks.h"

namespace adam::report {

namespace {

constexpr double kLeft = 64.0;
constexpr double kRight = 16.0;
constexpr double kTop = 40.0;
constexpr double kBottom = 46.0;
const char* const kFrame = "#444";
const char* const kGrid = "#e6e6e6";
const char* const kLabel = "#333";
const char* const kTimed = "#1f4e9c";
const char* const kSettle = "#aab4c4";
const char* const kStraight = "#555";
const char* const kStart = "#2a9d55";
const char* const kEnd = "#c0392b";

}  // namespace

std::string draw_path_plot(const sim::Trajectory& trajectory, const PathPlot& plot) {
  Svg svg(plot.width, plot.height, plot.title);
  const double pw = plot.width - kLeft - kRight;
  const double ph = plot.height - kTop - kBottom;

  // 1. the points, split at the end of settling (that frame belongs to both parts). Frame
  // times are sums of steps: the frame that ends settling may fall a rounding error short.
  std::vector<Point> settle, timed;
  for (const auto& f : trajectory.frames) {
    const Point p{f.com.x(), f.com.y()};
    if (f.time + 1e-9 < trajectory.settle) settle.push_back(p);
    else {
      if (timed.empty() && !settle.empty()) settle.push_back(p);
      timed.push_back(p);
    }
  }

  // 2. equal scale: the larger span sets metres per pixel, the other axis is widened
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
  bool first = true;
  for (const auto* part : {&settle, &timed})
    for (const auto& p : *part) {
      x0 = first ? p.x : std::min(x0, p.x);
      x1 = first ? p.x : std::max(x1, p.x);
      y0 = first ? p.y : std::min(y0, p.y);
      y1 = first ? p.y : std::max(y1, p.y);
      first = false;
    }
  const double span = std::max({x1 - x0, (y1 - y0) * pw / ph, 0.05}) * 1.15;  // m across the plot's width
  const double cx = (x0 + x1) / 2.0, cy = (y0 + y1) / 2.0;
  const Axis xa = nice_axis(cx - span / 2.0, cx + span / 2.0, 5);
  const double scale = pw / (xa.hi - xa.lo);  // px per m, both axes
  const double y_span = ph / scale;
  const Axis ya_ticks = nice_axis(cy - y_span / 2.0, cy + y_span / 2.0, 5);
  // the y axis keeps the x scale: its range is centred on the path, ticks inside it
  const double ylo = cy - y_span / 2.0;
  const auto px = [&](double v) { return kLeft + (v - xa.lo) * scale; };
  const auto py = [&](double v) { return kTop + ph - (v - ylo) * scale; };

  // 3. grid, ticks, labels
  for (const double t : xa.ticks) {
    svg.line(px(t), kTop, px(t), kTop + ph, {kGrid, 1.0, ""});
    svg.line(px(t), kTop + ph, px(t), kTop + ph + 5.0, {kFrame, 1.0, ""});
    svg.text(px(t), kTop + ph + 18.0, tick_label(xa, t), {11.0, Anchor::middle, kLabel});
  }
  for (const double t : ya_ticks.ticks) {
    if (py(t) < kTop - 0.5 || py(t) > kTop + ph + 0.5) continue;
    svg.line(kLeft, py(t), kLeft + pw, py(t), {kGrid, 1.0, ""});
    svg.line(kLeft - 5.0, py(t), kLeft, py(t), {kFrame, 1.0, ""});
    svg.text(kLeft - 8.0, py(t) + 4.0, tick_label(ya_ticks, t), {11.0, Anchor::end, kLabel});
  }
  svg.text(kLeft + pw / 2.0, plot.height - 10.0, "x (m)", {12.5, Anchor::middle, kLabel});
  svg.text(18.0, kTop + ph / 2.0, "y (m)", {12.5, Anchor::middle, kLabel, false, -90.0});

  // 4. the path, the straight line of the fitness, the two ends
  const auto to_px = [&](const std::vector<Point>& pts) {
    std::vector<Point> out;
    for (const auto& p : pts) out.push_back({px(p.x), py(p.y)});
    return out;
  };
  if (!settle.empty()) svg.polyline(to_px(settle), {kSettle, 1.5, ""}, "series", "settling");
  if (!timed.empty()) {
    const Point a = timed.front(), b = timed.back();
    svg.line(px(a.x), py(a.y), px(b.x), py(b.y), {kStraight, 1.2, "1.5 3.5"});
    svg.polyline(to_px(timed), {kTimed, 2.0, ""}, "series", "timed phase");
    const Stroke ring{"#fff", 1.5, ""};
    svg.circle(px(a.x), py(a.y), 5.0, kStart, &ring);
    svg.circle(px(b.x), py(b.y), 5.0, kEnd, &ring);
  }
  const Stroke frame{kFrame, 1.0, ""};
  svg.rect(kLeft, kTop, pw, ph, "none", &frame);

  // 5. the legend
  double x = kLeft;
  const double y = 18.0;
  const auto entry = [&](const Stroke& stroke, const std::string& label) {
    svg.line(x, y - 4.0, x + 22.0, y - 4.0, stroke);
    svg.text(x + 27.0, y, label, {12.0, Anchor::start, kLabel});
    x += 27.0 + text_width(label, 12.0) + 16.0;
  };
  const auto dot = [&](const char* colour, const std::string& label) {
    const Stroke ring{"#fff", 1.0, ""};
    svg.circle(x + 5.0, y - 4.0, 5.0, colour, &ring);
    svg.text(x + 14.0, y, label, {12.0, Anchor::start, kLabel});
    x += 14.0 + text_width(label, 12.0) + 16.0;
  };
  entry({kSettle, 1.5, ""}, "settling");
  entry({kTimed, 2.0, ""}, "timed phase");
  entry({kStraight, 1.2, "1.5 3.5"}, "distance");
  dot(kStart, "start");
  dot(kEnd, "end");
  return svg.str();
}

}  // namespace adam::report
