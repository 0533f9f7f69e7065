#include <gtest/gtest.h>

#include "script/script_testing.h"

namespace adam::script {
namespace {

using testing::load_ok;

std::string fmt(const std::string& text) {
  auto r = format(text, "test.adam");
  EXPECT_TRUE(r.ok()) << core::format_all(r.diagnostics());
  return r.ok() ? *r : std::string();
}

TEST(Print, CanonicalLayout) {
  const std::string messy =
      "robot   r part leg{module hip powered{P5->P0 orient 1:module shin powered angle -30.0}}\n"
      "body{module spine rigid{P1 -> P0 orient 0 : use leg as fl P2->P0 orient 1:use leg as fr}}\n"
      "control{default frequency 1.0 *.hip amplitude 35 fr.hip phase 180}";
  const std::string want = R"(robot r

part leg {
  module hip powered {
    P5 -> P0 orient 1 : module shin powered angle -30
  }
}

body {
  module spine rigid {
    P1 -> P0 : use leg as fl
    P2 -> P0 orient 1 : use leg as fr
  }
}

control {
  default frequency 1
  *.hip amplitude 35
  fr.hip phase 180
}
)";
  EXPECT_EQ(fmt(messy), want);
  EXPECT_EQ(fmt(want), want);
}

TEST(Print, CommentsAndBlankLinesStay) {
  const std::string text = R"(# A robot.
# Two lines about it.

robot r  # trailing on the header

# about the body
body {
  module a rigid {  # a is the root
    # before b
    P5 -> P0 : module b rigid  # b

    # after a blank line
    P1 -> P0 : module c rigid
    # last in the block
  }
}
# the end
)";
  EXPECT_EQ(fmt(text), text);
}

TEST(Print, CommentsMoveToTheirLineInCanonicalForm) {
  const std::string text = "robot r body { # opens\nmodule a rigid # a\n{} }  # closes\n";
  const std::string want = "robot r\n\nbody {  # opens\n  module a rigid  # a\n}  # closes\n";
  EXPECT_EQ(fmt(text), want);
  EXPECT_EQ(fmt(want), want);
}

TEST(Print, EmptyBracesAndZeroOrientAreDropped) {
  EXPECT_EQ(fmt("robot r body { module a rigid angle 0 { } }"), "robot r\n\nbody {\n  module a rigid\n}\n");
}

TEST(Print, RobotWithoutPartsUsesDefaultNames) {
  const Loaded l = load_ok(R"(robot walker
body {
  module spine rigid {
    P1 -> P0 orient 1 : module hip powered angle -12.5
    P5 -> P0 : module tail elastic angle 20
  }
}
control { hip amplitude 35 phase 90 }
)");
  const std::string want = R"(# fitness 1.25 m
robot walker

body {
  module m0 rigid {
    P1 -> P0 orient 1 : module m1 powered angle -12.5
    P5 -> P0 : module m2 elastic angle 20
  }
}

control {
  m1 amplitude 35 frequency 1 phase 90
}
)";
  EXPECT_EQ(print_robot(l.robot, {"fitness 1.25 m"}), want);
  // and it reads back as the same robot
  EXPECT_TRUE(robot::identical(load_ok(want).robot, l.robot));
  EXPECT_EQ(fmt(want), want);
}

TEST(Print, NoControlSectionWithoutPoweredModules) {
  robot::Robot r;
  r.name = "brick";
  r.modules.resize(1);
  EXPECT_EQ(print_robot(r), "robot brick\n\nbody {\n  module m0 rigid\n}\n");
}

TEST(Print, ValidNames) {
  EXPECT_TRUE(is_valid_name("best_12"));
  EXPECT_TRUE(is_valid_name("_x"));
  EXPECT_FALSE(is_valid_name("12"));
  EXPECT_FALSE(is_valid_name("angle"));
  EXPECT_FALSE(is_valid_name("P3"));
  EXPECT_FALSE(is_valid_name("a-b"));
  EXPECT_FALSE(is_valid_name(""));
  for (const char* keyword : {"robot", "part", "body", "control", "module", "use", "as", "angle", "orient", "default",
                              "amplitude", "frequency", "phase", "rigid", "elastic", "powered"}) {
    EXPECT_FALSE(is_valid_name(keyword)) << keyword;
    EXPECT_TRUE(is_valid_name(std::string(keyword) + "s")) << keyword;
    EXPECT_TRUE(is_valid_name(std::string(keyword).substr(1))) << keyword;
  }
}

// a straight chain of `n` powered modules, as a checkpoint may hold a robot of any size
robot::Robot chain_robot(int n) {
  robot::Robot r;
  r.name = "chain";
  r.modules.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    auto& m = r.modules[static_cast<std::size_t>(i)];
    m.kind = robot::Kind::powered;
    m.amplitude = 30;
    m.phase = 45.0 * (i % 8);
    if (i == 0) continue;
    m.parent = i - 1;
    m.parent_face = 5;
  }
  return r;
}

TEST(Print, ARobotOfAnyDepthHasADocument) {
  // 200,000 levels: more than any script may nest, and once more than the stack held
  Document doc = document_of(chain_robot(200000));
  const Node* n = &doc.body;
  int depth = 1;
  for (; !n->children.empty(); ++depth) {
    ASSERT_EQ(n->children.size(), 1u);
    n = &n->children.front().node;
  }
  EXPECT_EQ(depth, 200000);
  EXPECT_EQ(n->name, "m199999");
  EXPECT_EQ(doc.control.size(), 200000u);
  // building it walks the whole tree and stops at the module limit
  const auto built = build(doc, "deep.adam", {}, {});
  ASSERT_FALSE(built.ok());
  EXPECT_EQ(built.diagnostics().size(), 1u);
  EXPECT_EQ(built.diagnostics()[0].message, "the robot has more than 1000 modules");
}

TEST(Print, TheLargestRobotPrintsAndReadsBack) {
  const robot::Robot r = chain_robot(1000);
  const std::string text = print_robot(r);
  EXPECT_NE(text.find("\n" + std::string(2 * 1000, ' ') + "P5 -> P0 : module m999 powered\n"), std::string::npos);
  EXPECT_TRUE(robot::identical(load_ok(text).robot, r));
}

}  // namespace
}  // namespace adam::script
