#include "robot/assemble.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "robot/stats.h"
#include "robot/test_robots.h"

namespace adam::robot {
namespace {

using core::Vec3;
using testing::child;
using testing::root;

void expect_near(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  EXPECT_NEAR((a - b).norm(), 0.0, tol) << "got (" << a.transpose() << ") want (" << b.transpose() << ")";
}

double lowest_z(const Assembly& a, double edge) {
  double z = 1e9;
  for (const auto& c : a.cubes)
    for (const auto& p : cube_corners(c, edge)) z = std::min(z, p.z());
  return z;
}

TEST(Assemble, SingleModuleRestsOnTheGroundCentred) {
  Robot r;
  r.modules = {root()};
  const Geometry g;
  const Assembly a = assemble(r, g);
  ASSERT_EQ(a.cubes.size(), 2u);
  expect_near(a.cubes[0].position, Vec3(-g.edge / 2, 0, g.edge / 2));
  expect_near(a.cubes[1].position, Vec3(g.edge / 2, 0, g.edge / 2));
  expect_near(a.com, Vec3(0, 0, g.edge / 2));
}

TEST(Assemble, HandWorkedTower) {
  // a module standing on another's cube A (P3 -> P4), then a chain off the top one
  Robot r;
  r.modules = {root(), child(0, 3, 4), child(1, 5, 0)};
  const Geometry g{0.1, 0.2};
  const Assembly local = assemble_local(r, g);
  expect_near(local.modules[1].position, Vec3(0, 0, 0.1));
  expect_near(local.modules[2].position, Vec3(0.2, 0, 0.1));
  expect_near(local.cubes[5].position, Vec3(0.25, 0, 0.1));
  // centre of mass of six equal cubes: x = (-0.05 + 0.05 - 0.05 + 0.05 + 0.15 + 0.25) / 6
  expect_near(local.com, Vec3(0.4 / 6, 0, 0.2 / 6 * 2));
  const Assembly placed = assemble(r, g);
  EXPECT_NEAR(lowest_z(placed, g.edge), 0.0, 1e-15);
  EXPECT_NEAR(placed.com.x(), 0.0, 1e-15);
  EXPECT_NEAR(placed.com.y(), 0.0, 1e-15);
  // placing only translates
  expect_near(placed.cubes[5].position - placed.cubes[0].position, local.cubes[5].position - local.cubes[0].position);
}

TEST(Assemble, BentModuleStandsOnItsLowestCorner) {
  Robot r;
  r.modules = {root(Kind::powered, 45)};
  const Geometry g;
  const Assembly a = assemble(r, g);
  EXPECT_NEAR(lowest_z(a, g.edge), 0.0, 1e-15);
  // B turned down by 45 degrees reaches below A
  EXPECT_LT(a.cubes[1].position.z(), a.cubes[0].position.z());
}

TEST(Stats, CountsMassAndBox) {
  Robot r;
  r.modules = {root(Kind::rigid), child(0, 5, 0, 0, Kind::powered), child(1, 5, 0, 0, Kind::elastic)};
  const Geometry g;
  const Stats s = compute_stats(r, assemble(r, g), g);
  EXPECT_EQ(s.modules, 3);
  EXPECT_EQ(s.modules_by_kind[0], 1);
  EXPECT_EQ(s.modules_by_kind[1], 1);
  EXPECT_EQ(s.modules_by_kind[2], 1);
  EXPECT_DOUBLE_EQ(s.mass, 6 * 0.15);
  expect_near(s.size(), Vec3(6 * g.edge, g.edge, g.edge));
  EXPECT_NEAR(s.box_min.z(), 0.0, 1e-15);
}

TEST(Tree, SubtreesAndChildren) {
  Robot r;
  r.modules = {root(), child(0, 5, 0), child(1, 5, 0), child(0, 1, 0), child(3, 5, 0), child(0, 2, 0)};
  EXPECT_EQ(subtree_end(r, 0), 6);
  EXPECT_EQ(subtree_end(r, 1), 3);
  EXPECT_EQ(subtree_end(r, 3), 5);
  EXPECT_EQ(subtree_end(r, 5), 6);
  EXPECT_EQ(children_of(r, 0), (std::vector<int>{1, 3, 5}));
  EXPECT_EQ(children_of(r, 1), (std::vector<int>{2}));
  EXPECT_TRUE(children_of(r, 2).empty());
}

}  // namespace
}  // namespace adam::robot
