// How long an export takes: a random valid robot of 100 modules (and of 20) as MJCF and
// as URDF, validation included, and the rigid bodies alone.

#include <benchmark/benchmark.h>

#include "evo/random_robot.h"
#include "interop/formats.h"
#include "robot/validate.h"
#include "sim/rigid_bodies.h"

namespace {

using namespace adam;

robot::Robot robot_of(int modules) {
  evo::Config config;
  config.min_random_modules = modules;
  config.max_random_modules = modules;
  config.max_modules = modules;
  core::Rng rng(static_cast<std::uint64_t>(modules));
  return evo::random_robot(rng, config);
}

void export_format(benchmark::State& state, interop::Format format) {
  const robot::Robot r = robot_of(static_cast<int>(state.range(0)));
  const sim::Settings settings;
  std::size_t bytes = 0;
  for (auto _ : state) {
    auto text = interop::export_robot(format, r, {}, settings);
    if (!text) state.SkipWithError("the robot is not valid");
    bytes = text->size();
    benchmark::DoNotOptimize(text);
  }
  state.counters["modules"] = static_cast<double>(r.modules.size());
  state.counters["bytes"] = static_cast<double>(bytes);
}

void BM_ExportMjcf(benchmark::State& state) { export_format(state, interop::Format::mjcf); }
void BM_ExportUrdf(benchmark::State& state) { export_format(state, interop::Format::urdf); }
BENCHMARK(BM_ExportMjcf)->Arg(20)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExportUrdf)->Arg(20)->Arg(100)->Unit(benchmark::kMillisecond);

// the parts: the validity check every export makes, and the bodies
void BM_Validate(benchmark::State& state) {
  const robot::Robot r = robot_of(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(robot::validate(r, robot::Geometry{}, robot::Limits{}));
}
BENCHMARK(BM_Validate)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_RigidBodies(benchmark::State& state) {
  const robot::Robot r = robot_of(static_cast<int>(state.range(0)));
  const robot::Geometry g;
  const robot::Assembly a = robot::assemble(r, g);
  for (auto _ : state) benchmark::DoNotOptimize(sim::rigid_bodies(r, a, g));
}
BENCHMARK(BM_RigidBodies)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
