// Gaits in MuJoCo as exported: the same distance as in Adam, on a floor as hard as Adam's.

#include <gtest/gtest.h>

#include "interop/formats.h"
#include "mujoco_gait.h"
#include "mujoco_model.h"
#include "sim/episode.h"
#include "test_robots.h"

namespace adam::interop {
namespace {

using testing::MujocoGait;
using testing::MujocoModel;

struct Both {
  double adam = 0.0;  ///< m
  MujocoGait mujoco;
};

// MuJoCo at its default floor (contact time constant 0.02 s) and Adam's own step
void soften(mjModel* m, double dt) {
  m->opt.timestep = dt;
  for (int g = 0; g < m->ngeom; ++g) m->geom_solref[mjNREF * g] = 0.02;
}

Both run_both(const testing::TestRobot& t, bool soft_floor = false) {
  const sim::Settings s;
  const auto xml = export_robot(Format::mjcf, t.robot, t.paths, s);
  EXPECT_TRUE(xml) << t.label;
  if (!xml) return {};
  MujocoModel mj(*xml);
  EXPECT_TRUE(mj.ok()) << mj.error();
  if (!mj.ok()) return {};
  if (soft_floor) soften(mj.model(), s.dt);
  Both b{sim::simulate(t.robot, s).distance, testing::run_mujoco_gait(mj.model())};
  EXPECT_TRUE(b.mujoco.warnings.empty()) << t.label << ": " << b.mujoco.warnings.front();
  return b;
}

testing::TestRobot pusher() {
  const auto path = testing::source_path("tests/data/evolved_pusher.adam");
  auto loaded = script::load(testing::read_file(path), path.string(), {});
  EXPECT_TRUE(loaded) << core::format_all(loaded.diagnostics());
  return {"evolved_pusher.adam", loaded ? loaded->robot : robot::Robot{}, loaded ? loaded->paths : std::vector<std::string>{}};
}

TEST(MujocoGait, EveryExampleGoesAsFarInMujocoWithinAFifthOnAFloorAsHardAsAdams) {
  const auto robots = testing::example_robots();
  ASSERT_EQ(robots.size(), 5u);
  for (const auto& t : robots) {
    const Both b = run_both(t);
    EXPECT_GT(b.adam, 0.5) << t.label;
    EXPECT_NEAR(b.mujoco.distance / b.adam, 1.0, 0.2) << t.label << ": Adam " << b.adam << " m";
    EXPECT_LT(b.mujoco.sink, 0.002) << t.label;
  }
}

// It pushes off on a few contacts at the torque limit: on MuJoCo's default floor at Adam's
// step, where a cube sinks by millimetres into the ground, it covered a sixth of its
// distance; on the exported floor, nine tenths (docs/export.md has the study)
TEST(MujocoGait, AnEvolvedGaitOnFewContactsNeedsTheHardFloorOfTheExport) {
  const testing::TestRobot t = pusher();
  const Both hard = run_both(t);
  EXPECT_GT(hard.adam, 2.0);
  EXPECT_NEAR(hard.mujoco.distance / hard.adam, 1.0, 0.2) << "Adam " << hard.adam << " m";
  EXPECT_LT(hard.mujoco.sink, 0.002);
  const Both soft = run_both(t, true);
  EXPECT_LT(soft.mujoco.distance / soft.adam, 0.5);
  EXPECT_GT(soft.mujoco.sink, 0.004);
}

}  // namespace
}  // namespace adam::interop
