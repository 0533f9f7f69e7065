#include "robot/validate.h"

#include <gtest/gtest.h>

#include "core/rng.h"
#include "robot/intersect.h"
#include "robot/test_robots.h"

namespace adam::robot {
namespace {

using core::Vec3;
using testing::child;
using testing::root;

const Geometry kGeometry;
const Limits kLimits;

std::string all_messages(const std::vector<Problem>& problems) {
  std::string s;
  for (const auto& p : problems) s += p.message + "\n";
  return s;
}

TEST(Intersect, TouchingCubesDoNotOverlap) {
  const double L = 0.06;
  const core::Pose a;
  // face to face, edge to edge, corner to corner
  EXPECT_LE(cube_overlap(a, {core::Mat3::Identity(), Vec3(L, 0, 0)}, L), 1e-15);
  EXPECT_LE(cube_overlap(a, {core::Mat3::Identity(), Vec3(L, L, 0)}, L), 1e-15);
  EXPECT_LE(cube_overlap(a, {core::Mat3::Identity(), Vec3(L, L, L)}, L), 1e-15);
  // apart
  EXPECT_LT(cube_overlap(a, {core::Mat3::Identity(), Vec3(2 * L, 0, 0)}, L), 0);
}

TEST(Intersect, OverlapDepth) {
  const double L = 0.06;
  const core::Pose a;
  EXPECT_NEAR(cube_overlap(a, {core::Mat3::Identity(), Vec3(0.9 * L, 0, 0)}, L), 0.1 * L, 1e-15);
  // a cube turned 45 degrees about z, its edge pushed into a's face
  const core::Pose b{core::rotation_about(Vec3::UnitZ(), 45), Vec3(L / 2 + L / std::sqrt(2.0) - 0.01 * L, 0, 0)};
  EXPECT_NEAR(cube_overlap(a, b, L), 0.01 * L, 1e-12);
}

// any point of one cube inside the other, on a grid over each cube
bool sampled_overlap(const core::Pose& a, const core::Pose& b) {
  const int n = 16;
  for (const auto& [p, q] : {std::pair{a, b}, std::pair{b, a}})
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j)
        for (int k = 0; k <= n; ++k) {
          const Vec3 world = p.apply(Vec3(i, j, k) / n - Vec3::Constant(0.5));
          const Vec3 local = q.rotation.transpose() * (world - q.position);
          if (local.cwiseAbs().maxCoeff() < 0.5 - 1e-9) return true;
        }
  return false;
}

TEST(Intersect, AgreesWithSamplingOnRandomPoses) {
  core::Rng rng(17);
  int separated = 0, overlapping = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const auto random_rotation = [&] {
      const Vec3 axis = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
      return core::rotation_about(axis, rng.uniform(0, 360));
    };
    const core::Pose a{random_rotation(), Vec3::Zero()};
    const core::Pose b{random_rotation(), Vec3(rng.uniform(-1.3, 1.3), rng.uniform(-1.3, 1.3), rng.uniform(-1.3, 1.3))};
    const double d = cube_overlap(a, b, 1.0);
    if (d < 0) {
      ++separated;  // a separating axis is a proof: no point may be inside
      EXPECT_FALSE(sampled_overlap(a, b)) << "trial " << trial << " depth " << d;
    } else if (d > 0.1) {
      ++overlapping;
      EXPECT_TRUE(sampled_overlap(a, b)) << "trial " << trial << " depth " << d;
    }
  }
  EXPECT_GT(separated, 50);
  EXPECT_GT(overlapping, 50);
}

TEST(Validate, StraightChainAndSideBySideAreValid) {
  Robot chain;
  chain.modules = {root(), child(0, 5, 0), child(1, 5, 0)};
  EXPECT_TRUE(validate(chain, kGeometry, kLimits).empty());
  // modules side by side along y touch face to face over their whole length
  Robot side;
  side.modules = {root(), child(0, 1, 2), child(0, 2, 1)};
  EXPECT_EQ(all_messages(validate(side, kGeometry, kLimits)), "");
}

TEST(Validate, EdgeToEdgeTouchingIsValid) {
  // one module on top of the root (P3), one beside it (P1): their cubes share an edge
  Robot r;
  r.modules = {root(), child(0, 3, 4), child(0, 1, 2)};
  EXPECT_EQ(all_messages(validate(r, kGeometry, kLimits)), "");
}

