// The SVG plots parse, draw every data point, say what they show, and escape labels.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "report/line_chart.h"
#include "report/path_plot.h"
#include "report/run_plots.h"
#include "report/svg.h"
#include "support/xml_check.h"

namespace adam::report {
namespace {

using testing::polyline_vertices;
using testing::XmlDocument;

const char* const kSeries = "//*[local-name()='polyline'][@class='series']";

std::vector<evo::LogRow> log_of(int n) {
  std::vector<evo::LogRow> log;
  for (int i = 0; i < n; ++i) {
    evo::LogRow r;
    r.iteration = i;
    r.best = 0.1 + 0.02 * i;
    r.median = 0.05 + 0.01 * i;
    r.mean = 0.06 + 0.01 * i;
    r.mean_modules = 4.0 + 0.1 * i;
    r.diversity = 8 - i % 3;
    log.push_back(r);
  }
  return log;
}

std::vector<Point> points_of(const std::string& attribute) {
  std::vector<Point> out;
  std::istringstream in(attribute);
  std::string pair;
  while (in >> pair) {
    const auto comma = pair.find(',');
    out.push_back({std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1))});
  }
  return out;
}

TEST(Svg, EscapesTextAndAttributes) {
  Svg svg(100, 50, "<title>");
  svg.text(1, 2, "<script>alert(1)</script>", {});
  const std::string text = svg.str();
  EXPECT_EQ(text.find("<script"), std::string::npos);
  XmlDocument doc(text);
  ASSERT_TRUE(doc.ok()) << doc.error();
  EXPECT_EQ(doc.values("//*[local-name()='text']"), std::vector<std::string>{"<script>alert(1)</script>"});
}

TEST(Svg, NumbersAreShortAndFinite) {
  EXPECT_EQ(svg_number(12.5), "12.5");
  EXPECT_EQ(svg_number(3.0), "3");
  EXPECT_EQ(svg_number(-0.001), "0");
  EXPECT_EQ(svg_number(1.005e3), "1005");
  EXPECT_EQ(svg_number(std::nan("")), "0");
}

TEST(Svg, TextWidthsFollowTheLetters) {
  EXPECT_DOUBLE_EQ(text_width("", 12.0), 0.0);
  EXPECT_LT(text_width("iiii", 12.0), text_width("mmmm", 12.0));
  EXPECT_DOUBLE_EQ(text_width("ab", 24.0), 2.0 * text_width("ab", 12.0));
  EXPECT_DOUBLE_EQ(text_width("\u00d7", 12.0), text_width("x", 12.0) + 0.04 * 12.0) << "one letter, not two bytes";
  // "caterpillar 0.339 m" is about 99 px wide at 12 px in Helvetica
  EXPECT_NEAR(text_width("caterpillar 0.339 m", 12.0), 99.0, 10.0);
}

TEST(FitnessPlot, DrawsEverySeriesPointAndTheBaselines) {
  const auto log = log_of(12);
  const Plot plot = fitness_plot(log, {{"caterpillar", 0.339}, {"quadruped", 0.373}});
  XmlDocument doc(plot.svg, "fitness.svg");
  ASSERT_TRUE(doc.ok()) << doc.error();
  EXPECT_EQ(doc.values("/*/@width"), std::vector<std::string>{std::to_string(plot.width)});
  const auto labels = doc.values(std::string(kSeries) + "/@data-label");
  EXPECT_EQ(labels, (std::vector<std::string>{"best", "median", "mean"}));
  for (const auto& points : doc.values(std::string(kSeries) + "/@points")) EXPECT_EQ(polyline_vertices(points), 12);
  const auto texts = doc.values("//*[local-name()='text']");
  const auto has = [&](const std::string& t) { return std::find(texts.begin(), texts.end(), t) != texts.end(); };
  EXPECT_TRUE(has("distance covered (m)"));
  EXPECT_TRUE(has("iteration"));
  EXPECT_TRUE(has("caterpillar 0.339 m"));
  EXPECT_TRUE(has("quadruped 0.373 m"));
  EXPECT_TRUE(has("0.0")) << "the y axis starts at zero";
}

TEST(FitnessPlot, HigherFitnessIsHigherOnThePage) {
  const Plot plot = fitness_plot(log_of(5), {});
  XmlDocument doc(plot.svg);
  const auto best = points_of(doc.values(std::string(kSeries) + "[@data-label='best']/@points").at(0));
  ASSERT_EQ(best.size(), 5u);
  for (std::size_t i = 1; i < best.size(); ++i) {
    EXPECT_GT(best[i].x, best[i - 1].x);
    EXPECT_LT(best[i].y, best[i - 1].y) << "SVG y grows downwards";
  }
}

TEST(LineChart, ASinglePointStillShows) {
  const Plot plot = modules_plot(log_of(1));
  XmlDocument doc(plot.svg);
  ASSERT_TRUE(doc.ok()) << doc.error();
  EXPECT_EQ(polyline_vertices(doc.values(std::string(kSeries) + "/@points").at(0)), 1);
  EXPECT_GE(doc.count("//*[local-name()='circle']"), 1u) << "a marker on the lone point";
}

