// adam verify: per condition the distance and its ratio to the nominal one, a verdict,
// exit 0 for robust and fragile alike, 1 for bad input with the file, line and column.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "app/commands.h"
#include "support/files.h"

namespace adam::app {
namespace {

struct Ran {
  int code;
  std::string out;
  std::string err;
};

Ran verify(const VerifyOptions& o) {
  std::ostringstream out, err;
  const int code = run_verify(o, out, err);
  return {code, out.str(), err.str()};
}

class Verify : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = tmp.path() + "/" + name;
    std::ofstream(path) << text;
    return path;
  }
  adam::testing::TempDir tmp;
};

// evolved under the old physics; its distance lives in the step and the solver
constexpr const char* kLunger = R"(robot lunger
body {
  module m0 elastic angle -2.29 {
    P9 -> P5 orient 2 : module m1 powered angle -45.67
  }
}
control {
  m1 amplitude 50.96 frequency 2 phase 272.01
}
)";

TEST_F(Verify, TheCaterpillarIsRobustInJson) {
  VerifyOptions o;
  o.robot = adam::testing::source_path("examples/caterpillar.adam");
  o.config = write("short.toml", "[simulation]\nseconds = 4\n");
  o.json = true;
  const Ran r = verify(o);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["robot"], "caterpillar");
  EXPECT_EQ(j["verdict"], "robust");
  EXPECT_TRUE(j["broken_by"].is_null());
  EXPECT_GE(j["worst_ratio"].get<double>(), 0.8);
  ASSERT_EQ(j["conditions"].size(), 8u);
  const double nominal = j["nominal"].get<double>();
  EXPECT_GT(nominal, 0.1);
  double worst = 1;
  std::string worst_name;
  for (const auto& c : j["conditions"]) {
    EXPECT_TRUE(c["agrees"].get<bool>()) << c["condition"];
    const double ratio = c["ratio"].get<double>();
    EXPECT_NEAR(ratio, c["distance"].get<double>() / nominal, 1e-12);
    const double closeness = std::min(ratio, 1 / ratio);
    if (closeness < worst) {
      worst = closeness;
      worst_name = c["condition"];
    }
  }
  EXPECT_DOUBLE_EQ(j["worst_ratio"].get<double>(), worst);
  EXPECT_EQ(j["worst_condition"], worst_name);
}

TEST_F(Verify, AFragileRobotNamesTheConditionThatBrokeItAndStillExitsZero) {
  VerifyOptions o;
  o.robot = write("lunger.adam", kLunger);
  const Ran r = verify(o);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("lunger: "), std::string::npos) << r.out;
  for (const char* name : {"exact solver", "dt/4", "seed 1", "seed 2", "seed 3", "friction x0.9", "friction x1.1",
                           "heading 45 deg"})
    EXPECT_NE(r.out.find(name), std::string::npos) << name << "\n" << r.out;
  EXPECT_NE(r.out.find("disagrees"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nfragile: broken by "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(worst ratio 0."), std::string::npos) << r.out;
}

TEST_F(Verify, StopReasonsNameModulesByTheirPaths) {
  VerifyOptions o;
  o.robot = write("s9.adam", "robot r body { module base powered { P5 -> P0 : module s9 powered {\n"
                             "  P5 -> P0 : module tip powered } } }\ncontrol { default amplitude 60 frequency 3 }\n");
  // gains far too high for the step: the hinges fly past their stops
  o.config = write("wild.toml", "[simulation]\nmotor_stiffness = 100\nmotor_damping = 0.001\ntorque_limit = 100\n"
                                "speed_limit = 1000\ndt = 0.02\n");
  const Ran r = verify(o);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("(stopped: the hinge of module s9 went to "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("module m"), std::string::npos) << r.out;
}

TEST_F(Verify, BadInputIsExitOneWithFileLineAndColumn) {
  VerifyOptions o;
  o.robot = write("broken.adam", "robot r\nbody { module a sprocket }\n");
  Ran r = verify(o);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("broken.adam:2:"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());

  o.robot = adam::testing::source_path("examples/caterpillar.adam");
  o.config = write("bad.toml", "[simulation]\ndt = 5\n");
  r = verify(o);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("bad.toml:2:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[0.0005, 0.02]"), std::string::npos) << r.err;

  o.config.clear();
  o.robot = tmp.path() + "/missing.adam";
  r = verify(o);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("missing.adam"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace adam::app
