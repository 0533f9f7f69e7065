#pragma once
// The whole state of a run as plain data: what Evolution works on and what a checkpoint
// stores, field for field.

#include <cstdint>
#include <string>
#include <vector>

#include "evo/config.h"
#include "evo/individual.h"
#include "evo/run_log.h"

namespace adam::evo {

/// Everything a run is; a checkpoint stores exactly this.
struct GaState {
  Config config;
  std::uint64_t seed = 0;
  bool initialized = false;              ///< the first population has been evaluated
  int iteration = 0;                     ///< iterations done (0 after initialization)
  std::uint64_t next_id = 0;             ///< id of the next individual born
  std::int64_t evaluations = 0;          ///< robots evaluated so far
  std::vector<Individual> population;    ///< (population) members, in slot order
  std::vector<Record> archive;           ///< ascending id: the members and all their ancestors
  std::vector<LogRow> log;               ///< one row per iteration, from 0
  std::vector<NewBest> bests;            ///< every new best, in the order found
  std::vector<Failure> failures;         ///< every failed evaluation, in the order made
  std::string context;                   ///< opaque to the GA: what the caller binds the state to
};

bool operator==(const GaState& a, const GaState& b);

}  // namespace adam::evo
