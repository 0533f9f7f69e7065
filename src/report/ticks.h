#pragma once
// Axis ranges and tick marks at "nice" values (1, 2, 2.5 or 5 times a power of ten), so
// that a reader can read a plot's values off its grid.

#include <string>
#include <vector>

namespace adam::report {

struct Axis {
  double lo = 0.0;            ///< the axis starts here (a tick)
  double hi = 1.0;            ///< and ends here (a tick), > lo
  double step = 0.2;          ///< between ticks
  std::vector<double> ticks;  ///< lo, lo + step, ..., hi
  int decimals = 1;           ///< enough to tell ticks apart
};

/// An axis that holds [lo, hi] with about `target` intervals. An empty or degenerate
/// range (lo == hi, or not finite) gets a span around it; `integer` keeps steps whole.
Axis nice_axis(double lo, double hi, int target = 5, bool integer = false);

/// A tick's label with the axis's decimals ("0.25", "100").
std::string tick_label(const Axis& axis, double value);

}  // namespace adam::report
