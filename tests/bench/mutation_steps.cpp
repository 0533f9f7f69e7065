// How often a step of Gaussian noise on a robot's numbers makes it go farther: for each
// robot, N children whose numbers (initial angles, amplitudes, frequency, phases) are
// mutated as the config's [evolution.mutation] says, with its structural rates at 0, each
// scored as a run scores it (the least distance over robust_evaluations episodes). Each
// `--step F` row scales every sigma by F; each `--smallest S` row draws the factor per
// child log-uniformly from [S, 1], as mutation.smallest_scale does. For an evolved best,
// the share of farther children says whether the steps are small enough to tune it.
//   bench_mutation_steps [--config C.toml] [--children N] [--step F]... [--smallest S]... ROBOT.adam...

#include <algorithm>
#include <optional>
#include <cstdio>
#include <string>
#include <vector>

#include "core/numbers.h"
#include "core/rng.h"
#include "evo/detail/mutation.h"
#include "runs/config.h"
#include "runs/robot_file.h"
#include "runs/sim_evaluator.h"

namespace {

using namespace adam;

struct Row {
  std::string label;
  evo::Config config;
};

// the numbers-only mutation of `base`, its sigmas scaled by `step` and its factor drawn
// from [smallest, 1]
evo::Config numbers_only(evo::Config base, double step, double smallest) {
  evo::MutationConfig& m = base.mutation;
  m.parent_face_rate = m.child_face_rate = m.orient_rate = m.kind_rate = m.delete_rate = m.grow_rate = 0;
  m.angle_sigma *= step;
  m.amplitude_sigma *= step;
  m.frequency_sigma *= step;
  m.phase_sigma *= step;
  m.smallest_scale = smallest;
  return base;
}

}  // namespace

int main(int argc, char** argv) {
  std::string config_path;
  int children = 40;
  std::vector<std::pair<bool, double>> asked;  // (log-uniform, value)
  std::vector<std::string> robots;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--config" && has_value) {
      config_path = argv[++i];
    } else if (a == "--children" && has_value) {
      const auto n = core::parse_double(argv[++i]);
      if (!n || *n < 1 || *n > 100000) return std::fprintf(stderr, "--children needs a count in [1, 100000]\n"), 2;
      children = static_cast<int>(*n);
    } else if ((a == "--step" || a == "--smallest") && has_value) {
      const auto v = core::parse_double(argv[++i]);
      if (!v || *v <= 0 || *v > (a == "--step" ? 10.0 : 1.0))
        return std::fprintf(stderr, "%s needs a number in (0, %s]\n", a.c_str(), a == "--step" ? "10" : "1"), 2;
      asked.emplace_back(a == "--smallest", *v);
    } else if (!a.empty() && a[0] != '-') {
      robots.push_back(a);
    } else {
      robots.clear();
      break;
    }
  }
  if (robots.empty()) {
    std::fputs("usage: bench_mutation_steps [--config C.toml] [--children N] [--step F]... [--smallest S]... ROBOT.adam...\n",
               stderr);
    return 2;
  }
  const auto config = runs::load_config(config_path);
  if (!config) {
    std::fputs(core::format_all(config.diagnostics()).c_str(), stderr);
    return 1;
  }
  if (asked.empty()) asked = {{false, 1.0}, {false, 0.3}, {false, 0.1}, {true, 0.1}};
  std::vector<Row> rows;
  for (const auto& [log_uniform, v] : asked)
    rows.push_back({log_uniform ? "factor in [" + core::format_double(v) + ", 1]" : "sigmas x " + core::format_double(v),
                    numbers_only(config->evolution, log_uniform ? 1.0 : v, log_uniform ? v : 1.0)});
  const sim::Settings& settings = config->simulation;
  const evo::EvaluateOne score = runs::sim_evaluator(settings, config->evolution.robust_evaluations);

  std::printf("| robot | its fitness m | numbers mutated | children farther | median child / robot | farthest child / robot |\n");
  std::printf("|---|---|---|---|---|---|\n");
  int failures = 0;
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const std::string& file = robots[r];
    const auto loaded = runs::load_robot_file(file, config_path);  // built at the config's cube size and mass
    if (!loaded) {
      std::fputs(core::format_all(loaded.diagnostics()).c_str(), stderr);
      ++failures;
      continue;
    }
    const robot::Robot& parent = loaded->loaded.robot;
    const double base = score(parent).fitness;
    const std::string name = file.substr(file.find_last_of('/') + 1);
    for (const Row& row : rows) {
      core::Rng rng(1000 + r);  // the same draws for every row of one robot
      std::vector<double> ratios;
      int farther = 0;
      for (int k = 0; k < children; ++k) {
        robot::Robot child = parent;
        evo::mutate(child, rng, row.config);
        const double f = score(child).fitness;
        farther += f > base;
        ratios.push_back(base > 0 ? f / base : 0.0);
      }
      std::sort(ratios.begin(), ratios.end());
      std::printf("| %s | %.3f | %s | %d of %d | %.2f | %.2f |\n", name.c_str(), base, row.label.c_str(), farther,
                  children, ratios[ratios.size() / 2], ratios.back());
      std::fflush(stdout);
    }
  }
  return failures == 0 ? 0 : 1;
}
