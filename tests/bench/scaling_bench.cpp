// The cost of one physics step as robots grow: Adam's whole episode at the default
// settings for random valid robots of 1 to 100 modules (evo::random_robot, a fixed seed per
// size, as evolution makes them). Counters: us_per_step = wall microseconds per step,
// us_per_module_step = the same per module (flat when the cost is linear in modules),
// rtf = simulated seconds per wall second. The cost against the worker and rank count is
// tests/bench/evolve_workers.sh and tests/bench/evolve_mpi.sh.

#include <benchmark/benchmark.h>

#include "sim/episode.h"
#include "support/sized_robot.h"

namespace {

using namespace adam;

void BM_EpisodeByModules(benchmark::State& state) {
  const int modules = static_cast<int>(state.range(0));
  const robot::Robot robot = testing::sized_robot(modules);
  sim::Settings settings;
  settings.seconds = 2.0;
  settings.settle = 0.5;
  long steps = 0;
  for (auto _ : state) {
    const auto r = sim::simulate(robot, settings);
    benchmark::DoNotOptimize(r.fitness);
    steps += r.steps;
  }
  const double s = static_cast<double>(steps);
  state.counters["us_per_step"] = benchmark::Counter(s * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["us_per_module_step"] =
      benchmark::Counter(s * modules * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["rtf"] = benchmark::Counter(s * settings.dt, benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_EpisodeByModules)
    ->Arg(1)->Arg(2)->Arg(5)->Arg(10)->Arg(20)->Arg(50)->Arg(100)
    ->UseRealTime()->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
