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

// a chain of `depth` modules, each attached to the one before it on its own line
std::string chain(int depth) {
  std::string text = "robot deep\nbody {\n";
  for (int i = 1; i < depth; ++i) text += "module m" + std::to_string(i) + " rigid { P5 -> P0 :\n";
  text += "module m" + std::to_string(depth) + " rigid\n";
  for (int i = 1; i < depth; ++i) text += "}";
  return text + "\n}\n";
}

// part p1 uses p2, ... p<depth>, which holds one module
std::string part_chain(int depth) {
  std::string text = "robot deep\n";
  for (int i = 1; i < depth; ++i)
    text += "part p" + std::to_string(i) + " { use p" + std::to_string(i + 1) + " as x }\n";
  return text + "part p" + std::to_string(depth) + " { module a rigid }\nbody { use p1 as top }\n";
}

TEST(Limits, ModulesNestAThousandDeep) {
  const Loaded l = load_ok(chain(kMaxNesting));
  ASSERT_EQ(l.robot.modules.size(), 1000u);
  EXPECT_EQ(l.robot.modules.back().parent, 998);
  // and the canonical form reads back: a robot of the largest size prints and loads
  const auto text = format(chain(kMaxNesting), "deep.adam");
  ASSERT_TRUE(text.ok());
  const auto again = load(*text, "again.adam");
  ASSERT_TRUE(again.ok()) << core::format_all(again.diagnostics());
  EXPECT_TRUE(robot::identical(again->robot, l.robot));
}

TEST(Limits, DeeperNestingIsOneErrorNotACrash) {
  EXPECT_EQ(errors_of(chain(kMaxNesting + 1)),
            "test.adam:1003:1: error: nested 1001 levels deep, more than the limit of 1000\n");
  // a body nested 20,000 deep once overflowed the stack
  EXPECT_EQ(errors_of(chain(20000)), "test.adam:1003:1: error: nested 1001 levels deep, more than the limit of 1000\n");
  // parts' blocks have the same limit
  std::string part = "robot r\npart deep {\n";
  for (int i = 0; i < 2000; ++i) part += "module m" + std::to_string(i) + " rigid { P5 -> P0 :\n";
  EXPECT_EQ(errors_of(part), "test.adam:1003:1: error: nested 1001 levels deep, more than the limit of 1000\n");
}

TEST(Limits, PartsNestAThousandDeep) {
  const Loaded l = load_ok(part_chain(kMaxNesting));
  ASSERT_EQ(l.paths.size(), 1u);
  std::string path = "top.";
  for (int i = 1; i < kMaxNesting; ++i) path += "x.";
  EXPECT_EQ(l.paths[0], path + "a");
}

TEST(Limits, DeeperPartsAreOneErrorNotACrash) {
  EXPECT_EQ(errors_of(part_chain(kMaxNesting + 1)),
            "test.adam:2:15: error: parts nested 1001 deep through this use of part 'p2', more than the limit of "
            "1000\n");
  // 30,000 parts deep once overflowed the stack; the chain is followed without recursion
  EXPECT_EQ(errors_of(part_chain(30000)),
            "test.adam:29001:19: error: parts nested 1001 deep through this use of part 'p29001', more than the "
            "limit of 1000\n");
  // the depth counts the longest chain, wherever the search through the parts starts
  std::string reversed = "robot deep\npart p1001 { module a rigid }\n";
  for (int i = 1000; i >= 1; --i)
    reversed += "part p" + std::to_string(i) + " { use p" + std::to_string(i + 1) + " as x }\n";
  reversed += "body { use p1 as top }\n";
  EXPECT_EQ(errors_of(reversed),
            "test.adam:1002:15: error: parts nested 1001 deep through this use of part 'p2', more than the limit of "
            "1000\n");
}

TEST(Limits, NumbersAtTheEndsOfTheirRangesAreAccepted) {
  const Loaded l = load_ok(
      "robot r body { module a powered angle -90 { P5 -> P0 : module b powered angle 90 } }\n"
      "control { a amplitude 180 frequency 10 phase -3600  b amplitude 0 frequency 0 phase 3600 }");
  const auto& m = l.robot.modules;
  EXPECT_EQ(m[0].amplitude, kMaxAmplitude);
  EXPECT_EQ(m[0].frequency, kMaxFrequency);
  EXPECT_EQ(m[0].phase, -kMaxPhase);
  EXPECT_EQ(m[1].amplitude, 0);
  EXPECT_EQ(m[1].frequency, 0);
  EXPECT_EQ(m[1].phase, kMaxPhase);
}

