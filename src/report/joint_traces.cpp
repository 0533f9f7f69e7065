#include "report/joint_traces.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/math.h"
#include "core/numbers.h"
#include "report/svg.h"
#include "report/ticks.h"
#include "robot/module.h"

namespace adam::report {

namespace {

constexpr int kWidth = 760;
constexpr double kLeft = 70.0;
constexpr double kRight = 16.0;
constexpr double kTitle = 20.0;   // px above a panel's first strip
constexpr double kStrip = 52.0;   // px per quantity
constexpr double kGap = 8.0;
constexpr double kTicks = 24.0;   // time ticks under a panel's last strip
constexpr double kPanel = kTitle + 3.0 * kStrip + 2.0 * kGap + kTicks;
constexpr double kBottom = 26.0;  // the time axis label
constexpr double kStopTolerance = 1e-3;  // deg: a hinge held at its stop reads 89.9999...
const char* const kFrame = "#444";
const char* const kGrid = "#e6e6e6";
const char* const kLabel = "#333";
const char* const kActual = "#1f4e9c";
const char* const kTarget = "#8a94a3";
const char* const kTorque = "#2a7d3f";
const char* const kPower = "#b5541b";
const char* const kStop = "#c21f3a";

// the hinge's whole range, its stops at the strip's edges
const Axis kAngleAxis{-robot::kMaxAngle, robot::kMaxAngle, robot::kMaxAngle, {-robot::kMaxAngle, 0.0, robot::kMaxAngle}, 0};

using Quantity = std::function<double(const sim::HingeSample&)>;

struct Strip {
  double top = 0.0;
  Axis axis;
  double y(double v) const { return top + kStrip - (v - axis.lo) / (axis.hi - axis.lo) * kStrip; }
};

// the strip's y axis: its ticks, grid and label
Strip strip(Svg& svg, double top, const Axis& axis, const std::string& label) {
  Strip s{top, axis};
  // the ends' labels inside the strip, so that neighbouring strips' labels do not collide
  svg.text(kLeft - 6.0, s.y(axis.hi) + 8.0, tick_label(axis, axis.hi), {10.0, Anchor::end, kLabel});
  svg.text(kLeft - 6.0, s.y(axis.lo) - 1.0, tick_label(axis, axis.lo), {10.0, Anchor::end, kLabel});
  if (axis.lo < 0.0 && axis.hi > 0.0) {
    svg.line(kLeft, s.y(0.0), kWidth - kRight, s.y(0.0), {"#c9ced6", 1.0, ""});
    svg.text(kLeft - 6.0, s.y(0.0) + 3.5, tick_label(axis, 0.0), {10.0, Anchor::end, kLabel});
  }
  svg.line(kLeft, s.y(axis.hi), kWidth - kRight, s.y(axis.hi), {kGrid, 1.0, ""});
  svg.text(14.0, top + kStrip / 2.0, label, {10.0, Anchor::middle, kLabel, false, -90.0});
  const Stroke frame{kFrame, 1.0, ""};
  svg.line(kLeft, top, kLeft, top + kStrip, frame);
  svg.line(kLeft, top + kStrip, kWidth - kRight, top + kStrip, frame);
  return s;
}

}  // namespace

std::string joint_traces_svg(const sim::Trajectory& trajectory) {
  const std::size_t nhinge = trajectory.hinge_modules.size();
  const auto& frames = trajectory.frames;
  const int height = static_cast<int>(kPanel * static_cast<double>(std::max<std::size_t>(nhinge, 1)) + kBottom);
  Svg svg(kWidth, height, "Hinge angle, torque and power of every hinge over the episode");
  const double t0 = frames.empty() ? 0.0 : frames.front().time;
  double t1 = frames.empty() ? 1.0 : frames.back().time;
  if (!(t1 > t0)) t1 = t0 + 1.0;
  const double pw = kWidth - kLeft - kRight;
  const auto px = [&](double t) { return kLeft + (t - t0) / (t1 - t0) * pw; };
  const Axis time = nice_axis(t0, t1, 8);
  const auto has = [&](const sim::TrajectoryFrame& f, std::size_t h) { return h < f.hinges.size(); };
  const auto range = [&](std::size_t h, const Quantity& q) {
    double lo = 0.0, hi = 0.0;  // each strip shows 0
    for (const auto& f : frames)
      if (has(f, h) && std::isfinite(q(f.hinges[h]))) {
        lo = std::min(lo, q(f.hinges[h]));
        hi = std::max(hi, q(f.hinges[h]));
      }
    return nice_axis(lo, hi, 2);
  };
  const auto series = [&](const Strip& s, std::size_t h, const Quantity& q, const Stroke& stroke,
                          const std::string& label) {
    std::vector<Point> points;
    for (const auto& f : frames)
      if (has(f, h) && std::isfinite(q(f.hinges[h]))) points.push_back({px(f.time), s.y(q(f.hinges[h]))});
    svg.polyline(points, stroke, "series", label);
  };
  const Quantity angle = [](const sim::HingeSample& s) { return s.angle; };
  const Quantity target = [](const sim::HingeSample& s) { return s.target; };
  const Quantity torque = [](const sim::HingeSample& s) { return s.torque; };
  const Quantity power = [](const sim::HingeSample& s) { return s.torque * core::deg_to_rad(s.rate); };

  for (std::size_t h = 0; h < nhinge; ++h) {
    const double top = kPanel * static_cast<double>(h);
    const std::string path = sim::module_path(trajectory, static_cast<std::size_t>(trajectory.hinge_modules[h]));
    svg.rect(kLeft, top + kTitle, pw, 3.0 * kStrip + 2.0 * kGap, "#fff", nullptr, "joint", path);
    // the settling phase, lightly shaded under every strip
    if (trajectory.settle > t0)
      svg.rect(kLeft, top + kTitle, px(std::min(trajectory.settle, t1)) - kLeft, 3.0 * kStrip + 2.0 * kGap,
               "#f4f6f9");
    svg.text(kLeft, top + kTitle - 6.0, path, {12.0, Anchor::start, kLabel, true});
    svg.text(kWidth - kRight, top + kTitle - 6.0, "blue: angle, grey dashed: target, red dot: at its stop",
             {10.0, Anchor::end, "#5b6573"});
    for (const double t : time.ticks) {
      if (t < t0 - 1e-9 || t > t1 + 1e-9) continue;
      svg.line(px(t), top + kTitle, px(t), top + kTitle + 3.0 * kStrip + 2.0 * kGap, {kGrid, 1.0, ""});
      svg.text(px(t), top + kPanel - kTicks + 14.0, tick_label(time, t), {10.0, Anchor::middle, kLabel});
    }

    const Strip a = strip(svg, top + kTitle, kAngleAxis, "angle (°)");
    series(a, h, target, {kTarget, 1.2, "4 3"}, path + " target");
    series(a, h, angle, {kActual, 1.5, ""}, path + " angle");
    bool at_stop = false;
    for (const auto& f : frames) {
      const bool now = has(f, h) && std::fabs(f.hinges[h].angle) >= robot::kMaxAngle - kStopTolerance;
      if (now && !at_stop)
        svg.circle(px(f.time), a.y(std::clamp(f.hinges[h].angle, -robot::kMaxAngle, robot::kMaxAngle)), 3.0, kStop,
                   nullptr, "stop", path + " at its stop at " + core::format_fixed(f.time, 2) + " s");
      at_stop = now;
    }
    const Strip q = strip(svg, top + kTitle + kStrip + kGap, range(h, torque), "torque (N·m)");
    series(q, h, torque, {kTorque, 1.3, ""}, path + " torque");
    const Strip p = strip(svg, top + kTitle + 2.0 * (kStrip + kGap), range(h, power), "power (W)");
    series(p, h, power, {kPower, 1.3, ""}, path + " power");
  }
  svg.text(kLeft + pw / 2.0, height - 8.0, "time (s)", {12.5, Anchor::middle, kLabel});
  return svg.str();
}

}  // namespace adam::report
