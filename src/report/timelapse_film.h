#pragma once
// The run's evolution in one movie (timelapse.mp4): its new best robots in the order they
// were found, each simulated again and filmed for a few seconds of its timed phase.

#include <string>

#include "core/result.h"
#include "report/stage.h"
#include "runs/run_folder.h"

namespace adam::report {

inline constexpr int kTimelapseRobots = 12;          ///< at most; the first and the last always among them
inline constexpr double kTimelapseSecondsEach = 2.0; ///< s of each robot's timed phase

/// Writes timelapse.mp4 into `stage`; returns its name in the folder.
core::Result<std::string> film_timelapse(const runs::RunFolder& folder, const ReportStage& stage);

}  // namespace adam::report
