#include <gtest/gtest.h>

#include "script/script_testing.h"

namespace adam::script {
namespace {

using testing::errors_of;
using testing::index_of;
using testing::load_ok;

constexpr const char* kQuadruped = R"(
# A quadruped: a rigid spine of two modules, four legs of two powered modules each.
robot quadruped

part leg {
  module hip powered {                               # swings fore and aft
    P5 -> P0 orient 1 : module shin powered angle -30  # lifts; bent down to the ground
  }
}

body {
  module spine rigid {
    P1 -> P0 orient 1 : use leg as front_left
    P2 -> P0 orient 1 : use leg as front_right
    P5 -> P0 : module tail rigid {
      P6 -> P0 orient 1 : use leg as back_left
      P7 -> P0 orient 1 : use leg as back_right
    }
  }
}

control {
  default frequency 1.0
  *.hip  amplitude 35
  *.shin amplitude 20 phase 90
  front_right.hip phase 180
  back_left.hip   phase 180
}
)";

TEST(Parse, TheSpecExampleGivesPathsInPreorder) {
  const Loaded l = load_ok(kQuadruped);
  EXPECT_EQ(l.robot.name, "quadruped");
  const std::vector<std::string> want = {"spine", "front_left.hip", "front_left.shin", "front_right.hip",
                                         "front_right.shin", "tail", "back_left.hip", "back_left.shin",
                                         "back_right.hip", "back_right.shin"};
  EXPECT_EQ(l.paths, want);
  const auto& m = l.robot.modules;
  EXPECT_EQ(m[0].kind, robot::Kind::rigid);
  EXPECT_EQ(m[1].parent, 0);
  EXPECT_EQ(m[1].parent_face, 1);
  EXPECT_EQ(m[1].child_face, 0);
  EXPECT_EQ(m[1].orient, 1);
  EXPECT_EQ(m[2].parent, 1);
  EXPECT_EQ(m[2].parent_face, 5);
  EXPECT_EQ(m[2].angle, -30);
  EXPECT_EQ(m[5].parent, 0);
  EXPECT_EQ(m[5].orient, 0);
  EXPECT_EQ(m[6].parent, 5);
  EXPECT_EQ(m[6].parent_face, 6);
}

TEST(Parse, SettingsApplyInOrderAndOverrideOnlyTheirFields) {
  const Loaded l = load_ok(kQuadruped);
  const auto& m = l.robot.modules;
  const auto& fr_hip = m[static_cast<std::size_t>(index_of(l, "front_right.hip"))];
  EXPECT_EQ(fr_hip.amplitude, 35);
  EXPECT_EQ(fr_hip.frequency, 1);
  EXPECT_EQ(fr_hip.phase, 180);
  const auto& fl_hip = m[static_cast<std::size_t>(index_of(l, "front_left.hip"))];
  EXPECT_EQ(fl_hip.phase, 0);
  const auto& shin = m[static_cast<std::size_t>(index_of(l, "back_left.shin"))];
  EXPECT_EQ(shin.amplitude, 20);
  EXPECT_EQ(shin.phase, 90);
  EXPECT_EQ(shin.frequency, 1);
  // rigid modules keep the unset values
  EXPECT_EQ(m[0].amplitude, 0);
  EXPECT_EQ(m[0].frequency, 1);
}

TEST(Parse, DefaultAppliesFirstWhereverItStands) {
  const Loaded l = load_ok(R"(robot r
body { module a powered { P5 -> P0 : module b powered } }
control {
  a amplitude 10
  default amplitude 5 frequency 2
})");
  EXPECT_EQ(l.robot.modules[0].amplitude, 10);
  EXPECT_EQ(l.robot.modules[0].frequency, 2);
  EXPECT_EQ(l.robot.modules[1].amplitude, 5);
}

TEST(Parse, UnsetControlFields) {
  const Loaded l = load_ok("robot r body { module a powered }");
  EXPECT_EQ(l.robot.modules[0].amplitude, 0);
  EXPECT_EQ(l.robot.modules[0].frequency, 1);
  EXPECT_EQ(l.robot.modules[0].phase, 0);
}

TEST(Parse, WildcardMatchesExactlyOneSegment) {
  const Loaded l = load_ok(R"(robot r
part inner { module knee powered }
part outer { module hip powered { P5 -> P0 : use inner as low } }
body {
  module knee powered {
    P5 -> P0 : use outer as leg
  }
}
control {
  *.hip amplitude 1
  *.*.knee amplitude 2
  knee amplitude 3
  leg.*.knee phase 4
})");
  EXPECT_EQ(l.paths, (std::vector<std::string>{"knee", "leg.hip", "leg.low.knee"}));
  EXPECT_EQ(l.robot.modules[0].amplitude, 3);
  EXPECT_EQ(l.robot.modules[1].amplitude, 1);
  EXPECT_EQ(l.robot.modules[2].amplitude, 2);
  EXPECT_EQ(l.robot.modules[2].phase, 4);
  EXPECT_EQ(l.robot.modules[0].phase, 0);
}

TEST(Parse, PartUsedSeveralTimesAndAsTheRoot) {
  const Loaded l = load_ok(R"(robot r
part pair { module a elastic angle 10 { P5 -> P0 : module b rigid } }
body { use pair as first }
)");
  EXPECT_EQ(l.paths, (std::vector<std::string>{"first.a", "first.b"}));
  EXPECT_EQ(l.robot.modules[0].kind, robot::Kind::elastic);
  EXPECT_EQ(l.robot.modules[0].angle, 10);
  const Loaded two = load_ok(R"(robot r
part pair { module a rigid { P5 -> P0 : module b rigid } }
body { module hub rigid { P1 -> P0 : use pair as x P2 -> P0 : use pair as y } }
)");
  EXPECT_EQ(two.robot.modules.size(), 5u);
  EXPECT_EQ(two.paths[3], "y.a");
  EXPECT_EQ(two.robot.modules[3].parent_face, 2);
  EXPECT_EQ(two.robot.modules[4].parent, 3);
}

TEST(Parse, PartsMayBeDeclaredInAnyOrder) {
  const Loaded l = load_ok(R"(robot r
part outer { use inner as i }
part inner { module m rigid }
body { module root rigid { P5 -> P0 : use outer as o } }
)");
  EXPECT_EQ(l.paths.back(), "o.i.m");
}

TEST(Parse, NumberForms) {
  const Loaded l = load_ok("robot r body{module a powered angle +1.5e1{P5->P0 orient 3:module b powered angle -0.25}}"
                           "control{a amplitude 2E1 frequency 0.5 phase -1e2}");
  EXPECT_EQ(l.robot.modules[0].angle, 15);
  EXPECT_EQ(l.robot.modules[1].angle, -0.25);
  EXPECT_EQ(l.robot.modules[1].orient, 3);
  EXPECT_EQ(l.robot.modules[0].amplitude, 20);
  EXPECT_EQ(l.robot.modules[0].frequency, 0.5);
  EXPECT_EQ(l.robot.modules[0].phase, -100);
}

TEST(Parse, SemanticErrorsNameLineAndColumn) {
  EXPECT_EQ(errors_of("robot r\nbody { use leg as x }\n"), "test.adam:2:12: error: unknown part 'leg'\n");
  EXPECT_EQ(errors_of("robot r\npart p { use p as again }\nbody { use p as x }\n"),
            "test.adam:2:14: error: part 'p' uses itself (p -> p)\n");
  EXPECT_EQ(errors_of("robot r\nbody { module a rigid {\n P5 -> P0 : module a rigid } }\n"),
            "test.adam:3:20: error: duplicate name 'a' in the body (first on line 2)\n");
  EXPECT_EQ(errors_of("robot r\nbody { module a rigid {\n P5 -> P0 : module b rigid\n P5 -> P0 : module c rigid } }\n"),
            "test.adam:4:2: error: face P5 of module 'a' is used twice, by 'b' and 'c'\n");
}

TEST(Parse, IndirectSelfUseShowsTheChain) {
  const std::string e = errors_of("robot r\npart a { use b as x }\npart b { use a as y }\nbody { use a as z }\n");
  EXPECT_NE(e.find("test.adam:3:14: error: part 'a' uses itself (a -> b -> a)"), std::string::npos) << e;
}

TEST(Parse, SameNameInDifferentBlocksIsFine) {
  const Loaded l = load_ok(R"(robot r
part leg { module hip powered }
body { module hip rigid { P1 -> P0 : use leg as hip2 } }
)");
  EXPECT_EQ(l.paths, (std::vector<std::string>{"hip", "hip2.hip"}));
}

TEST(Parse, IntersectionIsReportedAtTheBodyLine) {
  const std::string e = errors_of(R"(robot r
body {
  module a powered angle 90 {
    P4 -> P3 : module b rigid
  }
}
)");
  EXPECT_EQ(e, "test.adam:4:23: error: modules 'a' and 'b' intersect\n");
}

TEST(Parse, SelectorErrors) {
  const char* body = "robot r\nbody { module a rigid { P5 -> P0 : module b powered } }\n";
  EXPECT_EQ(errors_of(std::string(body) + "control { a amplitude 1 }\n"),
            "test.adam:3:11: error: module 'a' is rigid, not powered: only powered modules take control settings\n");
  EXPECT_EQ(errors_of(std::string(body) + "control { c amplitude 1 }\n"),
            "test.adam:3:11: error: no module 'c' in robot 'r'\n");
  EXPECT_EQ(errors_of(std::string(body) + "control { *.b amplitude 1 }\n"),
            "test.adam:3:11: error: selector '*.b' matches no powered module\n");
}

TEST(Parse, SelectorMatching) {
  EXPECT_TRUE(selector_matches({"a", "*"}, "a.b"));
  EXPECT_TRUE(selector_matches({"*"}, "a"));
  EXPECT_FALSE(selector_matches({"*"}, "a.b"));
  EXPECT_FALSE(selector_matches({"a", "b", "c"}, "a.b"));
  EXPECT_FALSE(selector_matches({"a"}, "ab"));
}

TEST(Parse, ModuleLimit) {
  auto r = load("robot r body { module a rigid { P5 -> P0 : module b rigid { P5 -> P0 : module c rigid } } }", "t.adam",
                {}, robot::Limits{2});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(core::format_all(r.diagnostics()), "t.adam:1:9: error: the robot has more than 2 modules\n");
}

}  // namespace
}  // namespace adam::script
