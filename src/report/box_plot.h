#pragma once
// Box plots of a few samples side by side, with every value drawn as a point over its
// box: the box from the first to the third quartile with the median across it, whiskers to
// the most extreme values within 1.5 interquartile ranges (stats::five_numbers), and the
// points spread sideways in a fixed pattern so that equal values stay apart.

#include <string>
#include <vector>

#include "report/line_chart.h"

namespace adam::report {

struct BoxGroup {
  std::string label;            ///< under its box
  std::vector<double> values;   ///< non-finite values are left out
  std::string colour = "#1f4e9c";
};

struct BoxPlot {
  std::string title;            ///< for the SVG's <title>
  std::string y_label;          ///< with its unit
  std::vector<BoxGroup> groups;
  std::vector<Reference> references;  ///< horizontal lines, in the legend
  int width = 760;              ///< px
  int height = 360;             ///< px
  bool y_from_zero = true;
};

/// The plot as a standalone SVG document: each value a circle of class "point" whose
/// data-label is its group's label, each box a rect of class "box".
std::string draw_box_plot(const BoxPlot& plot);

}  // namespace adam::report
