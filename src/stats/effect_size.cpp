#include "stats/effect_size.h"

#include <algorithm>
#include <stdexcept>

#include "stats/rank_test.h"

namespace adam::stats {

double vargha_delaney_a12(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.empty() || y.empty()) throw std::invalid_argument("A12 needs two non-empty samples");
  // U counts the pairs x wins, ties one half: A12 is the share of all m n pairs
  const double u = mann_whitney(x, y).u;
  return u / (static_cast<double>(x.size()) * static_cast<double>(y.size()));
}

Magnitude a12_magnitude(double a12) {
  // the thresholds as values of A (not of |A - 0.5|, whose rounding would put 0.71 below 0.21)
  const double a = std::max(a12, 1.0 - a12);
  if (a < 0.56) return Magnitude::negligible;
  if (a < 0.64) return Magnitude::small;
  if (a < 0.71) return Magnitude::medium;
  return Magnitude::large;
}

std::string magnitude_name(Magnitude magnitude) {
  switch (magnitude) {
    case Magnitude::negligible: return "negligible";
    case Magnitude::small: return "small";
    case Magnitude::medium: return "medium";
    case Magnitude::large: return "large";
  }
  return "negligible";
}

}  // namespace adam::stats
