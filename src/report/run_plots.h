#pragma once
// The plots of a run's progress, made from its log: fitness per iteration against the
// baselines, the size of the robots, the diversity of bodies, and the fitness of the
// best robot's ancestors.

#include <string>
#include <vector>

#include "evo/individual.h"
#include "evo/run_log.h"
#include "sim/trajectory.h"

namespace adam::report {

/// A plot as an SVG document and its size in px.
struct Plot {
  std::string svg;
  int width = 0;
  int height = 0;
};

/// A hand-made robot's distance under the run's settings.
struct BaselineLine {
  std::string name;
  double distance = 0.0;  ///< m
};

/// Best, median and mean fitness per iteration, with each baseline as a dashed line.
Plot fitness_plot(const std::vector<evo::LogRow>& log, const std::vector<BaselineLine>& baselines);

/// Mean modules per robot per iteration.
Plot modules_plot(const std::vector<evo::LogRow>& log);

/// Distinct body plans in the population per iteration, out of `population`.
Plot diversity_plot(const std::vector<evo::LogRow>& log, int population);

/// The top-down path of the centre of mass over an episode (path_plot.h).
Plot com_path_plot(const sim::Trajectory& trajectory);

/// Fitness of each ancestor against the iteration it was born in (`line` newest first,
/// as mother_line gives it).
Plot lineage_plot(const std::vector<evo::Record>& line);

}  // namespace adam::report
