#include "report/summary_plots.h"

#include "core/numbers.h"
#include "report/line_chart.h"

namespace adam::report {

namespace {

// the baselines in greys and dashes, apart from the variants' colours
std::vector<Reference> references(const std::vector<BaselineLine>& baselines) {
  const char* const colours[] = {"#555", "#999"};
  const char* const dashes[] = {"7 4", "2 3"};
  std::vector<Reference> out;
  for (std::size_t i = 0; i < baselines.size(); ++i)
    out.push_back({baselines[i].name + " " + core::format_fixed(baselines[i].distance, 3) + " m", baselines[i].distance,
                   colours[i % 2], dashes[i % 2]});
  return out;
}

}  // namespace

Plot curves_plot(const std::vector<VariantCurve>& curves, const std::vector<BaselineLine>& baselines) {
  LineChart c;
  c.title = "Mean best fitness per iteration of each variant, with the 95 % bootstrap interval of the mean";
  c.x_label = "iteration";
  c.y_label = "best distance covered (m)";
  c.height = 380;
  for (const auto& curve : curves) {
    Series s{curve.name + " (mean)", curve.iterations, {}, curve.colour, 2.5, false};
    Band b{curve.name + ": 95 % interval of the mean", curve.iterations, {}, {}, curve.colour, 0.18};
    for (const auto& i : curve.band) {
      s.y.push_back(i.estimate);
      b.lo.push_back(i.lo);
      b.hi.push_back(i.hi);
    }
    c.series.push_back(std::move(s));
    c.bands.push_back(std::move(b));
  }
  c.references = references(baselines);
  return {draw_line_chart(c), c.width, c.height};
}

Plot final_best_plot(const std::vector<BoxGroup>& groups, const std::vector<BaselineLine>& baselines) {
  BoxPlot p;
  p.title = "Final best fitness of every run, by variant";
  p.y_label = "final best distance (m)";
  p.groups = groups;
  p.references = references(baselines);
  return {draw_box_plot(p), p.width, p.height};
}

}  // namespace adam::report
