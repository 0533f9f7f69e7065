#pragma once
// Conditions an episode can run under: the robot and its settings stay, one thing that
// should not change what the robot does is changed. QuickStep visits the constraints in
// an order drawn from ODE's random seed; the ground is the same in every direction;
// friction coefficients are known to about 10 %; ODE's exact solver and a smaller step
// are closer to the equations than the nominal step. A distance that is a property of
// the robot survives all of them. Plain data.

#include <cstdint>
#include <string>

#include "sim/settings.h"

namespace adam::sim {

struct Condition {
  unsigned solver_seed = 0;     ///< dRandSetSeed before the episode (QuickStep's constraint order)
  double heading = 0.0;         ///< deg, the robot turned about the vertical before it is put down, in [-360, 360]
  double friction_scale = 1.0;  ///< times both friction coefficients, in [0.5, 2]
  bool exact_solver = false;    ///< ODE's dWorldStep instead of dWorldQuickStep
  int step_divisor = 1;         ///< the step is dt / step_divisor, in [1, 64]
};

/// "nominal", or what differs from it joined by ", ": "seed 2", "heading 45 deg",
/// "friction x0.9", "exact solver", "dt/4".
std::string condition_name(const Condition& c);

/// The settings an episode under `c` runs with (the friction and the step changed).
Settings apply(const Settings& settings, const Condition& c);

/// Empty when `c` is within its ranges, else what is wrong.
std::string check(const Condition& c);

/// Condition `k` (>= 1) of a robust evaluation keyed by `key`: a solver seed in
/// [1, 1000], a heading in [0, 360) deg (whole tenths) and both frictions scaled by a
/// factor in [0.9, 1.1] (whole thousandths), uniform, drawn from derive_seed(key, k). The same key and k give the
/// same condition in every process.
Condition perturbed_condition(std::uint64_t key, int k);

}  // namespace adam::sim
