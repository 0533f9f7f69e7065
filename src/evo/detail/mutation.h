#pragma once
// Mutation of a genome in place: structure first (a limb removed, a module grown), then
// per module a new joint kind, parent face, child face and orient, then Gaussian noise on
// every number. Under genes.one_frequency the robot's frequency is one number: one draw
// moves it, and every powered module, old or new, oscillates at it. The result may be
// invalid (modules that intersect, too many modules); the caller checks it.
//
// A grown module goes on a free face, one that holds nothing and that no other module
// blocks, and a new parent face, child face or orient swings a limb to where it fits
// (placement.h). Without that, most growths and most attachment changes on
// a robot of ten modules would give invalid children, which are thrown away.

#include "core/rng.h"
#include "evo/config.h"
#include "robot/robot.h"

namespace adam::evo {

/// What one mutation did, for the tests and the statistics.
struct MutationCounts {
  int deleted = 0;       ///< modules removed with the deleted limb
  int grown = 0;         ///< modules added (0 or 1)
  int kinds = 0;         ///< modules given another joint kind
  int parent_faces = 0;  ///< modules moved to another face of their parent
  int child_faces = 0;   ///< modules attached by another of their own faces
  int orients = 0;       ///< modules given another orient
  int numbers = 0;       ///< numbers whose value changed

  int total() const { return deleted + grown + kinds + parent_faces + child_faces + orients + numbers; }
};

/// `value` plus Gaussian noise of `sigma_fraction` times the width of [lo, hi], clamped
/// to [lo, hi].
double perturb_clamped(double value, double lo, double hi, double sigma_fraction, core::Rng& rng);

/// A phase in [0, 360) plus Gaussian noise of `sigma_fraction` times 360, wrapped back into
/// [0, 360): the phase is cyclic, so clamping would pile values up at the ends.
double perturb_phase(double phase, double sigma_fraction, core::Rng& rng);

/// Mutates `robot` as `config.mutation` says. Non-powered modules keep the unset control
/// values (robot::clear_unused_control), so a printed robot reads back identically.
MutationCounts mutate(robot::Robot& robot, core::Rng& rng, const Config& config);

}  // namespace adam::evo
