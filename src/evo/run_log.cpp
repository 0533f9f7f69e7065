#include "evo/run_log.h"

#include <algorithm>
#include <set>
#include <string>

#include "evo/evaluator.h"

namespace adam::evo {

int distinct_bodies(const std::vector<Individual>& population) {
  std::set<std::string> bodies;
  for (const auto& ind : population) {
    std::string key;
    for (const auto& m : ind.robot.modules) {
      key += std::to_string(static_cast<int>(m.kind)) + ":" + std::to_string(m.parent) + ":" +
             std::to_string(m.parent_face) + ":" + std::to_string(m.child_face) + ":" + std::to_string(m.orient) + ";";
    }
    bodies.insert(std::move(key));
  }
  return static_cast<int>(bodies.size());
}

LogRow summarize(const std::vector<Individual>& population) {
  LogRow row;
  if (population.empty()) return row;
  std::vector<double> f;
  double modules = 0;
  for (const auto& ind : population) {
    f.push_back(ind.fitness);
    modules += static_cast<double>(ind.robot.modules.size());
  }
  std::sort(f.begin(), f.end());
  const std::size_t n = f.size();
  row.worst = f.front();
  row.best = f.back();
  row.median = n % 2 == 1 ? f[n / 2] : (f[n / 2 - 1] + f[n / 2]) / 2.0;
  double sum = 0;
  for (double x : f) sum += x;  // ascending, a fixed order
  row.mean = sum / static_cast<double>(n);
  row.mean_modules = modules / static_cast<double>(n);
  row.diversity = distinct_bodies(population);
  return row;
}

LogTotals totals(const std::vector<LogRow>& log) {
  LogTotals t;
  for (const auto& row : log) {
    t.invalid += row.invalid;
    t.failed += row.failed;
    t.verified += row.verified;
  }
  return t;
}

int count_fragile(const std::vector<Failure>& failures) {
  return static_cast<int>(
      std::count_if(failures.begin(), failures.end(), [](const Failure& f) { return is_fragile(f.reason); }));
}

}  // namespace adam::evo
