#include "report/run_plots.h"

#include <algorithm>

#include "core/numbers.h"
#include "report/line_chart.h"
#include "report/path_plot.h"

namespace adam::report {

namespace {

// colours that stay apart for colour-blind readers (Okabe-Ito)
const char* const kBlue = "#0a5fa8";
const char* const kOrange = "#e08a00";
const char* const kGreen = "#009e73";
const char* const kVermilion = "#d55e00";
const char* const kPurple = "#8c5aa8";

std::vector<double> iterations(const std::vector<evo::LogRow>& log) {
  std::vector<double> x;
  for (const auto& r : log) x.push_back(r.iteration);
  return x;
}

template <class Field>
std::vector<double> column(const std::vector<evo::LogRow>& log, Field field) {
  std::vector<double> y;
  for (const auto& r : log) y.push_back(static_cast<double>(r.*field));
  return y;
}

}  // namespace

Plot fitness_plot(const std::vector<evo::LogRow>& log, const std::vector<BaselineLine>& baselines) {
  LineChart c;
  c.title = "Fitness per iteration: best, median and mean of the population, and the baselines";
  c.x_label = "iteration";
  c.y_label = "distance covered (m)";
  c.height = 360;
  const auto x = iterations(log);
  c.series.push_back({"best", x, column(log, &evo::LogRow::best), kBlue, 2.5, false});
  c.series.push_back({"median", x, column(log, &evo::LogRow::median), kOrange, 2.0, false});
  c.series.push_back({"mean", x, column(log, &evo::LogRow::mean), kGreen, 2.0, false});
  const char* const colours[] = {kVermilion, kPurple};
  const char* const dashes[] = {"7 4", "2 3"};
  for (std::size_t i = 0; i < baselines.size(); ++i)
    c.references.push_back({baselines[i].name + " " + core::format_fixed(baselines[i].distance, 3) + " m",
                            baselines[i].distance, colours[i % 2], dashes[i % 2]});
  return {draw_line_chart(c), c.width, c.height};
}

Plot modules_plot(const std::vector<evo::LogRow>& log) {
  LineChart c;
  c.title = "Mean number of modules per robot over the run";
  c.x_label = "iteration";
  c.y_label = "modules per robot";
  c.width = 460;
  c.height = 300;
  c.series.push_back({"mean modules per robot", iterations(log), column(log, &evo::LogRow::mean_modules), kBlue, 2.0,
                      false});
  return {draw_line_chart(c), c.width, c.height};
}

Plot diversity_plot(const std::vector<evo::LogRow>& log, int population) {
  LineChart c;
  c.title = "Distinct body plans in the population over the run";
  c.x_label = "iteration";
  c.y_label = "distinct bodies";
  c.width = 460;
  c.height = 300;
  c.integer_y = true;
  c.series.push_back({"distinct bodies", iterations(log), column(log, &evo::LogRow::diversity), kGreen, 2.0, false});
  c.references.push_back({"population " + std::to_string(population), static_cast<double>(population), "#888", "4 3"});
  return {draw_line_chart(c), c.width, c.height};
}

Plot com_path_plot(const sim::Trajectory& trajectory) {
  const PathPlot plot;
  return {draw_path_plot(trajectory, plot), plot.width, plot.height};
}

Plot lineage_plot(const std::vector<evo::Record>& line) {
  LineChart c;
  c.title = "Fitness along the best robot's line of mothers";
  c.x_label = "iteration born";
  c.y_label = "distance covered (m)";
  c.height = 300;
  Series s{"ancestor's fitness", {}, {}, kBlue, 2.0, true};
  for (auto it = line.rbegin(); it != line.rend(); ++it) {
    s.x.push_back(it->born);
    s.y.push_back(it->fitness);
  }
  c.series.push_back(std::move(s));
  return {draw_line_chart(c), c.width, c.height};
}

}  // namespace adam::report
