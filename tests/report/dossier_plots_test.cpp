// The dossier's gait diagram and joint traces: a bar for every contact where its interval
// lies, rows and panels named by module path, stop hits marked.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "report/gait_diagram.h"
#include "report/joint_traces.h"
#include "support/files.h"
#include "support/xml_check.h"

namespace adam::report {
namespace {

using testing::XmlDocument;

// two modules "body" and "tail", 5 s at 10 fps, the timed phase from 1 s
sim::Trajectory two_modules() {
  sim::Trajectory t;
  t.fps = 10.0;
  t.settle = 1.0;
  t.modules = {"body", "tail"};
  t.hinge_modules = {0, 1};
  for (int k = 0; k <= 50; ++k) {
    sim::TrajectoryFrame f;
    f.time = k / 10.0;
    f.cubes.resize(4);
    sim::HingeSample body;
    body.angle = (k >= 10 && k <= 12) ? 90.0 : (k == 30 || k == 31) ? -92.0 : k == 40 ? 89.5 : 10.0;
    body.target = 20.0 * std::sin(f.time);
    body.rate = 30.0;
    body.torque = 0.1 * k;
    sim::HingeSample tail;
    tail.angle = 5.0;
    tail.rate = 180.0 / core::kPi;  // 1 rad/s
    tail.torque = 0.5;              // so 0.5 W throughout
    f.hinges = {body, tail};
    t.frames.push_back(f);
  }
  return t;
}

sim::GaitStats contacts() {
  sim::GaitStats g;
  g.seconds = 4.0;
  g.cubes.resize(4);
  g.cubes[0].contacts = {{1.0, 2.0}, {2.5, 3.0}};
  g.cubes[0].duty_factor = 0.375;
  g.cubes[2].contacts = {{0.5, 1.5}};               // starts in the settling phase
  g.cubes[2].duty_factor = 0.125;
  g.cubes[3].contacts = {{1.2, 1.6}, {4.8, 6.0}};   // the last runs past the end
  g.cubes[3].duty_factor = 0.15;
  return g;
}

// the drawing, in the build folder for a person to look at
void leave(const std::string& name, const std::string& text) {
  std::filesystem::create_directories("dossier_plots");
  testing::write_file(std::filesystem::path("dossier_plots") / name, text);
}

struct Bar {
  double x, y, w;
  std::string label;
};

std::vector<Bar> bars(const XmlDocument& doc) {
  const std::string rect = "//*[local-name()='rect'][@class='contact']";
  const auto x = doc.values(rect + "/@x"), y = doc.values(rect + "/@y"), w = doc.values(rect + "/@width"),
             label = doc.values(rect + "/@data-label");
  std::vector<Bar> out;
  for (std::size_t i = 0; i < x.size(); ++i) out.push_back({std::stod(x[i]), std::stod(y[i]), std::stod(w[i]), label[i]});
  return out;
}

TEST(GaitDiagram, DrawsEveryContactWhereItsIntervalLies) {
  const std::string text = gait_diagram_svg(two_modules(), contacts());
  leave("gait_diagram.svg", text);
  XmlDocument doc(text);
  ASSERT_TRUE(doc.ok()) << doc.error();
  const auto b = bars(doc);
  ASSERT_EQ(b.size(), 5u);  // cube 1 has none; the ones cut at the phase's ends stay
  EXPECT_EQ(b[0].label, "body A: 1.00 to 2.00 s");
  EXPECT_EQ(b[2].label, "tail A: 0.50 to 1.50 s");
  // the scale from the first bar (1 s from the phase's start), then every bar against it
  const double left = b[0].x, scale = b[0].w;
  ASSERT_GT(scale, 100.0);
  const std::vector<std::pair<double, double>> expected = {{1.0, 2.0}, {2.5, 3.0}, {1.0, 1.5}, {1.2, 1.6}, {4.8, 5.0}};
  for (std::size_t i = 0; i < b.size(); ++i) {
    EXPECT_NEAR(b[i].x, left + (expected[i].first - 1.0) * scale, 0.05) << b[i].label;
    EXPECT_NEAR(b[i].w, (expected[i].second - expected[i].first) * scale, 0.05) << b[i].label;
  }
  // one row per cube, in cube order
  EXPECT_DOUBLE_EQ(b[0].y, b[1].y);
  EXPECT_DOUBLE_EQ(b[3].y, b[4].y);
  const double row = (b[2].y - b[0].y) / 2.0;
  EXPECT_GT(row, 8.0);
  EXPECT_NEAR(b[3].y - b[2].y, row, 0.01);
  // rows are labelled with module path and cube, duty factors at the right
  const auto texts = doc.values("//*[local-name()='text']");
  for (const char* label : {"body A", "body B", "tail A", "tail B", "38 %", "0 %", "13 %", "15 %"})
    EXPECT_NE(std::find(texts.begin(), texts.end(), label), texts.end()) << label;
}

TEST(GaitDiagram, EmptyStatsStillDraw) {
  XmlDocument doc(gait_diagram_svg(sim::Trajectory{}, sim::GaitStats{}));
  ASSERT_TRUE(doc.ok()) << doc.error();
  EXPECT_EQ(doc.count("//*[local-name()='rect'][@class='contact']"), 0u);
}

TEST(JointTraces, OnePanelPerHingeWithItsSeriesAndStops) {
  const auto t = two_modules();
  const std::string text = joint_traces_svg(t);
  leave("joint_traces.svg", text);
  XmlDocument doc(text);
  ASSERT_TRUE(doc.ok()) << doc.error();
  EXPECT_EQ(doc.values("//*[local-name()='rect'][@class='joint']/@data-label"),
            (std::vector<std::string>{"body", "tail"}));
  const std::string series = "//*[local-name()='polyline'][@class='series']";
  EXPECT_EQ(doc.values(series + "/@data-label"),
            (std::vector<std::string>{"body target", "body angle", "body torque", "body power", "tail target",
                                      "tail angle", "tail torque", "tail power"}));
  for (const auto& points : doc.values(series + "/@points")) EXPECT_EQ(testing::polyline_vertices(points), 51);
  // the body hinge reaches its stops twice (at 90 and past -90); 89.5 is not a stop
  EXPECT_EQ(doc.values("//*[local-name()='circle'][@class='stop']/@data-label"),
            (std::vector<std::string>{"body at its stop at 1.00 s", "body at its stop at 3.00 s"}));
  // constant power is a flat line, a rising torque a rising one (smaller y)
  const auto ys = [&](const std::string& label) {
    std::vector<double> out;
    std::istringstream in(doc.values(series + "[@data-label='" + label + "']/@points").at(0));
    std::string pair;
    while (in >> pair) out.push_back(std::stod(pair.substr(pair.find(',') + 1)));
    return out;
  };
  const auto power = ys("tail power");
  EXPECT_DOUBLE_EQ(*std::min_element(power.begin(), power.end()), *std::max_element(power.begin(), power.end()));
  const auto torque = ys("body torque");
  EXPECT_GT(torque.front(), torque.back());
}

TEST(JointTraces, NoHingesNoPanels) {
  sim::Trajectory t = two_modules();
  t.hinge_modules.clear();
  for (auto& f : t.frames) f.hinges.clear();
  XmlDocument doc(joint_traces_svg(t));
  ASSERT_TRUE(doc.ok()) << doc.error();
  EXPECT_EQ(doc.count("//*[local-name()='rect'][@class='joint']"), 0u);
}

}  // namespace
}  // namespace adam::report
