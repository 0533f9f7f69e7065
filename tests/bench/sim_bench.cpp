// Simulation speed: Adam's whole episode (controllers, checks, COM bookkeeping) under the
// defaults and under the settings that were the defaults before the convergence study of
// docs/physics.md (dt 0.01 and the servo, contacts and stops of then), side by side in one
// run; and the same ODE bodies stepped by a bare loop (ODE's own plane and box contacts,
// QuickStep, motor targets set inline), for the examples and a 20-module snake, with
// dWorldStep instead of QuickStep too; and whole evaluations as the evolution makes them
// (robust_evaluations episodes each; under the earlier defaults, tests/bench/earlier_defaults.toml,
// one). Counters: rtf = simulated seconds per wall second,
// steps = physics steps per wall second, evals = 11 s episodes per wall second.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/diagnostic.h"
#include "evo/config.h"
#include "robot/assemble.h"
#include "runs/config.h"
#include "runs/sim_evaluator.h"
#include "script/script.h"
#include "sim/detail/world.h"
#include "sim/episode.h"

namespace {

using namespace adam;

robot::Robot example(const std::string& name) {
  std::ifstream in(std::string(ADAM_SOURCE_DIR) + "/examples/" + name + ".adam");
  std::ostringstream ss;
  ss << in.rdbuf();
  return script::load(ss.str(), name)->robot;
}

robot::Robot snake20() {
  robot::Robot r;
  r.name = "snake20";
  for (int i = 0; i < 20; ++i) {
    robot::Module m;
    m.kind = robot::Kind::powered;
    m.amplitude = 30;
    m.phase = 45.0 * i;
    if (i > 0) {
      m.parent = i - 1;
      m.parent_face = 5;
      m.child_face = 0;
      m.orient = 1;
    }
    r.modules.push_back(m);
  }
  return r;
}

robot::Robot robot_for(int which) {
  static const char* names[] = {"caterpillar", "quadruped", "snake", "star", "biped"};
  return which < 5 ? example(names[which]) : snake20();
}

const char* name_for(int which) {
  static const char* names[] = {"caterpillar", "quadruped", "snake", "star", "biped", "snake20"};
  return names[which];
}

// the defaults before the convergence study, as tests/bench/earlier_defaults.toml (which
// throughput.sh uses too) holds them
const runs::RunConfig& earlier_defaults() {
  static const auto config = runs::load_config(std::string(ADAM_SOURCE_DIR) + "/tests/bench/earlier_defaults.toml");
  if (!config) {
    std::fputs(core::format_all(config.diagnostics()).c_str(), stderr);
    std::exit(1);
  }
  return *config;
}

void episodes(benchmark::State& state, const sim::Settings& settings) {
  const robot::Robot robot = robot_for(static_cast<int>(state.range(0)));
  long steps = 0;
  for (auto _ : state) {
    const auto r = sim::simulate(robot, settings);
    benchmark::DoNotOptimize(r.fitness);
    steps += r.steps;
  }
  state.SetLabel(name_for(static_cast<int>(state.range(0))));
  state.counters["steps"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["rtf"] = benchmark::Counter(static_cast<double>(steps) * settings.dt, benchmark::Counter::kIsRate);
  state.counters["evals"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_AdamEpisode(benchmark::State& state) { episodes(state, sim::Settings{}); }
void BM_AdamEpisodeEarlierDefaults(benchmark::State& state) { episodes(state, earlier_defaults().simulation); }

// what the evolution pays per robot: runs::sim_evaluator, robust_evaluations episodes
void evaluations(benchmark::State& state, const sim::Settings& settings, int robust_evaluations) {
  const robot::Robot robot = robot_for(static_cast<int>(state.range(0)));
  const evo::EvaluateOne evaluate = runs::sim_evaluator(settings, robust_evaluations);
  for (auto _ : state) benchmark::DoNotOptimize(evaluate(robot).fitness);
  state.SetLabel(name_for(static_cast<int>(state.range(0))));
  state.counters["evals"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_AdamEvaluation(benchmark::State& state) { evaluations(state, sim::Settings{}, evo::Config{}.robust_evaluations); }
void BM_AdamEvaluationEarlierDefaults(benchmark::State& state) {
  evaluations(state, earlier_defaults().simulation, earlier_defaults().evolution.robust_evaluations);
}

struct Bare {
  dWorldID world;
  dJointGroupID contacts;
  double mu;
};

void bare_callback(void* data, dGeomID a, dGeomID b) {
  auto* w = static_cast<Bare*>(data);
  dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
  if (ba == bb || (ba && bb && dAreConnectedExcluding(ba, bb, dJointTypeContact))) return;
  dContact c[4];
  const int n = dCollide(a, b, 4, &c[0].geom, sizeof(dContact));
  for (int i = 0; i < n; ++i) {
    c[i].surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    c[i].surface.mu = w->mu;
    c[i].surface.soft_erp = 0.2;
    c[i].surface.soft_cfm = 1e-5;
    dJointAttach(dJointCreateContact(w->world, w->contacts, &c[i]), ba, bb);
  }
}

// the same bodies, stepped with nothing but ODE calls
void bare_loop(benchmark::State& state, bool quick) {
  const robot::Robot robot = robot_for(static_cast<int>(state.range(0)));
  const sim::Settings s;
  const long nsteps = std::lround((s.settle + s.seconds) / s.dt);
  long steps = 0;
  for (auto _ : state) {
    dRandSetSeed(0);
    sim::detail::World w(robot, robot::assemble(robot, {s.cube_size, s.cube_mass}), s);
    dCreatePlane(w.space(), 0, 0, 1, 0);  // the space destroys it with the World
    Bare bare{w.world(), w.contact_group(), s.friction};
    const auto start = std::chrono::steady_clock::now();
    for (long k = 0; k < nsteps; ++k) {
      const double t = static_cast<double>(k) * s.dt;
      // the same control as Adam's, written inline, so both runs make the same motion
      const double tau = t - s.settle;
      for (const auto& h : w.hinges()) {
        const auto& c = h.control;
        const double angle = dJointGetHingeAngle(h.joint);
        if (c.kind == robot::Kind::powered) {
          const double target = tau < 0 ? c.rest : c.rest + c.amplitude * std::sin(2 * M_PI * c.frequency * tau + c.phase);
          const double v = s.motor_stiffness / s.motor_damping * (target - angle);
          dJointSetHingeParam(h.joint, dParamVel, std::clamp(v, -s.speed_limit, s.speed_limit));
          dJointSetHingeParam(h.joint, dParamFMax, s.torque_limit);
          dJointSetHingeParam(h.joint, dParamCFM, 1.0 / s.motor_damping);
        } else {
          dJointSetHingeParam(h.joint, dParamVel, -s.elastic_stiffness / s.elastic_damping * (angle - c.rest));
          dJointSetHingeParam(h.joint, dParamFMax, 1e9);
          dJointSetHingeParam(h.joint, dParamCFM, 1.0 / s.elastic_damping);
        }
      }
      dSpaceCollide(w.space(), &bare, &bare_callback);
      if (quick) dWorldQuickStep(w.world(), s.dt);
      else dWorldStep(w.world(), s.dt);
      dJointGroupEmpty(w.contact_group());
    }
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    steps += nsteps;
  }
  state.SetLabel(name_for(static_cast<int>(state.range(0))));
  state.counters["steps"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["rtf"] = benchmark::Counter(static_cast<double>(steps) * s.dt, benchmark::Counter::kIsRate);
}

void BM_BareQuickStep(benchmark::State& state) { bare_loop(state, true); }
void BM_BareWorldStep(benchmark::State& state) { bare_loop(state, false); }

// the episode is timed whole (world built and all); the bare loop only while it steps
BENCHMARK(BM_AdamEpisode)->DenseRange(0, 5)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AdamEpisodeEarlierDefaults)->DenseRange(0, 5)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AdamEvaluation)->DenseRange(0, 5)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AdamEvaluationEarlierDefaults)->DenseRange(0, 5)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BareQuickStep)->DenseRange(0, 5)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BareWorldStep)->Arg(1)->Arg(5)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
