#pragma once
// The hand-made robots every run is measured against (examples/caterpillar.adam and
// examples/quadruped.adam), compiled into the binary so that a run needs no files.

#include <string>
#include <vector>

#include "core/embedded.h"
#include "core/result.h"
#include "robot/assemble.h"
#include "robot/robot.h"

namespace adam::runs {

const std::vector<core::EmbeddedFile>& embedded_baselines();

struct Baseline {
  std::string name;    ///< "caterpillar"
  std::string script;  ///< its text
  robot::Robot robot;
};

/// The baselines, parsed and checked with the run's module size.
core::Result<std::vector<Baseline>> load_baselines(const robot::Geometry& geometry);

}  // namespace adam::runs
