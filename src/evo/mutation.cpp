#include "evo/mutation.h"

#include <algorithm>
#include <cmath>

#include "evo/random_robot.h"
#include "robot/validate.h"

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

constexpr int kGrowTries = 10;

bool intersects_others(const robot::Robot& robot, int module, const robot::Geometry& geometry) {
  for (const auto& p : robot::find_intersections(robot, geometry))
    if (p.module == module || p.other == module) return true;
  return false;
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
  // a face that another module blocks is not free: a new module that would intersect
  // one is drawn again, a few times; the last draw stands (the child may be invalid)
  robot::Robot grown;
  for (int t = 0; t < kGrowTries; ++t) {
    grown = robot;
    const int added = grow_random_module(grown, rng, config.genes);
    if (added < 0) return;
    if (!intersects_others(grown, added, config.geometry)) break;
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
    if (rng.chance(m.parent_face_rate)) {
      const int parent = robot.modules[k].parent;
      const auto faces = robot::free_faces(robot, parent);
      if (!faces.empty()) {
        robot.modules[k].parent_face = faces[rng.below(faces.size())];
        ++counts.parent_faces;
      }
    }
    if (rng.chance(m.child_face_rate)) {
      const auto faces = robot::free_faces(robot, i);
      if (!faces.empty()) {
        robot.modules[k].child_face = faces[rng.below(faces.size())];
        ++counts.child_faces;
      }
    }
    if (rng.chance(m.orient_rate)) {
      robot.modules[k].orient = another(robot.modules[k].orient, robot::kOrientCount, rng);
      ++counts.orients;
    }
  }
}

void mutate_numbers(robot::Robot& robot, core::Rng& rng, const Config& config, MutationCounts& counts) {
  const MutationConfig& m = config.mutation;
  const GeneRanges& g = config.genes;
  const auto apply = [&](double& value, double next) {
    if (next != value) ++counts.numbers;
    value = next;
  };
  for (auto& mod : robot.modules) {
    if (rng.chance(m.number_rate))
      apply(mod.angle, perturb_clamped(mod.angle, -robot::kMaxAngle, robot::kMaxAngle, m.angle_sigma, rng));
    if (mod.kind != robot::Kind::powered) continue;
    if (rng.chance(m.number_rate))
      apply(mod.amplitude, perturb_clamped(mod.amplitude, 0.0, g.max_amplitude, m.amplitude_sigma, rng));
    if (rng.chance(m.number_rate))
      apply(mod.frequency,
            perturb_clamped(mod.frequency, g.min_frequency, g.max_frequency, m.frequency_sigma, rng));
    if (rng.chance(m.number_rate)) apply(mod.phase, perturb_phase(mod.phase, m.phase_sigma, rng));
  }
}

}  // namespace

MutationCounts mutate(robot::Robot& robot, core::Rng& rng, const Config& config) {
  MutationCounts counts;
  mutate_structure(robot, rng, config, counts);
  mutate_modules(robot, rng, config, counts);
  mutate_numbers(robot, rng, config, counts);
  robot::clear_unused_control(robot);
  return counts;
}

}  // namespace adam::evo
