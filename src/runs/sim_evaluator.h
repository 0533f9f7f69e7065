#pragma once
// Fitness by simulation: what the evolution's worker processes run for each robot.

#include "evo/evaluator.h"
#include "sim/settings.h"

namespace adam::runs {

/// Distance covered in the timed phase; a run that blew up scores 0 with its reason.
evo::EvaluateOne sim_evaluator(const sim::Settings& settings);

}  // namespace adam::runs
