#include "evo/detail/mutation.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "evo/detail/placement.h"
#include "evo/random_robot.h"

namespace adam::evo {

double perturb_clamped(double value, double lo, double hi, double sigma_fraction, core::Rng& rng) {
  const double noisy = value + sigma_fraction * (hi - lo) * rng.normal();
  return std::clamp(noisy, lo, hi);
}

double perturb_phase(double phase, double sigma_fraction, core::Rng& rng) {
  const double noisy = phase + sigma_fraction * 360.0 * rng.normal();
  double wrapped = noisy - 360.0 * std::floor(noisy / 360.0);
  // rounding can land a tiny negative value on exactly 360
  if (!(wrapped >= 0.0 && wrapped < 360.0)) wrapped = 0.0;
  return wrapped;
}

namespace {

// applies `change` (which returns false when it has nothing to change) to module
// `module`, drawing again while the limb it moves would intersect the rest of the robot
template <class Change>
bool redraw_until_clear(robot::Robot& robot, int module, const robot::Geometry& geometry, Change change) {
  robot::Robot trial;
  for (int t = 0; t < kPlacementDraws; ++t) {
    trial = robot;
    if (!change(trial)) return false;
    if (!limb_intersects(trial, module, geometry)) break;
  }
  robot = std::move(trial);
  return true;
}

// a different value in [0, n) than `current`, all equally likely
int another(int current, int n, core::Rng& rng) {
  return (current + 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(n - 1)))) % n;
}

void mutate_structure(robot::Robot& robot, core::Rng& rng, const Config& config, MutationCounts& counts) {
  const MutationConfig& m = config.mutation;
  const int n = static_cast<int>(robot.modules.size());
  if (n > 1 && rng.chance(m.delete_rate)) {
    const int limb = rng.between(1, n - 1);
    counts.deleted = robot::subtree_end(robot, limb) - limb;
    robot::remove_subtree(robot, limb);
  }
  if (!rng.chance(m.grow_rate)) return;
  // a face that another module blocks is not free, so a new module that would intersect
  // one is drawn again
  robot::Robot grown;
  for (int t = 0; t < kPlacementDraws; ++t) {
    grown = robot;
    const int added = grow_random_module(grown, rng, config.genes);
    if (added < 0) return;
    if (!limb_intersects(grown, added, config.geometry)) break;
  }
  robot = std::move(grown);
  counts.grown = 1;
}

void mutate_modules(robot::Robot& robot, core::Rng& rng, const Config& config, MutationCounts& counts) {
  const MutationConfig& m = config.mutation;
  for (std::size_t k = 0; k < robot.modules.size(); ++k) {
    const int i = static_cast<int>(k);
    if (rng.chance(m.kind_rate)) {
      robot::Module& mod = robot.modules[k];
      mod.kind = static_cast<robot::Kind>(another(static_cast<int>(mod.kind), robot::kKindCount, rng));
      // a newly powered module needs control values of its own, not the unset ones
      if (mod.kind == robot::Kind::powered) randomize_control(mod, rng, config.genes);
      ++counts.kinds;
    }
    if (i == 0) continue;
    // a new attachment swings the module's whole limb: draws that make it hit the rest
    // of the robot are made again
    const auto k_parent = static_cast<std::size_t>(robot.modules[k].parent);
    if (rng.chance(m.parent_face_rate) &&
        redraw_until_clear(robot, i, config.geometry, [&](robot::Robot& r) {
          const auto faces = robot::free_faces(r, static_cast<int>(k_parent));
          if (faces.empty()) return false;
          r.modules[k].parent_face = faces[rng.below(faces.size())];
          return true;
        }))
      ++counts.parent_faces;
    if (rng.chance(m.child_face_rate) && redraw_until_clear(robot, i, config.geometry, [&](robot::Robot& r) {
          const auto faces = robot::free_faces(r, i);
          if (faces.empty()) return false;
          r.modules[k].child_face = faces[rng.below(faces.size())];
          return true;
        }))
      ++counts.child_faces;
    if (rng.chance(m.orient_rate) && redraw_until_clear(robot, i, config.geometry, [&](robot::Robot& r) {
          r.modules[k].orient = another(r.modules[k].orient, robot::kOrientCount, rng);
          return true;
        }))
      ++counts.orients;
  }
}

// `before`: the robot's frequency as the mutation found it
void mutate_numbers(robot::Robot& robot, std::optional<double> before, core::Rng& rng, const Config& config,
                    MutationCounts& counts) {
  const MutationConfig& m = config.mutation;
  const GeneRanges& g = config.genes;
  // one factor for all of the child's numbers, log-uniform so that each tenfold of step
  // size is as likely as the next; at 1 nothing is drawn and the stream is as it was
  const double scale = m.smallest_scale < 1.0 ? std::pow(m.smallest_scale, rng.uniform()) : 1.0;
  const auto apply = [&](double& value, double next) {
    if (next != value) ++counts.numbers;
    value = next;
  };
  for (auto& mod : robot.modules) {
    if (rng.chance(m.number_rate))
      apply(mod.angle, perturb_clamped(mod.angle, -robot::kMaxAngle, robot::kMaxAngle, scale * m.angle_sigma, rng));
    if (mod.kind != robot::Kind::powered) continue;
    if (rng.chance(m.number_rate))
      apply(mod.amplitude, perturb_clamped(mod.amplitude, 0.0, g.max_amplitude, scale * m.amplitude_sigma, rng));
    if (!g.one_frequency && rng.chance(m.number_rate))
      apply(mod.frequency,
            perturb_clamped(mod.frequency, g.min_frequency, g.max_frequency, scale * m.frequency_sigma, rng));
    if (rng.chance(m.number_rate)) apply(mod.phase, perturb_phase(mod.phase, scale * m.phase_sigma, rng));
  }
  if (!g.one_frequency) return;
  // one draw moves the robot's frequency; a module powered or grown just now, or
  // grafted from another robot, takes it instead of bringing its own
  std::optional<double> hz = before ? before : first_frequency(robot);
  if (!hz) return;
  if (rng.chance(m.number_rate)) {
    const double next = perturb_clamped(*hz, g.min_frequency, g.max_frequency, scale * m.frequency_sigma, rng);
    if (next != *hz) ++counts.numbers;
    hz = next;
  }
  set_frequency(robot, *hz);
}

}  // namespace

MutationCounts mutate(robot::Robot& robot, core::Rng& rng, const Config& config) {
  MutationCounts counts;
  const std::optional<double> frequency = config.genes.one_frequency ? first_frequency(robot) : std::nullopt;
  mutate_structure(robot, rng, config, counts);
  mutate_modules(robot, rng, config, counts);
  mutate_numbers(robot, frequency, rng, config, counts);
  robot::clear_unused_control(robot);
  return counts;
}

}  // namespace adam::evo
