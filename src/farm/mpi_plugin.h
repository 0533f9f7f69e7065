#pragma once
// The MPI side of the farm as one table of functions in libadam_mpi.so, the only library
// that links MPI. `adam evolve` opens it under an MPI launcher or with --mpi, so no other
// command maps Open MPI (nor hwloc, libevent and the rest that come with it).

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "evo/evaluator.h"

namespace adam::farm {

inline constexpr char kMpiPluginFile[] = "libadam_mpi.so";
inline constexpr char kMpiPluginEntry[] = "adam_mpi_plugin";

struct MpiPlugin {
  std::size_t size = sizeof(MpiPlugin);  ///< bytes; a library of another build may differ
  const char* version = nullptr;         ///< core::version() of the library
  /// MPI_Init, once per process; this process's rank and the number of ranks.
  void (*start)(int& rank, int& size) = nullptr;
  /// MPI_Finalize, once everything from make_evaluator is destroyed.
  void (*finish)() = nullptr;
  /// An MpiEvaluator for rank 0 of `size` ranks (size >= 2) and the reference parts'
  /// count.
  std::unique_ptr<evo::Evaluator> (*make_evaluator)(int size,
                                                    std::function<int(const robot::Robot&)> reference_parts) = nullptr;
  /// serve_mpi_rank: a worker rank's loop.
  void (*serve_rank)(const evo::EvaluateOne& fn, const evo::EvaluationParts& reference, double time_limit) = nullptr;
  /// broadcast_from_root: rank 0's text on every rank.
  std::string (*broadcast_from_root)(const std::string& text) = nullptr;
};

}  // namespace adam::farm

/// The library's table, valid while the library stays open.
extern "C" const adam::farm::MpiPlugin* adam_mpi_plugin();
