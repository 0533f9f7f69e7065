#include "report/ticks.h"

#include <algorithm>
#include <cmath>

#include "core/numbers.h"

namespace adam::report {

Axis nice_axis(double lo, double hi, int target, bool integer) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = hi = 0.0;
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(hi))) {
    // one value: a span that shows it away from the frame
    const double pad = lo == 0.0 ? 1.0 : std::abs(lo) * 0.5;
    lo = lo == 0.0 ? 0.0 : lo - pad;
    hi = hi + pad;
  }
  target = std::max(1, target);
  const double raw = (hi - lo) / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * magnitude;
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * magnitude >= raw * (1.0 - 1e-9)) {
      step = m * magnitude;
      break;
    }
  }
  if (integer) step = std::max(1.0, std::round(step));

  Axis axis;
  axis.step = step;
  axis.lo = std::floor(lo / step + 1e-9) * step;
  axis.hi = std::ceil(hi / step - 1e-9) * step;
  if (axis.hi <= axis.lo) axis.hi = axis.lo + step;
  const auto n = static_cast<int>(std::lround((axis.hi - axis.lo) / step));
  for (int i = 0; i <= n; ++i) {
    const double v = axis.lo + i * step;
    axis.ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  }
  // decimals that show the step exactly (2.5e-2 needs 3)
  int decimals = 0;
  while (decimals < 9 && std::abs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) >
                             1e-6 * step * std::pow(10.0, decimals))
    ++decimals;
  axis.decimals = decimals;
  return axis;
}

std::string tick_label(const Axis& axis, double value) { return core::format_fixed(value, axis.decimals); }

}  // namespace adam::report
