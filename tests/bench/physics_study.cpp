// The physics study's probe: simulates robots under given settings and one condition and
// prints, per robot, one tab-separated line: name, distance (m), deepest sink into the
// ground (mm), farthest past a hinge stop (deg), steps, processor seconds, steps per
// processor second, real-time factor (the fastest of --repeat runs), and how the episode
// ended. With --verify, per robot instead: name, nominal distance, verdict, worst ratio,
// the condition that broke it, processor seconds, and each condition's ratio.
// tests/bench/convergence.py runs it over the grids of docs/physics.md.
//
//   bench_physics [--set KEY=VALUE]... [--seed N] [--heading DEG] [--friction-scale F]
//                 [--exact] [--divisor N] [--repeat N] [--verify] ROBOT.adam...

#include <algorithm>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/numbers.h"
#include "script/script.h"
#include "sim/episode.h"
#include "sim/verify.h"

namespace {

using namespace adam;

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "bench_physics: " << why << "\n"
            << "usage: bench_physics [--set KEY=VALUE]... [--seed N] [--heading DEG] [--friction-scale F]"
               " [--exact] [--divisor N] [--repeat N] [--verify] ROBOT.adam...\n";
  std::exit(2);
}

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double number(const std::string& text, const std::string& what) {
  const auto v = core::parse_double(text);
  if (!v) usage(what + ": not a number: '" + text + "'");
  return *v;
}

void set_key(sim::Settings& s, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) usage("--set wants KEY=VALUE, got '" + assignment + "'");
  const std::string key = assignment.substr(0, eq);
  for (const auto& f : sim::setting_fields())
    if (key == f.key) {
      sim::set(s, f, number(assignment.substr(eq + 1), key));
      return;
    }
  usage("no setting '" + key + "'");
}

}  // namespace

int main(int argc, char** argv) {
  sim::Settings settings;
  sim::Condition condition;
  int repeat = 1;
  bool verifying = false;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--set") set_key(settings, value());
    else if (a == "--seed") condition.solver_seed = static_cast<unsigned>(number(value(), a));
    else if (a == "--heading") condition.heading = number(value(), a);
    else if (a == "--friction-scale") condition.friction_scale = number(value(), a);
    else if (a == "--exact") condition.exact_solver = true;
    else if (a == "--divisor") condition.step_divisor = static_cast<int>(number(value(), a));
    else if (a == "--repeat") repeat = static_cast<int>(number(value(), a));
    else if (a == "--verify") verifying = true;
    else if (a.rfind("--", 0) == 0) usage("unknown option " + a);
    else files.push_back(a);
  }
  if (files.empty()) usage("no robot given");
  if (const auto problems = sim::validate(settings); !problems.empty()) usage(core::format_all(problems));
  if (const std::string bad = sim::check(condition); !bad.empty()) usage(bad);
  for (const auto& file : files) {
    std::ifstream in(file);
    if (!in) usage("cannot read " + file);
    std::ostringstream text;
    text << in.rdbuf();
    const auto loaded = script::load(text.str(), file);
    if (!loaded.ok()) {
      std::cerr << core::format_all(loaded.diagnostics());
      return 1;
    }
    // processor time, the least of the repeats: on a shared machine others only ever
    // slow a run down, and wall time counts their share too
    if (verifying) {
      const double start = cpu_seconds();
      const sim::Verification v = sim::verify(loaded->robot, settings);
      std::printf("%s\t%.4f\t%s\t%.3f\t%s\t%.1f", loaded->robot.name.c_str(), v.nominal, sim::verdict_name(v),
                  v.worst_ratio, v.broken_by.empty() ? "-" : v.broken_by.c_str(), cpu_seconds() - start);
      for (const auto& c : v.conditions) std::printf("\t%s=%.3f", c.name.c_str(), c.ratio);
      std::printf("\n");
      continue;
    }
    sim::EpisodeResult r;
    double wall = 1e30;
    for (int k = 0; k < repeat; ++k) {
      const double start = cpu_seconds();
      r = sim::simulate(loaded->robot, settings, condition);
      wall = std::min(wall, cpu_seconds() - start);
    }
    const double steps_per_s = static_cast<double>(r.steps) / wall;
    std::printf("%s\t%.4f\t%.2f\t%.2f\t%ld\t%.4f\t%.0f\t%.1f\t%s\n", loaded->robot.name.c_str(), r.distance,
                1000 * r.max_sink, r.max_stop_excess, r.steps, wall, steps_per_s,
                steps_per_s * sim::apply(settings, condition).dt, sim::stop_name(r.stop));
  }
  return 0;
}
