#pragma once
// The path of a robot's centre of mass seen from above, at equal scale on both axes so
// that a turn looks like a turn: the settling phase dashed, the timed phase solid, its
// start and end marked, and the straight line whose length is the fitness.

#include <string>

#include "sim/trajectory.h"

namespace adam::report {

struct PathPlot {
  std::string title = "Top-down path of the centre of mass";
  int width = 460;   ///< px
  int height = 420;  ///< px
};

/// The trajectory's centre of mass in the ground plane as a standalone SVG document.
/// Every recorded frame is a vertex of a polyline of class "series".
std::string draw_path_plot(const sim::Trajectory& trajectory, const PathPlot& plot = {});

}  // namespace adam::report
