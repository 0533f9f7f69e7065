#pragma once
// Line charts of values over iterations: framed axes with ticks and a light grid, axis
// labels with units, a legend above the plot, and horizontal reference lines (the
// baselines). Series with few points get a marker on each point so that a single value
// still shows.

#include <string>
#include <vector>

namespace adam::report {

struct Series {
  std::string label;
  std::vector<double> x;        ///< (npoint)
  std::vector<double> y;        ///< (npoint); non-finite values are left out
  std::string colour = "#1f4e9c";
  double width = 2.0;           ///< px
  bool step = false;            ///< draw as steps (a value holds until the next x)
};

/// A shaded band between two curves, e.g. a confidence interval about a series.
struct Band {
  std::string label;            ///< what it is, for its data-label ("95 % interval of the mean")
  std::vector<double> x;        ///< (npoint)
  std::vector<double> lo;       ///< (npoint); points where either bound is not finite are left out
  std::vector<double> hi;       ///< (npoint)
  std::string colour = "#1f4e9c";
  double opacity = 0.18;        ///< of its fill, in [0, 1]
};

/// A horizontal line across the plot at `y`.
struct Reference {
  std::string label;
  double y = 0.0;
  std::string colour = "#888";
  std::string dash = "6 4";
};

struct LineChart {
  std::string title;            ///< for the SVG's <title> (what a screen reader says)
  std::string x_label;          ///< with its unit, e.g. "iteration"
  std::string y_label;          ///< with its unit, e.g. "distance (m)"
  std::vector<Series> series;
  std::vector<Band> bands;      ///< drawn under the series; not in the legend
  std::vector<Reference> references;
  int width = 760;              ///< px
  int height = 340;             ///< px
  bool integer_x = true;        ///< whole-number ticks on x
  bool integer_y = false;       ///< whole-number ticks on y
  bool y_from_zero = true;      ///< the y axis starts at 0 (or below, for negative data)
};

/// The chart as a standalone SVG document. Every data point of a series is a vertex of
/// one polyline of class "series"; each band is one polygon of class "band", along its
/// upper bound and back along its lower one.
std::string draw_line_chart(const LineChart& chart);

}  // namespace adam::report
