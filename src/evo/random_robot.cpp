#include "evo/random_robot.h"

#include <array>
#include <utility>
#include <vector>

#include "robot/validate.h"

namespace adam::evo {

namespace {

// a module that cannot be placed after this many draws gets its robot started over
constexpr int kTriesPerModule = 50;

// every (module, face) pair that holds nothing, in module then face order
std::vector<std::pair<int, int>> free_slots(const robot::Robot& robot) {
  std::vector<std::array<bool, robot::kFaceCount>> used(robot.modules.size());
  for (std::size_t i = 0; i < robot.modules.size(); ++i) {
    const robot::Module& m = robot.modules[i];
    if (m.parent < 0) continue;
    used[i][static_cast<std::size_t>(m.child_face)] = true;
    used[static_cast<std::size_t>(m.parent)][static_cast<std::size_t>(m.parent_face)] = true;
  }
  std::vector<std::pair<int, int>> out;
  for (std::size_t i = 0; i < used.size(); ++i)
    for (int f = 0; f < robot::kFaceCount; ++f)
      if (!used[i][static_cast<std::size_t>(f)]) out.emplace_back(static_cast<int>(i), f);
  return out;
}

}  // namespace

void randomize_control(robot::Module& module, core::Rng& rng, const GeneRanges& genes) {
  module.amplitude = rng.uniform(0.0, genes.max_amplitude);
  module.frequency = rng.uniform(genes.min_frequency, genes.max_frequency);
  module.phase = rng.uniform(0.0, 360.0);
}

std::optional<double> first_frequency(const robot::Robot& robot) {
  for (const auto& m : robot.modules)
    if (m.kind == robot::Kind::powered) return m.frequency;
  return std::nullopt;
}

void set_frequency(robot::Robot& robot, double hz) {
  for (auto& m : robot.modules)
    if (m.kind == robot::Kind::powered) m.frequency = hz;
}

robot::Module random_module(core::Rng& rng, const GeneRanges& genes) {
  robot::Module m;
  m.kind = static_cast<robot::Kind>(rng.below(robot::kKindCount));
  m.angle = rng.uniform(-robot::kMaxAngle, robot::kMaxAngle);
  if (m.kind == robot::Kind::powered) randomize_control(m, rng, genes);
  return m;
}

int grow_random_module(robot::Robot& robot, core::Rng& rng, const GeneRanges& genes) {
  const auto slots = free_slots(robot);
  if (slots.empty()) return -1;
  const auto [parent, face] = slots[rng.below(slots.size())];
  robot::Module m = random_module(rng, genes);
  m.parent_face = face;
  m.child_face = static_cast<int>(rng.below(robot::kFaceCount));
  m.orient = static_cast<int>(rng.below(robot::kOrientCount));
  return robot::add_child(robot, parent, m);
}

robot::Robot random_robot(core::Rng& rng, const Config& config) {
  const robot::Limits limits{config.max_modules};
  for (;;) {
    const int target = rng.between(config.min_random_modules, config.max_random_modules);
    robot::Robot robot;
    robot.modules.push_back(random_module(rng, config.genes));
    bool stuck = false;
    while (!stuck && static_cast<int>(robot.modules.size()) < target) {
      stuck = true;
      for (int t = 0; t < kTriesPerModule; ++t) {
        robot::Robot grown = robot;
        if (grow_random_module(grown, rng, config.genes) < 0) break;
        if (!robot::is_valid(grown, config.geometry, limits)) continue;
        robot = std::move(grown);
        stuck = false;
        break;
      }
    }
    if (stuck || !robot::is_valid(robot, config.geometry, limits)) continue;
    if (const auto hz = first_frequency(robot); hz && config.genes.one_frequency) set_frequency(robot, *hz);
    return robot;
  }
}

}  // namespace adam::evo
