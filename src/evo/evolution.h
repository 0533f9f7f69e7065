#pragma once
// The run: the paper's steady-state genetic algorithm on Robot genomes.
//
//   auto run = evo::Evolution::create(config, seed);     // or Evolution::restore(bytes)
//   run->initialize(evaluator);                          // the first, random population
//   while (!run->finished()) run->step(evaluator);       // one iteration each
//   core::write_file_atomic(path, run->checkpoint());    // whenever the caller likes
//
// One iteration makes `population` children from the current population (each: mother
// and father drawn by rank, crossover with probability crossover_rate, then mutation; an
// invalid child is replaced by a random robot), evaluates them as one batch, then inserts
// them one by one in child order, each replacing a member drawn with p_r (selection.h)
// from the population as it is at that moment. With Config::verify_top, the children
// that would rank among that many best of the members and the batch together run the
// reference conditions first, in as many more batches as it takes
// (Evaluator::evaluate_reference); after the insertions, members that climbed among that
// many best unverified (as the members above them were replaced) run them too. A
// member's fitness falls at most once, when it is verified, and the best never falls: it
// was verified when it became the best.
//
// NOTE: determinism. The state holds no generator: every draw comes from
// stream(seed, iteration, index, purpose) (streams.h), and the batch's results are stored
// by index, so a run does not depend on the evaluator's parallelism, and a run restored
// from a checkpoint continues exactly as if it had never stopped.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "evo/config.h"
#include "evo/evaluator.h"
#include "evo/ga_state.h"
#include "evo/selection.h"

namespace adam::evo {

class Evolution {
 public:
  /// A run not yet initialized, or the config's diagnostics.
  static core::Result<Evolution> create(const Config& config, std::uint64_t seed);

  /// A run from checkpoint bytes; a corrupt, truncated or inconsistent checkpoint is
  /// refused with a diagnostic (`file` only names it in messages).
  static core::Result<Evolution> restore(std::string_view checkpoint, const std::string& file = "");

  /// The whole state as bytes (checkpoint.h), for restore().
  std::string checkpoint() const;

  /// Draws and evaluates the first population; returns the row of iteration 0.
  /// Throws std::logic_error if already initialized.
  const LogRow& initialize(Evaluator& evaluator);

  /// One iteration; returns its row. Throws std::logic_error before initialization or
  /// once finished. If the evaluator throws, the state is left as it was.
  const LogRow& step(Evaluator& evaluator);

  bool initialized() const { return m_state.initialized; }
  bool finished() const { return m_state.initialized && m_state.iteration >= m_state.config.iterations; }
  int iteration() const { return m_state.iteration; }

  const GaState& state() const { return m_state; }
  const Config& config() const { return m_state.config; }
  const std::vector<Individual>& population() const { return m_state.population; }
  const std::vector<LogRow>& log() const { return m_state.log; }
  const std::vector<NewBest>& bests() const { return m_state.bests; }
  const std::vector<Failure>& failures() const { return m_state.failures; }

  /// The population ranked by fitness (order[0] is the best).
  Ranking ranking() const;
  /// The best member; requires an initialized run.
  const Individual& best() const;
  /// The `n` best members (fewer if the population is smaller), best first.
  std::vector<const Individual*> top(int n) const;

  /// `id` and all its ancestors back to the first population, ascending id; empty when
  /// `id` is neither a member nor an ancestor of one.
  std::vector<Record> ancestry(std::uint64_t id) const;

  /// Sets the wall_seconds column of the last log row (measured by the caller).
  void set_wall_seconds(double seconds);

  /// What the caller binds the run to, saved in every checkpoint (runs: its config).
  void set_context(std::string context) { m_state.context = std::move(context); }
  const std::string& context() const { return m_state.context; }

 private:
  explicit Evolution(GaState state) : m_state(std::move(state)) {}
  GaState m_state;
};

}  // namespace adam::evo