TEST(Limits, NumbersOutsideTheirRangesNameValueAndRange) {
  const char* body = "robot r\nbody { module a powered }\n";
  EXPECT_EQ(errors_of(std::string(body) + "control { default frequency 5e307 amplitude 10 }\n"),
            "test.adam:3:29: error: frequency 5e307 outside [0, 10]\n");
  EXPECT_EQ(errors_of(std::string(body) + "control { a amplitude 180.001 frequency 10.5 phase -3601 }\n"),
            "test.adam:3:23: error: amplitude 180.001 outside [0, 180]\n"
            "test.adam:3:41: error: frequency 10.5 outside [0, 10]\n"
            "test.adam:3:52: error: phase -3601 outside [-3600, 3600]\n");
}

TEST(Limits, ABuilderReportsAtMostTwentyErrors) {
  std::string text = "robot r\nbody { module a rigid {\n";
  for (int i = 0; i < 30; ++i) text += "  P" + std::to_string(i % 10) + " -> P0 : use missing as u" + std::to_string(i) + "\n";
  text += "} }\n";
  const auto r = load(text, "test.adam");
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(r.diagnostics().size(), 21u);
  EXPECT_EQ(r.diagnostics()[19].format(), "test.adam:22:18: error: unknown part 'missing'");
  EXPECT_EQ(r.diagnostics()[20].format(), "test.adam:23:18: error: too many errors (20), stopping");
}

TEST(Text, AByteOrderMarkMayOpenTheFile) {
  const Loaded l = load_ok("\xEF\xBB\xBFrobot r body { module a rigid }");
  EXPECT_EQ(l.robot.name, "r");
  EXPECT_EQ(errors_of("\xEF\xBB\xBFrobot r body { module a rigid; }"),
            "test.adam:1:30: error: unexpected character ';'\n");
}

TEST(Text, ColumnsCountCharacters) {
  // 'é' and '°' are two bytes each but one column
  EXPECT_EQ(errors_of("robot r body { module é rigid angle 91 }"),
            "test.adam:1:23: error: invalid name 'é': names are ASCII letters, digits and '_', not 'é' (U+00E9)\n"
            "test.adam:1:37: error: angle 91 outside [-90, 90]\n");
  EXPECT_EQ(errors_of("robot r body { module a rigid °°° angle 91 }"),
            "test.adam:1:31: error: unexpected character '°' (U+00B0)\n"
            "test.adam:1:32: error: unexpected character '°' (U+00B0)\n"
            "test.adam:1:33: error: unexpected character '°' (U+00B0)\n"
            "test.adam:1:41: error: angle 91 outside [-90, 90]\n");
}

TEST(Text, ANonAsciiNameIsOneError) {
  EXPECT_EQ(errors_of("robot größe\nbody { module a rigid }\n"),
            "test.adam:1:7: error: invalid name 'größe': names are ASCII letters, digits and '_', not 'ö' (U+00F6)\n");
  EXPECT_EQ(errors_of("robot r\nbody { module 脚 powered }\n"),
            "test.adam:2:15: error: invalid name '脚': names are ASCII letters, digits and '_', not '脚' (U+811A)\n");
  // a symbol is not a letter: it stands alone
  EXPECT_EQ(errors_of("robot r\nbody { module a rigid { P5 → P0 : module b rigid } }\n"),
            "test.adam:2:28: error: unexpected character '→' (U+2192)\n"
            "test.adam:2:30: error: expected '->', found face P0\n");
}

TEST(Text, BytesThatWouldChangeTheTerminalAreEscaped) {
  const std::string e = errors_of("robot r\nbody { module a rigid \x1b[2J\x07 \xC2\x9B \xE2\x80\xAE }\n");
  EXPECT_EQ(e,
            "test.adam:2:23: error: unexpected character '\\x1b'\n"
            "test.adam:2:24: error: unexpected character '['\n"
            "test.adam:2:25: error: malformed number '2J'\n"
            "test.adam:2:27: error: unexpected character '\\x07'\n"
            "test.adam:2:29: error: unexpected character U+009B\n"
            "test.adam:2:31: error: unexpected character U+202E\n");
  for (char c : e) EXPECT_TRUE(c == '\n' || (c >= 0x20 && c < 0x7F)) << static_cast<int>(c);
}

TEST(Text, RandomBytesGiveAtMostTwentyErrors) {
  std::string bytes;
  std::uint32_t x = 12345;
  for (int i = 0; i < 4096; ++i) {
    x = x * 1664525u + 1013904223u;
    bytes += static_cast<char>(x >> 24);
  }
  const auto r = load(bytes, "test.adam");
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(r.diagnostics().size(), 21u);
  EXPECT_EQ(r.diagnostics().back().message, "too many errors (20), stopping");
  for (const auto& d : r.diagnostics())
    for (char c : d.message) EXPECT_TRUE(c >= 0x20 && c < 0x7F) << d.message;
}

}  // namespace
}  // namespace adam::script
