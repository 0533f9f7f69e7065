// A verification round (evo::Config::verify_top) on worker processes: the reference
// conditions of 1, 2 or 4 robots (the caterpillar and the quadruped in turn, 3 s
// episodes), as one job per condition (what the pool does) and as one job per robot (all
// of a robot's conditions in one worker, as before they were parts), side by side in one
// run, on one worker per core. Counter: robots = robots verified per wall second.

#include <benchmark/benchmark.h>

#include "core/machine.h"
#include "farm/process_pool.h"
#include "runs/sim_evaluator.h"
#include "script/script.h"
#include "support/files.h"

namespace {

using namespace adam;

robot::Robot example(const std::string& name) {
  return script::load(testing::read_file(testing::source_path("examples/" + name + ".adam")), name)->robot;
}

sim::Settings short_episodes() {
  sim::Settings s;
  s.seconds = 3.0;
  s.settle = 0.5;
  return s;
}

void BM_VerificationRound(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const bool in_parts = state.range(1) == 1;
  const evo::EvaluationParts parts = runs::reference_evaluator(short_episodes());
  const evo::EvaluationParts reference =
      in_parts ? parts : evo::one_part([parts](const robot::Robot& r) { return evo::evaluate_parts(parts, r); });
  farm::ProcessPool pool(runs::sim_evaluator(short_episodes()), {core::processor_count(), 600.0}, reference);
  const robot::Robot pair[] = {example("caterpillar"), example("quadruped")};
  std::vector<robot::Robot> robots;
  for (int i = 0; i < count; ++i) robots.push_back(pair[i % 2]);
  for (auto _ : state) {
    const auto results = pool.evaluate_reference(robots);
    for (const auto& e : results)
      if (!e.failure.empty()) state.SkipWithError(e.failure.c_str());
    benchmark::DoNotOptimize(results);
  }
  state.SetLabel(in_parts ? "a job per condition" : "a job per robot");
  state.counters["robots"] = benchmark::Counter(static_cast<double>(count), benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(BM_VerificationRound)
    ->ArgNames({"robots", "parts"})
    ->ArgsProduct({{1, 2, 4}, {0, 1}})
    ->UseRealTime()->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
