#include <gtest/gtest.h>

#include "robot/robot.h"
#include "robot/test_robots.h"

namespace adam::robot {
namespace {

using testing::child;
using testing::root;

// 0 ─┬─ 1 ─┬─ 2
//    │     └─ 3
//    └─ 4 ─── 5
Robot sample() {
  Robot r;
  r.name = "sample";
  r.modules = {root(Kind::powered, 10),          child(0, 5, 0, 1, Kind::rigid, 20),
               child(1, 5, 0, 0, Kind::elastic, 30), child(1, 1, 2, 3, Kind::rigid, 40),
               child(0, 1, 3, 2, Kind::powered, 50), child(4, 8, 4, 1, Kind::rigid, 60)};
  return r;
}

std::vector<int> parents(const Robot& r) {
  std::vector<int> out;
  for (const auto& m : r.modules) out.push_back(m.parent);
  return out;
}

std::vector<double> angles(const Robot& r) {
  std::vector<double> out;
  for (const auto& m : r.modules) out.push_back(m.angle);
  return out;
}

TEST(TreeEdit, FreeFacesLeaveOutTheParentAndTheChildren) {
  const Robot r = sample();
  EXPECT_EQ(free_faces(r, 0), (std::vector<int>{0, 2, 3, 4, 6, 7, 8, 9}));
  EXPECT_EQ(free_faces(r, 1), (std::vector<int>{2, 3, 4, 6, 7, 8, 9}));  // 0 holds the parent
  EXPECT_EQ(free_faces(r, 2).size(), 9u);
}

TEST(TreeEdit, ExtractSubtreeMakesARootedRobot) {
  const Robot part = extract_subtree(sample(), 1);
  EXPECT_EQ(part.name, "sample");
  EXPECT_EQ(parents(part), (std::vector<int>{-1, 0, 0}));
  EXPECT_EQ(angles(part), (std::vector<double>{20, 30, 40}));
  EXPECT_EQ(part.modules[0].parent_face, 0);
  EXPECT_EQ(part.modules[0].child_face, 0);
  EXPECT_EQ(part.modules[0].orient, 0);
  EXPECT_EQ(part.modules[2].parent_face, 1);  // inner attachments are kept
  EXPECT_EQ(extract_subtree(sample(), 0), sample());
}

TEST(TreeEdit, RemoveSubtreeKeepsPreorder) {
  Robot r = sample();
  remove_subtree(r, 1);
  EXPECT_EQ(parents(r), (std::vector<int>{-1, 0, 1}));
  EXPECT_EQ(angles(r), (std::vector<double>{10, 50, 60}));
  Robot leaf = sample();
  remove_subtree(leaf, 3);
  EXPECT_EQ(parents(leaf), (std::vector<int>{-1, 0, 1, 0, 3}));
  EXPECT_EQ(angles(leaf), (std::vector<double>{10, 20, 30, 50, 60}));
}

TEST(TreeEdit, ReplaceSubtreeKeepsSiblingOrderAndReindexes) {
  Robot r = sample();
  // a three-module chain put where module 2 (a leaf with a later sibling) was
  Robot piece;
  piece.modules = {root(Kind::rigid, 1), child(0, 5, 0, 0, Kind::rigid, 2), child(1, 5, 0, 0, Kind::rigid, 3)};
  piece.modules[0].parent_face = 7;
  piece.modules[0].child_face = 4;
  piece.modules[0].orient = 2;
  replace_subtree(r, 2, piece);
  EXPECT_EQ(parents(r), (std::vector<int>{-1, 0, 1, 2, 3, 1, 0, 6}));
  EXPECT_EQ(angles(r), (std::vector<double>{10, 20, 1, 2, 3, 40, 50, 60}));
  EXPECT_EQ(r.modules[2].parent_face, 7);
  EXPECT_EQ(r.modules[2].child_face, 4);
  EXPECT_EQ(r.modules[2].orient, 2);
  EXPECT_EQ(r.name, "sample");

  // a larger subtree replaced by a single module
  Robot shrink = sample();
  Robot one;
  one.modules = {root(Kind::elastic, 7)};
  replace_subtree(shrink, 1, one);
  EXPECT_EQ(parents(shrink), (std::vector<int>{-1, 0, 0, 2}));
  EXPECT_EQ(angles(shrink), (std::vector<double>{10, 7, 50, 60}));
}

TEST(TreeEdit, ReplacingTheRootGivesThePiece) {
  Robot r = sample();
  Robot piece = extract_subtree(sample(), 4);
  piece.name = "other";
  piece.modules[0].parent_face = 3;  // ignored for a root
  replace_subtree(r, 0, piece);
  EXPECT_EQ(parents(r), (std::vector<int>{-1, 0}));
  EXPECT_EQ(angles(r), (std::vector<double>{50, 60}));
  EXPECT_EQ(r.modules[0].parent_face, 0);
  EXPECT_EQ(r.name, "sample");
}

}  // namespace
}  // namespace adam::robot
