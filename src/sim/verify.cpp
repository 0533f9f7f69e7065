#include "sim/verify.h"

#include <algorithm>
#include <cmath>

#include "sim/detail/body_plan.h"

namespace adam::sim {

bool exact_solver_takes(const robot::Robot& robot) { return detail::plan_bodies(robot).nbody <= kExactMaxBodies; }

std::vector<Condition> reference_conditions(const robot::Robot& robot) {
  std::vector<Condition> out;
  if (exact_solver_takes(robot)) out.push_back({.exact_solver = true});
  out.push_back({.step_divisor = 4});
  for (unsigned seed : {1u, 2u, 3u}) out.push_back({.solver_seed = seed});
  out.push_back({.friction_scale = 0.9});
  out.push_back({.friction_scale = 1.1});
  out.push_back({.heading = 45});
  return out;
}

Verification verify(const robot::Robot& robot, const Settings& settings, const std::vector<std::string>* names) {
  Verification v;
  const EpisodeResult nominal = simulate(robot, settings, Condition{}, nullptr, nullptr, names);
  v.nominal = nominal.fitness;
  v.nominal_stop = nominal.stop;
  double worst_breaking = 1.0;
  for (const Condition& c : reference_conditions(robot)) {
    const EpisodeResult e = simulate(robot, settings, c, nullptr, nullptr, names);
    ConditionResult r;
    r.condition = c;
    r.name = condition_name(c);
    r.distance = e.fitness;
    r.ratio = v.nominal > 0 ? e.fitness / v.nominal : 0.0;
    r.stop = e.stop;
    r.reason = e.reason;
    const double closeness = r.ratio > 0 ? std::min(r.ratio, 1.0 / r.ratio) : 0.0;
    const bool near = std::fabs(e.fitness - v.nominal) < kAgreeDistance;
    r.agrees = e.stop == Stop::completed && nominal.stop == Stop::completed && (near || closeness >= kRobustRatio);
    if (v.worst_condition.empty() || closeness < v.worst_ratio) {
      v.worst_ratio = closeness;
      v.worst_condition = r.name;
    }
    if (!r.agrees && (v.robust || closeness < worst_breaking)) {
      v.robust = false;
      worst_breaking = closeness;
      v.broken_by = r.name;
    }
    v.conditions.push_back(r);
  }
  return v;
}

const char* verdict_name(const Verification& v) { return v.robust ? "robust" : "fragile"; }

}  // namespace adam::sim
