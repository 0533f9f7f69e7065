#include "evo/config.h"

#include <cmath>
#include <string>

#include "core/numbers.h"

namespace adam::evo {

bool operator==(const Config& a, const Config& b) {
  return a.population == b.population && a.iterations == b.iterations && a.crossover_rate == b.crossover_rate &&
         a.mutation == b.mutation && a.genes == b.genes && a.min_random_modules == b.min_random_modules &&
         a.max_random_modules == b.max_random_modules && a.max_modules == b.max_modules && a.workers == b.workers &&
         a.worker_time_limit == b.worker_time_limit && a.geometry.edge == b.geometry.edge &&
         a.geometry.cube_mass == b.geometry.cube_mass;
}

namespace {

class Checker {
 public:
  void integer(const char* field, int value, int lo, int hi) {
    if (value >= lo && value <= hi) return;
    fail(std::string(field) + " " + std::to_string(value) + " outside [" + std::to_string(lo) + ", " +
         std::to_string(hi) + "]");
  }

  // closed interval [lo, hi]; `open_lo` makes it (lo, hi]
  void real(const char* field, double value, double lo, double hi, bool open_lo = false) {
    const bool above = open_lo ? value > lo : value >= lo;
    if (std::isfinite(value) && above && value <= hi) return;
    fail(std::string(field) + " " + core::format_double(value) + " outside " + (open_lo ? "(" : "[") +
         core::format_double(lo) + ", " + core::format_double(hi) + "]");
  }

  void fail(std::string message) { m_out.push_back({core::Severity::error, "", 0, 0, std::move(message)}); }

  core::Diagnostics take() { return std::move(m_out); }

 private:
  core::Diagnostics m_out;
};

}  // namespace

core::Diagnostics validate(const Config& c) {
  Checker check;
  check.integer("population", c.population, 2, 10000);
  check.integer("iterations", c.iterations, 0, 1000000);
  check.real("crossover_rate", c.crossover_rate, 0, 1);

  const MutationConfig& m = c.mutation;
  check.real("mutation.number_rate", m.number_rate, 0, 1);
  check.real("mutation.angle_sigma", m.angle_sigma, 0, 1);
  check.real("mutation.amplitude_sigma", m.amplitude_sigma, 0, 1);
  check.real("mutation.frequency_sigma", m.frequency_sigma, 0, 1);
  check.real("mutation.phase_sigma", m.phase_sigma, 0, 1);
  check.real("mutation.parent_face_rate", m.parent_face_rate, 0, 1);
  check.real("mutation.child_face_rate", m.child_face_rate, 0, 1);
  check.real("mutation.orient_rate", m.orient_rate, 0, 1);
  check.real("mutation.kind_rate", m.kind_rate, 0, 1);
  check.real("mutation.delete_rate", m.delete_rate, 0, 1);
  check.real("mutation.grow_rate", m.grow_rate, 0, 1);

  check.real("genes.max_amplitude", c.genes.max_amplitude, 0, 180);
  check.real("genes.min_frequency", c.genes.min_frequency, 0, 10);
  if (std::isfinite(c.genes.min_frequency) && c.genes.min_frequency >= 0 && c.genes.min_frequency <= 10)
    check.real("genes.max_frequency", c.genes.max_frequency, c.genes.min_frequency, 10);

  check.integer("max_modules", c.max_modules, 1, 200);
  const int max_modules = c.max_modules >= 1 && c.max_modules <= 200 ? c.max_modules : 200;
  check.integer("max_random_modules", c.max_random_modules, 1, max_modules);
  const int max_random = c.max_random_modules >= 1 && c.max_random_modules <= max_modules ? c.max_random_modules
                                                                                          : max_modules;
  check.integer("min_random_modules", c.min_random_modules, 1, max_random);

  check.integer("workers", c.workers, 0, 256);
  check.real("worker_time_limit", c.worker_time_limit, 0, 86400, true);
  check.real("geometry.edge", c.geometry.edge, 0, 1, true);
  check.real("geometry.cube_mass", c.geometry.cube_mass, 0, 100, true);
  return check.take();
}

}  // namespace adam::evo