TEST(LineChart, LeavesOutNonFiniteValuesAndEscapesLabels) {
  LineChart c;
  c.x_label = "x <i>";
  c.y_label = "y";
  c.series.push_back({"<script>", {0, 1, 2, 3}, {1.0, std::nan(""), 2.0, INFINITY}, "#000", 1.0, false});
  const std::string svg = draw_line_chart(c);
  XmlDocument doc(svg);
  ASSERT_TRUE(doc.ok()) << doc.error();
  EXPECT_EQ(polyline_vertices(doc.values(std::string(kSeries) + "/@points").at(0)), 2);
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
}

TEST(DiversityPlot, ShowsThePopulationAsItsCeiling) {
  const Plot plot = diversity_plot(log_of(6), 8);
  XmlDocument doc(plot.svg);
  ASSERT_TRUE(doc.ok()) << doc.error();
  const auto texts = doc.values("//*[local-name()='text']");
  EXPECT_NE(std::find(texts.begin(), texts.end(), "population 8"), texts.end());
  EXPECT_NE(std::find(texts.begin(), texts.end(), "distinct bodies"), texts.end());
}

TEST(LineagePlot, OnePointPerAncestorOldestFirst) {
  const std::vector<evo::Record> line = {{9, {7}, evo::Operator::mutation, 3, 0.5},
                                         {7, {4}, evo::Operator::mutation, 2, 0.4},
                                         {4, {}, evo::Operator::random, 0, 0.3}};
  XmlDocument doc(lineage_plot(line).svg);
  ASSERT_TRUE(doc.ok()) << doc.error();
  const auto pts = points_of(doc.values(std::string(kSeries) + "/@points").at(0));
  ASSERT_EQ(pts.size(), 5u) << "three points joined by steps";
  EXPECT_LT(pts.front().x, pts.back().x);
}

sim::Trajectory path_of(const std::vector<std::pair<double, double>>& xy, double settle_frames) {
  sim::Trajectory t;
  t.fps = 10.0;
  t.settle = settle_frames / t.fps;
  for (std::size_t i = 0; i < xy.size(); ++i) {
    sim::TrajectoryFrame f;
    f.time = static_cast<double>(i) / t.fps;
    f.com = {xy[i].first, xy[i].second, 0.05};
    t.frames.push_back(f);
  }
  return t;
}

TEST(PathPlot, HasEqualScaleOnBothAxes) {
  // settling at the origin, then 0.5 m along x and 0.25 m along y
  const auto t = path_of({{0, 0}, {0, 0}, {0.5, 0}, {1.0, 0}, {1.0, 0.25}}, 2);
  const Plot plot = com_path_plot(t);
  XmlDocument doc(plot.svg);
  ASSERT_TRUE(doc.ok()) << doc.error();
  const auto timed = points_of(doc.values(std::string(kSeries) + "[@data-label='timed phase']/@points").at(0));
  ASSERT_EQ(timed.size(), 3u);
  const double px_per_m_x = (timed[1].x - timed[0].x) / 0.5;
  const double px_per_m_y = (timed[1].y - timed[2].y) / 0.25;  // y up on the ground, down on the page
  EXPECT_GT(px_per_m_x, 0.0);
  EXPECT_NEAR(px_per_m_x, px_per_m_y, 0.05 * px_per_m_x);
  EXPECT_EQ(doc.count(std::string(kSeries) + "[@data-label='settling']"), 1u);
  const auto texts = doc.values("//*[local-name()='text']");
  EXPECT_NE(std::find(texts.begin(), texts.end(), "x (m)"), texts.end());
  EXPECT_NE(std::find(texts.begin(), texts.end(), "y (m)"), texts.end());
}

TEST(PathPlot, EveryFrameIsAVertexAndTheWholePathIsInside) {
  std::vector<std::pair<double, double>> xy;
  for (int i = 0; i < 90; ++i) xy.push_back({0.01 * i, 0.3 * std::sin(0.1 * i)});
  const Plot plot = com_path_plot(path_of(xy, 30));
  XmlDocument doc(plot.svg);
  ASSERT_TRUE(doc.ok()) << doc.error();
  int vertices = 0;
  for (const auto& p : doc.values(std::string(kSeries) + "/@points")) {
    vertices += polyline_vertices(p);
    for (const auto& v : points_of(p)) {
      EXPECT_GE(v.x, 0.0);
      EXPECT_LE(v.x, plot.width);
      EXPECT_GE(v.y, 0.0);
      EXPECT_LE(v.y, plot.height);
    }
  }
  EXPECT_EQ(vertices, 91) << "90 frames, the first timed one shared with settling";
}

TEST(PathPlot, TheFrameThatEndsSettlingStartsTheTimedPhaseDespiteRounding) {
  auto t = path_of({{0, 0}, {0, 0}, {0.5, 0}, {1.0, 0}, {1.0, 0.25}}, 2);
  t.frames[2].time = t.settle - 1e-12;  // a sum of steps a rounding error short
  XmlDocument doc(com_path_plot(t).svg);
  ASSERT_TRUE(doc.ok()) << doc.error();
  EXPECT_EQ(points_of(doc.values(std::string(kSeries) + "[@data-label='timed phase']/@points").at(0)).size(), 3u);
  EXPECT_EQ(points_of(doc.values(std::string(kSeries) + "[@data-label='settling']/@points").at(0)).size(), 3u);
}

}  // namespace
}  // namespace adam::report
