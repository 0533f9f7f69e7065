#pragma once
// Settings of an evolution run, with defaults and the allowed range of every field. The
// caller reads them from a file and checks them with validate() before a run starts.

#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "robot/assemble.h"

namespace adam::evo {

/// Ranges that random values and mutated values of the genome stay in. The hinge angle
/// always stays in [-90, 90] deg and the phase in [0, 360) deg.
struct GeneRanges {
  double max_amplitude = 60.0;  ///< deg, amplitudes are in [0, max_amplitude]; in [0, 180]
  double min_frequency = 0.5;   ///< Hz, in [0, 10]
  double max_frequency = 2.0;   ///< Hz, in [min_frequency, 10]; equal to min_frequency fixes it
  /// 1: the powered modules of a robot oscillate at one frequency, the robot's (that of its
  /// first powered module), which mutation moves for all of them; 0: each at its own
  int one_frequency = 1;

  bool operator==(const GeneRanges&) const = default;
};

/// Rates are probabilities per child unless they say otherwise; sigmas are fractions of
/// the value's range (angle 180 deg, amplitude max_amplitude, frequency max - min,
/// phase 360 deg).
struct MutationConfig {
  double number_rate = 1.0;        ///< per number: Gaussian noise is added; in [0, 1]
  double angle_sigma = 0.03;       ///< in [0, 1]; small: a bent hinge swings its whole limb
  double amplitude_sigma = 0.05;   ///< in [0, 1]
  double frequency_sigma = 0.05;   ///< in [0, 1]
  double phase_sigma = 0.05;       ///< in [0, 1]
  /// per child: every sigma is scaled by one factor drawn log-uniformly from
  /// [smallest_scale, 1], so that some children take the small steps that tune a gait
  /// near its optimum; 1: every child at the full sigmas (nothing is drawn); in (0, 1]
  double smallest_scale = 1.0;
  double parent_face_rate = 0.02;  ///< per non-root module: moved to another free face of its parent; in [0, 1]
  double child_face_rate = 0.02;   ///< per non-root module: attached by another of its free faces; in [0, 1]
  double orient_rate = 0.02;       ///< per non-root module: another orient; in [0, 1]
  double kind_rate = 0.05;         ///< per module: another joint kind; in [0, 1]
  double delete_rate = 0.15;       ///< a limb (a non-root module and its subtree) is removed; in [0, 1]
  double grow_rate = 0.15;         ///< a new random module is grown on a free face; in [0, 1]

  bool operator==(const MutationConfig&) const = default;
};

struct Config {
  int population = 50;          ///< individuals, in [2, 10000]
  int iterations = 300;         ///< iterations of `population` children each, in [0, 1000000]
  double crossover_rate = 0.5;  ///< probability that a child starts as a crossover, in [0, 1]
  MutationConfig mutation;
  GeneRanges genes;
  int min_random_modules = 2;  ///< modules of a random robot, in [1, max_random_modules]
  int max_random_modules = 8;  ///< in [min_random_modules, max_modules]
  int max_modules = 20;        ///< modules of any robot; a child above it is invalid; in [1, 200]
  /// episodes per robot, the nominal one and robust_evaluations - 1 under perturbed
  /// conditions (runs::robust_conditions); the fitness is the least distance; in [1, 16]
  int robust_evaluations = 3;
  /// 1: members are ranked by fitness and body age together (rank_by_fitness_and_age),
  /// so a new body is not outranked by older, better tuned ones; 0: by fitness alone
  int protect_new_bodies = 1;
  /// a child that would rank among the verify_top best of the population and its own
  /// batch, or a member that climbs among them, also runs the reference conditions of
  /// `adam verify`
  /// (Evaluator::evaluate_reference), and its fitness is the least distance of all its
  /// episodes; 0: no child does; in [0, 10000]
  int verify_top = 10;
  /// a verified robot that `adam verify` would call fragile with this robust ratio fails
  /// (judged_agreement; 0.75 is sim::kRobustRatio); 0: none fails for it, the default
  /// until it costs less distance than it did (docs/physics.md, section 7); in [0, 1]
  double verify_agreement = 0.0;
  // how evaluation is spread (process_pool.h); results do not depend on these, except
  // that an evaluation hitting the time limit scores 0
  int workers = 0;                  ///< evaluation processes, in [0, 256]; 0 = one per core
  double worker_time_limit = 30.0;  ///< s, an evaluation running longer scores 0; in (0, 86400]
  robot::Geometry geometry;         ///< module size for the validity checks (the simulation's)
};

bool operator==(const Config& a, const Config& b);

/// One field of the config as a file knows it: the single table that the config reader,
/// the config writer, validate() and the README's key table all follow.
struct ConfigField {
  const char* key;   ///< path below [evolution]: "population", "mutation.number_rate"
  const char* unit;  ///< "s", "deg", "Hz", or "" for counts, rates and fractions
  const char* doc;
  double min;
  double max;
  bool integer;
  bool open_min = false;               ///< the range is (min, max]
  const char* min_field = nullptr;     ///< the lower bound is this field's value, when that is valid
  const char* max_field = nullptr;     ///< the upper bound is this field's value, when that is valid
  double* (*real)(Config&) = nullptr;  ///< null for whole-number fields
  int* (*whole)(Config&) = nullptr;    ///< null for real fields
};

/// In validation order: a field bounded by another comes after it.
const std::vector<ConfigField>& config_fields();

double get(const Config& c, const ConfigField& f);
/// `v` as the field's messages and tables print it: whole numbers in full.
std::string format_value(const ConfigField& f, double v);
void set(Config& c, const ConfigField& f, double value);

/// One error per field outside its range, naming the field, the value and the range.
core::Diagnostics validate(const Config& config);

}  // namespace adam::evo
