#include "evo/detail/crossover.h"

#include <gtest/gtest.h>

#include <set>

#include "evo/random_robot.h"
#include "evo_test_util.h"

namespace adam::evo {
namespace {

robot::Module detached(robot::Module m) {
  m.parent = -1;
  m.parent_face = m.child_face = m.orient = 0;
  return m;
}

// modules equal except the root's attachment fields
bool same_subtree(const robot::Robot& a, const robot::Robot& b) {
  if (a.modules.size() != b.modules.size()) return false;
  for (std::size_t i = 0; i < a.modules.size(); ++i) {
    const bool same = i == 0 ? detached(a.modules[i]) == detached(b.modules[i]) : a.modules[i] == b.modules[i];
    if (!same) return false;
  }
  return true;
}

TEST(Crossover, TheChildIsTheMotherWithOneLimbFromTheFather) {
  const Config c;
  core::Rng rng(21);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const robot::Robot mother = random_robot(rng, c);
    const robot::Robot father = random_robot(rng, c);
    const Crossover x = crossover(mother, father, rng, robot::Geometry{});
    const int j = x.mother_module;
    ASSERT_GE(j, 1);
    ASSERT_LT(j, static_cast<int>(mother.modules.size()));
    const int mother_end = robot::subtree_end(mother, j);
    const int piece_end = robot::subtree_end(x.child, j);

    // before the limb: the mother's modules unchanged
    for (int i = 0; i < j; ++i)
      EXPECT_EQ(x.child.modules[static_cast<std::size_t>(i)], mother.modules[static_cast<std::size_t>(i)]);
    // the limb: the father's subtree, hung where the mother's limb was
    EXPECT_TRUE(same_subtree(robot::extract_subtree(x.child, j), robot::extract_subtree(father, x.father_module)));
    const auto& top = x.child.modules[static_cast<std::size_t>(j)];
    const auto& limb = mother.modules[static_cast<std::size_t>(j)];
    EXPECT_EQ(top.parent, limb.parent);
    EXPECT_EQ(top.parent_face, limb.parent_face);
    EXPECT_EQ(top.orient, limb.orient);
    // after the limb: the rest of the mother
    const robot::Robot rest_child{"", {x.child.modules.begin() + piece_end, x.child.modules.end()}};
    const robot::Robot rest_mother{"", {mother.modules.begin() + mother_end, mother.modules.end()}};
    ASSERT_EQ(rest_child.modules.size(), rest_mother.modules.size());
    for (std::size_t i = 0; i < rest_child.modules.size(); ++i) {
      robot::Module m = rest_mother.modules[i];
      if (m.parent >= mother_end) m.parent += piece_end - mother_end;
      EXPECT_EQ(rest_child.modules[i], m);
    }
    EXPECT_EQ(x.child.modules.size(), mother.modules.size() - static_cast<std::size_t>(mother_end - j) +
                                          static_cast<std::size_t>(piece_end - j));
    // a sound tree, no face used twice
    for (const auto& p : robot::validate(x.child, c.geometry, robot::Limits{}))
      EXPECT_EQ(p.check, robot::Check::intersection) << p.message;
    ++checked;
  }
  EXPECT_EQ(checked, 300);
}

TEST(Crossover, EveryFatherModuleCanBeTheDonor) {
  const Config c;
  core::Rng rng(22);
  const robot::Robot mother = random_robot(rng, c);
  robot::Robot father = random_robot(rng, c);
  std::set<int> donors;
  for (int trial = 0; trial < 500; ++trial) donors.insert(crossover(mother, father, rng, robot::Geometry{}).father_module);
  EXPECT_EQ(donors.size(), father.modules.size());
}

TEST(Crossover, ASingleModuleMotherGivesTheFathersSubtree) {
  robot::Robot mother;
  mother.name = "mother";
  mother.modules.resize(1);
  core::Rng rng(23);
  const robot::Robot father = random_robot(rng, Config{});
  for (int trial = 0; trial < 20; ++trial) {
    const Crossover x = crossover(mother, father, rng, robot::Geometry{});
    EXPECT_EQ(x.mother_module, 0);
    EXPECT_TRUE(same_subtree(x.child, robot::extract_subtree(father, x.father_module)));
    EXPECT_EQ(x.child.modules[0].parent, -1);
    EXPECT_EQ(x.child.name, "mother");
  }
}

}  // namespace
}  // namespace adam::evo
