#pragma once
// Where every random number of a run comes from.
//
// NOTE: determinism. Each draw uses a generator seeded by
// derive_seed(run seed, iteration, index, purpose), made for that one child (or that one
// insertion) and that one purpose. No generator is shared between children, so the
// results never depend on how many workers evaluate them or in which order they finish,
// and a run resumed from a checkpoint needs no generator state. A separate purpose per
// operator keeps one operator's draws from shifting another's.

#include <cstdint>

#include "core/rng.h"

namespace adam::evo {

enum class Purpose : std::uint64_t {
  initial_robot = 1,        ///< index = member of the first population (iteration 0)
  parents = 2,              ///< index = child; picks the mother and the father
  crossover = 3,            ///< index = child; whether and where to cross
  mutation = 4,             ///< index = child
  invalid_replacement = 5,  ///< index = child; the random robot that replaces an invalid child
  replacement = 6,          ///< index = child; which member the child replaces
};

inline core::Rng stream(std::uint64_t run_seed, int iteration, int index, Purpose purpose) {
  return core::Rng(core::derive_seed({run_seed, static_cast<std::uint64_t>(iteration),
                                      static_cast<std::uint64_t>(index), static_cast<std::uint64_t>(purpose)}));
}

}  // namespace adam::evo
