#include "sim/condition.h"

#include <cmath>

#include "core/numbers.h"
#include "core/rng.h"

namespace adam::sim {

std::string condition_name(const Condition& c) {
  std::string out;
  const auto add = [&out](const std::string& part) { out += (out.empty() ? "" : ", ") + part; };
  if (c.solver_seed != 0) add("seed " + std::to_string(c.solver_seed));
  if (c.heading != 0) add("heading " + core::format_double(c.heading) + " deg");
  if (c.friction_scale != 1) add("friction x" + core::format_double(c.friction_scale));
  if (c.exact_solver) add("exact solver");
  if (c.step_divisor != 1) add("dt/" + std::to_string(c.step_divisor));
  return out.empty() ? "nominal" : out;
}

Settings apply(const Settings& settings, const Condition& c) {
  Settings s = settings;
  s.friction *= c.friction_scale;
  s.self_friction *= c.friction_scale;
  s.dt /= c.step_divisor;
  return s;
}

std::string check(const Condition& c) {
  if (!(std::isfinite(c.heading) && std::fabs(c.heading) <= 360))
    return "heading " + core::format_double(c.heading) + " outside [-360, 360]";
  if (!(c.friction_scale >= 0.5 && c.friction_scale <= 2))
    return "friction scale " + core::format_double(c.friction_scale) + " outside [0.5, 2]";
  if (c.step_divisor < 1 || c.step_divisor > 64)
    return "step divisor " + std::to_string(c.step_divisor) + " outside [1, 64]";
  return "";
}

Condition perturbed_condition(std::uint64_t key, int k) {
  core::Rng rng(core::derive_seed({key, static_cast<std::uint64_t>(k)}));
  Condition c;
  c.solver_seed = static_cast<unsigned>(1 + rng.below(1000));
  // whole tenths of a degree and thousandths of friction: short names, no lost meaning
  c.heading = static_cast<double>(rng.below(3600)) / 10.0;
  c.friction_scale = static_cast<double>(900 + rng.below(201)) / 1000.0;
  return c;
}

}  // namespace adam::sim
