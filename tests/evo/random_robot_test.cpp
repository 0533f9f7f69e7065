#include "evo/random_robot.h"

#include <gtest/gtest.h>

#include <set>

#include "evo/detail/streams.h"
#include "evo_test_util.h"

namespace adam::evo {
namespace {

using testing::expect_genes_in_range;
using testing::frequencies;
using testing::valid_under;

TEST(RandomRobot, ValidAndWithinTheSizeRange) {
  const Config c;
  int sizes[9] = {};
  for (int i = 0; i < 400; ++i) {
    core::Rng rng = stream(7, 0, i, Purpose::initial_robot);
    const robot::Robot r = random_robot(rng, c);
    ASSERT_TRUE(valid_under(r, c)) << "robot " << i;
    ASSERT_GE(r.modules.size(), 2u);
    ASSERT_LE(r.modules.size(), 8u);
    ++sizes[r.modules.size()];
  }
  for (int n = 2; n <= 8; ++n) EXPECT_GT(sizes[n], 20) << n << " modules";
}

TEST(RandomRobot, KindsFacesAndValuesVary) {
  const Config c;
  std::set<int> kinds, parent_faces, child_faces, orients;
  for (int i = 0; i < 100; ++i) {
    core::Rng rng = stream(8, 0, i, Purpose::initial_robot);
    for (const auto& m : random_robot(rng, c).modules) {
      kinds.insert(static_cast<int>(m.kind));
      if (m.parent >= 0) {
        parent_faces.insert(m.parent_face);
        child_faces.insert(m.child_face);
        orients.insert(m.orient);
      }
      expect_genes_in_range(m, c);
    }
  }
  EXPECT_EQ(kinds.size(), 3u);
  EXPECT_EQ(parent_faces.size(), 10u);
  EXPECT_EQ(child_faces.size(), 10u);
  EXPECT_EQ(orients.size(), 4u);
}

TEST(RandomRobot, OneFrequencyPerRobotOrOnePerModule) {
  Config one;
  one.genes.one_frequency = 1;
  Config each;
  each.genes.one_frequency = 0;  // a frequency per module
  int several = 0;
  std::set<double> robots;
  for (int i = 0; i < 200; ++i) {
    core::Rng a = stream(9, 0, i, Purpose::initial_robot);
    core::Rng b = stream(9, 0, i, Purpose::initial_robot);
    const robot::Robot shared = random_robot(a, one), own = random_robot(b, each);
    const std::set<double> f = frequencies(shared);
    EXPECT_LE(f.size(), 1u);
    if (!f.empty()) robots.insert(*f.begin());
    several += frequencies(own).size() > 1;
    // the same draws: only the frequencies differ
    ASSERT_EQ(shared.modules.size(), own.modules.size());
    if (first_frequency(own)) {
      EXPECT_EQ(first_frequency(shared), first_frequency(own));
    }
  }
  EXPECT_GT(several, 50);          // per module, a robot's powered modules often differ
  EXPECT_GT(robots.size(), 100u);  // and the robot's one frequency is drawn anew for each
}

TEST(RandomRobot, SameStreamSameRobot) {
  const Config c;
  core::Rng a = stream(9, 0, 3, Purpose::initial_robot);
  core::Rng b = stream(9, 0, 3, Purpose::initial_robot);
  core::Rng other = stream(9, 0, 4, Purpose::initial_robot);
  const robot::Robot ra = random_robot(a, c);
  EXPECT_TRUE(robot::identical(ra, random_robot(b, c)));
  EXPECT_FALSE(robot::identical(ra, random_robot(other, c)));
}

TEST(RandomRobot, LargeRobotsCanBeGrown) {
  Config c;
  c.max_modules = 60;
  c.min_random_modules = 40;
  c.max_random_modules = 60;
  core::Rng rng(5);
  for (int i = 0; i < 5; ++i) {
    const robot::Robot r = random_robot(rng, c);
    EXPECT_TRUE(valid_under(r, c));
    EXPECT_GE(r.modules.size(), 40u);
  }
}

TEST(RandomRobot, GrowingAddsOneModuleOnAFreeFace) {
  robot::Robot r;
  r.modules.resize(1);
  core::Rng rng(11);
  for (int k = 0; k < 10; ++k) ASSERT_GE(grow_random_module(r, rng, GeneRanges{}), 0);
  EXPECT_EQ(r.modules.size(), 11u);
  // a sound tree with no face used twice (intersections are not this test's concern)
  for (const auto& p : robot::validate(r, robot::Geometry{}, robot::Limits{}))
    EXPECT_EQ(p.check, robot::Check::intersection) << p.message;
  robot::Robot full;
  full.modules.resize(1);
  for (int f = 0; f < robot::kFaceCount; ++f) {
    robot::Module m;
    m.parent_face = f;
    robot::add_child(full, 0, m);
  }
  // only the ten leaves have faces left
  for (int k = 0; k < 20; ++k) {
    robot::Robot grown = full;
    const int at = grow_random_module(grown, rng, GeneRanges{});
    ASSERT_GT(at, 0);
    EXPECT_NE(grown.modules[static_cast<std::size_t>(at)].parent, 0);
  }
}

}  // namespace
}  // namespace adam::evo
