// Property: every robot prints to a script that reads back as exactly the same robot
// (bit for bit), and printing is a fixed point.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "core/rng.h"
#include "robot/validate.h"
#include "script/script_testing.h"

namespace adam::script {
namespace {

// a number drawn to exercise printing: full-precision values and edge cases
double draw(core::Rng& rng, double lo, double hi) {
  switch (rng.below(12)) {
    case 0: return lo;
    case 1: return hi;
    case 2: return lo <= 0 && 0 <= hi ? 0.0 : lo;
    case 3: return lo < 0 ? -0.0 : std::numeric_limits<double>::denorm_min();
    case 4: return std::round(rng.uniform(lo, hi));
    default: return rng.uniform(lo, hi);
  }
}

std::string random_name(core::Rng& rng) {
  static const char* kChars = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ_0123456789";
  std::string name(1, kChars[rng.below(53)]);
  const int extra = rng.between(0, 12);
  for (int i = 0; i < extra; ++i) name += kChars[rng.below(63)];
  return is_valid_name(name) ? name : "r" + name;
}

// a random valid robot: modules grown one by one on random free faces, each kept only
// if the robot stays valid
robot::Robot random_robot(core::Rng& rng, int target) {
  const robot::Geometry geometry;
  const robot::Limits limits;
  const auto random_module = [&] {
    robot::Module m;
    m.kind = static_cast<robot::Kind>(rng.below(3));
    m.angle = draw(rng, -90, 90);
    if (m.kind == robot::Kind::powered) {
      m.amplitude = draw(rng, 0, 90);
      m.frequency = draw(rng, 0, 5);
      m.phase = draw(rng, -720, 720);
    }
    return m;
  };
  robot::Robot r;
  r.name = random_name(rng);
  r.modules.push_back(random_module());
  for (int tries = 0; static_cast<int>(r.modules.size()) < target && tries < 40 * target; ++tries) {
    robot::Module m = random_module();
    const int parent = static_cast<int>(rng.below(r.modules.size()));
    m.parent_face = static_cast<int>(rng.below(10));
    m.child_face = static_cast<int>(rng.below(10));
    m.orient = static_cast<int>(rng.below(4));
    robot::Robot grown = r;
    robot::add_child(grown, parent, m);
    if (robot::validate(grown, geometry, limits).empty()) r = std::move(grown);
  }
  return r;
}

TEST(RoundTrip, ThousandRandomRobots) {
  core::Rng rng(2024);
  int modules = 0, biggest = 0;
  for (int i = 0; i < 1000; ++i) {
    const robot::Robot r = random_robot(rng, rng.between(1, 30));
    modules += static_cast<int>(r.modules.size());
    biggest = std::max(biggest, static_cast<int>(r.modules.size()));
    const std::string text = print_robot(r);
    auto back = load(text, "random.adam");
    ASSERT_TRUE(back.ok()) << core::format_all(back.diagnostics()) << text;
    ASSERT_TRUE(robot::identical(back->robot, r)) << "robot " << i << " changed:\n" << text;
    ASSERT_EQ(print(back->document), text) << "robot " << i << " is not a fixed point";
    ASSERT_EQ(print_robot(back->robot), text);
  }
  // the generator really makes big trees
  EXPECT_GE(biggest, 25);
  EXPECT_GE(modules, 8000);
}

}  // namespace
}  // namespace adam::script
