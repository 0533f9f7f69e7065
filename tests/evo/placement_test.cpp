#include "evo/detail/placement.h"

#include <gtest/gtest.h>

#include "evo/detail/crossover.h"
#include "evo/detail/mutation.h"
#include "evo/random_robot.h"
#include "evo_test_util.h"

namespace adam::evo {
namespace {

using testing::valid_under;

robot::Module bent_child(int parent) {
  robot::Module m;
  m.kind = robot::Kind::powered;
  m.angle = 90;
  m.parent = parent;
  m.parent_face = 5;
  return m;
}

TEST(Placement, ALimbIntersectsOnlyWhatIsOutsideIt) {
  // five modules bent 90 degrees each: the fifth runs into the first
  robot::Robot r;
  r.modules = {bent_child(-1)};
  r.modules[0].parent_face = 0;
  for (int i = 1; i < 4; ++i) r.modules.push_back(bent_child(i - 1));
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(limb_intersects(r, i, robot::Geometry{})) << i;
  r.modules.push_back(bent_child(3));
  EXPECT_TRUE(limb_intersects(r, 4, robot::Geometry{}));
  EXPECT_TRUE(limb_intersects(r, 1, robot::Geometry{}));
  EXPECT_FALSE(limb_intersects(r, 0, robot::Geometry{}));  // the whole robot: nothing outside
}

// robots of 8 to 12 modules and no module limit, where placement matters most
std::vector<robot::Robot> crowded(Config& c, int n) {
  c.max_modules = 200;
  c.min_random_modules = 8;
  c.max_random_modules = 12;
  core::Rng rng(31);
  std::vector<robot::Robot> out;
  for (int i = 0; i < n; ++i) out.push_back(random_robot(rng, c));
  return out;
}

TEST(Placement, GraftsAndGrowthsFindAPlaceThatFits) {
  Config c;
  const auto robots = crowded(c, 300);
  Config grow = c;
  MutationConfig& m = grow.mutation;  // growth alone
  m.number_rate = m.parent_face_rate = m.child_face_rate = m.orient_rate = m.kind_rate = m.delete_rate = 0;
  m.grow_rate = 1;
  core::Rng rng(32);
  int bad_grafts = 0, bad_growths = 0;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    bad_grafts += !valid_under(crossover(robots[i], robots[(i * 7 + 3) % robots.size()], rng, c.geometry).child, c);
    robot::Robot r = robots[i];
    mutate(r, rng, grow);
    bad_growths += !valid_under(r, c);
  }
  // one draw each, without looking for a place, gives about a third and two thirds invalid
  EXPECT_LT(bad_grafts, 15);
  EXPECT_LT(bad_growths, 15);
}

TEST(Placement, AttachmentChangesFindAPlaceThatFits) {
  Config c;
  const auto robots = crowded(c, 300);
  Config faces = c;
  faces.mutation = {.number_rate = 0,
                    .parent_face_rate = 0.1,
                    .child_face_rate = 0.1,
                    .orient_rate = 0.1,
                    .kind_rate = 0,
                    .delete_rate = 0,
                    .grow_rate = 0};
  core::Rng rng(33);
  int bad = 0, changed = 0;
  for (auto r : robots) {
    changed += mutate(r, rng, faces).total() > 0;
    bad += !valid_under(r, c);
  }
  EXPECT_GT(changed, 200);
  EXPECT_LT(bad, 60);  // about two thirds without looking for a place
}

}  // namespace
}  // namespace adam::evo
