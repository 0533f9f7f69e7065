#pragma once
// Random genomes: single modules, control values, and whole robots grown one module at a
// time on random free faces.

#include <optional>

#include "core/rng.h"
#include "evo/config.h"
#include "robot/robot.h"

namespace adam::evo {

/// Random amplitude, frequency and phase within `genes`.
void randomize_control(robot::Module& module, core::Rng& rng, const GeneRanges& genes);

/// The frequency of the robot's first powered module (module order, root first): the
/// robot's frequency under genes.one_frequency. None without a powered module.
std::optional<double> first_frequency(const robot::Robot& robot);

/// Every powered module of `robot` oscillates at `hz`.
void set_frequency(robot::Robot& robot, double hz);

/// A module with a random kind, angle and (when powered) control; attachment fields unset.
robot::Module random_module(core::Rng& rng, const GeneRanges& genes);

/// Attaches a random module to a random free face of a random module (every free face of
/// the robot equally likely) by a random face of its own with a random orient. Returns the
/// new module's index, or -1 when the robot has no free face.
int grow_random_module(robot::Robot& robot, core::Rng& rng, const GeneRanges& genes);

/// A valid robot of min_random_modules to max_random_modules modules. Modules are grown
/// one at a time; a module that makes the robot invalid is drawn again, and a robot that
/// cannot be finished is started again. Under genes.one_frequency its powered modules
/// oscillate at the frequency drawn for the first of them.
robot::Robot random_robot(core::Rng& rng, const Config& config);

}  // namespace adam::evo
