// The entry point of libadam_mpi.so: farm/mpi_evaluator.h behind farm/mpi_plugin.h.

#include "farm/mpi_plugin.h"

#include <optional>

#include "core/version.h"
#include "farm/mpi_evaluator.h"

namespace adam::farm {

namespace {

// the one MPI session of the process, between start and finish
std::optional<MpiSession>& session() {
  static std::optional<MpiSession> s;
  return s;
}

void start(int& rank, int& size) {
  auto& s = session();
  if (!s) s.emplace(nullptr, nullptr);
  rank = s->rank();
  size = s->size();
}

void finish() { session().reset(); }

std::unique_ptr<evo::Evaluator> make_evaluator(int size, std::function<int(const robot::Robot&)> reference_parts) {
  return std::make_unique<MpiEvaluator>(size, std::move(reference_parts));
}

MpiPlugin make_table() {
  MpiPlugin t;
  t.version = core::version();
  t.start = &start;
  t.finish = &finish;
  t.make_evaluator = &make_evaluator;
  t.serve_rank = &serve_mpi_rank;
  t.broadcast_from_root = &broadcast_from_root;
  return t;
}

}  // namespace

}  // namespace adam::farm

extern "C" [[gnu::visibility("default")]] const adam::farm::MpiPlugin* adam_mpi_plugin() {
  static const adam::farm::MpiPlugin table = adam::farm::make_table();
  return &table;
}