TEST(Validate, OverlapNamesBothModules) {
  // the root bent 90 degrees puts cube B under cube A, where the child on P4 sits
  Robot r;
  r.modules = {root(Kind::powered, 90), child(0, 4, 3)};
  const auto problems = validate(r, kGeometry, kLimits, {"spine", "spine.leg"});
  ASSERT_EQ(problems.size(), 1u) << all_messages(problems);
  EXPECT_EQ(problems[0].check, Check::intersection);
  EXPECT_EQ(problems[0].message, "modules 'spine' and 'spine.leg' intersect");
  EXPECT_EQ(problems[0].module, 0);
  EXPECT_EQ(problems[0].other, 1);
}

TEST(Validate, ChainFoldedOntoItselfIntersects) {
  // four modules bent 90 degrees each close a square (touching); a fifth runs into the first
  Robot r;
  r.modules = {root(Kind::powered, 90)};
  for (int i = 1; i < 4; ++i) r.modules.push_back(child(i - 1, 5, 0, 0, Kind::powered, 90));
  EXPECT_TRUE(validate(r, kGeometry, kLimits).empty());
  r.modules.push_back(child(3, 5, 0, 0, Kind::powered, 90));
  const auto problems = validate(r, kGeometry, kLimits);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].message, "modules 'm0' and 'm4' intersect");
}

TEST(Validate, FaceUsedTwice) {
  Robot r;
  r.modules = {root(), child(0, 5, 0), child(0, 5, 0)};
  const auto problems = validate(r, kGeometry, kLimits);
  ASSERT_EQ(problems.size(), 1u) << all_messages(problems);
  EXPECT_EQ(problems[0].check, Check::face);
  EXPECT_EQ(problems[0].message, "face P5 of module 'm0' is used twice, by 'm1' and 'm2'");
}

TEST(Validate, ChildOnTheAttachingFace) {
  // m1 is attached by its P0, so P0 cannot also hold m2
  Robot r;
  r.modules = {root(), child(0, 5, 0), child(1, 0, 5)};
  const auto problems = validate(r, kGeometry, kLimits);
  ASSERT_EQ(problems.size(), 1u) << all_messages(problems);
  EXPECT_EQ(problems[0].check, Check::face);
  EXPECT_NE(problems[0].message.find("attaches 'm1' to its parent"), std::string::npos);
}

TEST(Validate, ValuesOutOfRange) {
  Robot r;
  r.modules = {root(Kind::powered, 91)};
  r.modules[0].amplitude = -1;
  r.modules[0].frequency = -2;
  const auto problems = validate(r, kGeometry, kLimits);
  const std::string msg = all_messages(problems);
  EXPECT_NE(msg.find("angle 91 outside [-90, 90]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("amplitude -1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("frequency -2"), std::string::npos) << msg;
}

TEST(Validate, StructureErrors) {
  Robot empty;
  EXPECT_EQ(validate(empty, kGeometry, kLimits).at(0).check, Check::structure);
  Robot bad_order;
  bad_order.modules = {root(), child(0, 5, 0), child(5, 5, 0)};
  EXPECT_EQ(validate(bad_order, kGeometry, kLimits).at(0).check, Check::structure);
  Robot bad_face;
  bad_face.modules = {root(), child(0, 10, 0, 4)};
  const auto problems = validate(bad_face, kGeometry, kLimits);
  EXPECT_EQ(problems.size(), 2u) << all_messages(problems);
}

TEST(Validate, ModuleLimit) {
  Robot r;
  r.modules = {root(), child(0, 5, 0), child(1, 5, 0)};
  const auto problems = validate(r, kGeometry, Limits{2});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].check, Check::size);
  EXPECT_TRUE(is_valid(r, kGeometry, Limits{3}));
}

TEST(Validate, TreesOfAnyDepthAreWalkedWithoutRecursion) {
  // a chain of 100,000 modules, deeper than a call per level could go
  Robot r;
  r.modules.push_back(root());
  const int n = 100000;
  for (int i = 1; i < n; ++i) r.modules.push_back(child(i - 1, 5, 0));
  EXPECT_TRUE(validate_structure(r).empty());
  EXPECT_EQ(subtree_end(r, 0), n);
  EXPECT_EQ(children_of(r, n - 2), std::vector<int>{n - 1});
  remove_subtree(r, 1);
  EXPECT_EQ(r.modules.size(), 1u);
}

}  // namespace
}  // namespace adam::robot
