#include "evo/config.h"

#include <cmath>
#include <string>

#include "core/numbers.h"

namespace adam::evo {

bool operator==(const Config& a, const Config& b) {
  return a.population == b.population && a.iterations == b.iterations && a.crossover_rate == b.crossover_rate &&
         a.mutation == b.mutation && a.genes == b.genes && a.min_random_modules == b.min_random_modules &&
         a.max_random_modules == b.max_random_modules && a.max_modules == b.max_modules &&
         a.robust_evaluations == b.robust_evaluations && a.protect_new_bodies == b.protect_new_bodies &&
         a.verify_top == b.verify_top && a.verify_agreement == b.verify_agreement &&
         a.workers == b.workers &&
         a.worker_time_limit == b.worker_time_limit && a.geometry.edge == b.geometry.edge &&
         a.geometry.cube_mass == b.geometry.cube_mass;
}

// the accessor pair of a real or a whole-number field
#define ADAM_REAL(member) [](Config& c) { return &c.member; }, nullptr
#define ADAM_WHOLE(member) nullptr, [](Config& c) { return &c.member; }

const std::vector<ConfigField>& config_fields() {
  // {key, unit, doc, min, max, integer, open_min, min_field, max_field, real, whole}
  static const std::vector<ConfigField> kFields = {
      {"population", "", "individuals in the population", 2, 10000, true, false, nullptr, nullptr,
       ADAM_WHOLE(population)},
      {"iterations", "", "iterations; each makes `population` children", 0, 1000000, true, false, nullptr, nullptr,
       ADAM_WHOLE(iterations)},
      {"crossover_rate", "", "probability that a child starts as a crossover of two parents", 0, 1, false, false,
       nullptr, nullptr, ADAM_REAL(crossover_rate)},
      {"mutation.number_rate", "", "per number: probability of Gaussian noise", 0, 1, false, false, nullptr, nullptr,
       ADAM_REAL(mutation.number_rate)},
      {"mutation.angle_sigma", "", "noise on initial angles, as a fraction of 180 deg", 0, 1, false, false, nullptr,
       nullptr, ADAM_REAL(mutation.angle_sigma)},
      {"mutation.amplitude_sigma", "", "noise on amplitudes, fraction of their range", 0, 1, false, false, nullptr,
       nullptr, ADAM_REAL(mutation.amplitude_sigma)},
      {"mutation.frequency_sigma", "", "noise on frequencies, fraction of their range", 0, 1, false, false, nullptr,
       nullptr, ADAM_REAL(mutation.frequency_sigma)},
      {"mutation.phase_sigma", "", "noise on phases, as a fraction of 360 deg", 0, 1, false, false, nullptr, nullptr,
       ADAM_REAL(mutation.phase_sigma)},
      {"mutation.smallest_scale", "",
       "per child: the sigmas are scaled by one factor drawn log-uniformly between this and 1, so that some "
       "children take the small steps that tune a gait; 1: every child at the full sigmas",
       0, 1, false, true, nullptr, nullptr, ADAM_REAL(mutation.smallest_scale)},
      {"mutation.parent_face_rate", "", "per module: moved to another face of its parent", 0, 1, false, false, nullptr,
       nullptr, ADAM_REAL(mutation.parent_face_rate)},
      {"mutation.child_face_rate", "", "per module: attached by another of its faces", 0, 1, false, false, nullptr,
       nullptr, ADAM_REAL(mutation.child_face_rate)},
      {"mutation.orient_rate", "", "per module: another orient", 0, 1, false, false, nullptr, nullptr,
       ADAM_REAL(mutation.orient_rate)},
      {"mutation.kind_rate", "", "per module: another joint kind", 0, 1, false, false, nullptr, nullptr,
       ADAM_REAL(mutation.kind_rate)},
      {"mutation.delete_rate", "", "per child: a limb is removed", 0, 1, false, false, nullptr, nullptr,
       ADAM_REAL(mutation.delete_rate)},
      {"mutation.grow_rate", "", "per child: a random module grows on a free face", 0, 1, false, false, nullptr,
       nullptr, ADAM_REAL(mutation.grow_rate)},
      {"genes.max_amplitude", "deg", "amplitudes stay in [0, max_amplitude]", 0, 180, false, false, nullptr, nullptr,
       ADAM_REAL(genes.max_amplitude)},
      {"genes.min_frequency", "Hz", "lowest oscillator frequency", 0, 10, false, false, nullptr, nullptr,
       ADAM_REAL(genes.min_frequency)},
      {"genes.max_frequency", "Hz", "highest oscillator frequency (equal to the lowest fixes it)", 0, 10, false, false,
       "genes.min_frequency", nullptr, ADAM_REAL(genes.max_frequency)},
      {"genes.one_frequency", "", "1: all powered modules of a robot oscillate at one frequency, which mutation moves for all; 0: each at its own",
       0, 1, true, false, nullptr, nullptr, ADAM_WHOLE(genes.one_frequency)},
      {"max_modules", "", "most modules of any robot; a child above it is replaced", 1, 200, true, false, nullptr,
       nullptr, ADAM_WHOLE(max_modules)},
      {"max_random_modules", "", "most modules of a random robot", 1, 200, true, false, nullptr, "max_modules",
       ADAM_WHOLE(max_random_modules)},
      {"min_random_modules", "", "fewest modules of a random robot", 1, 200, true, false, nullptr, "max_random_modules",
       ADAM_WHOLE(min_random_modules)},
      {"protect_new_bodies", "", "1: a robot is outranked only by one at least as far-going whose body is no older, so a new body lives until its control is tuned; 0: ranks by distance alone",
       0, 1, true, false, nullptr, nullptr, ADAM_WHOLE(protect_new_bodies)},
      {"robust_evaluations", "", "episodes per robot: the nominal one and the rest under a perturbed heading and friction, the first of them under ODE's exact solver (for robots of at most 12 bodies), the others under another solver seed; the fitness is the least distance",
       1, 16, true, false, nullptr, nullptr, ADAM_WHOLE(robust_evaluations)},
      {"verify_agreement", "", "a verified robot with an episode under this fraction of its nominal distance, or over the nominal distance divided by it, 2 cm or more away, is fragile as adam verify says: it fails and scores 0, as its distance is not its own; 0: none fails for it",
       0, 1, false, false, nullptr, nullptr, ADAM_REAL(verify_agreement)},
      {"verify_top", "", "a child that would rank among this many best of the population and its batch, or a member that climbs among them, also runs adam verify's conditions, and its fitness is the least distance of all its episodes; 0: none does",
       0, 10000, true, false, nullptr, nullptr, ADAM_WHOLE(verify_top)},
      {"workers", "", "evaluation processes; 0 = one per core (results do not depend on it)", 0, 256, true, false,
       nullptr, nullptr, ADAM_WHOLE(workers)},
      {"worker_time_limit", "s", "an evaluation taking longer scores 0", 0, 86400, false, true, nullptr, nullptr,
       ADAM_REAL(worker_time_limit)},
  };
  return kFields;
}

#undef ADAM_REAL
#undef ADAM_WHOLE

double get(const Config& c, const ConfigField& f) {
  Config copy = c;  // the accessors hand out pointers into a config they may change
  return f.whole ? static_cast<double>(*f.whole(copy)) : *f.real(copy);
}

void set(Config& c, const ConfigField& f, double value) {
  if (f.whole)
    *f.whole(c) = static_cast<int>(value);
  else
    *f.real(c) = value;
}

namespace {

const ConfigField* find_field(const char* key) {
  for (const auto& f : config_fields())
    if (std::string(f.key) == key) return &f;
  return nullptr;
}

bool in_range(double v, double lo, double hi, bool open_lo) {
  return std::isfinite(v) && (open_lo ? v > lo : v >= lo) && v <= hi;
}

// the bound a field takes from another one: that field's value when it is in its own
// range, else its own static bound
double bound_from(const Config& c, const char* other, double fallback) {
  const ConfigField* f = find_field(other);
  const double v = get(c, *f);
  return in_range(v, f->min, f->max, f->open_min) ? v : fallback;
}

}  // namespace

std::string format_value(const ConfigField& f, double v) {
  return f.integer && std::isfinite(v) ? std::to_string(static_cast<long long>(v)) : core::format_double(v);
}

core::Diagnostics validate(const Config& c) {
  core::Diagnostics out;
  const auto fail = [&](std::string message) { out.push_back({core::Severity::error, "", 0, 0, std::move(message)}); };
  for (const auto& f : config_fields()) {
    const double lo = f.min_field ? bound_from(c, f.min_field, f.min) : f.min;
    const double hi = f.max_field ? bound_from(c, f.max_field, f.max) : f.max;
    const double v = get(c, f);
    if (in_range(v, lo, hi, f.open_min)) continue;
    fail(std::string(f.key) + " " + format_value(f, v) + " outside " + (f.open_min ? "(" : "[") +
         format_value(f, lo) + ", " + format_value(f, hi) + "]");
  }
  // the module size comes from the simulation's settings, which check their own ranges
  if (!in_range(c.geometry.edge, 0, 1, true))
    fail("geometry.edge " + core::format_double(c.geometry.edge) + " outside (0, 1]");
  if (!in_range(c.geometry.cube_mass, 0, 100, true))
    fail("geometry.cube_mass " + core::format_double(c.geometry.cube_mass) + " outside (0, 100]");
  return out;
}

}  // namespace adam::evo
