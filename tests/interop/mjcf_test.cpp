// MuJoCo reads the MJCF export back: it loads without error or warning, and at the start
// pose its bodies, cubes, masses, inertias, hinges, actuators and oscillator data are
// Adam's.

#include "interop/mjcf.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "interop/servo.h"
#include "mujoco_model.h"
#include "test_robots.h"

namespace adam::interop {
namespace {

using core::Mat3;
using core::Vec3;
using testing::MujocoModel;
using testing::TestRobot;

constexpr double kTolerance = 1e-9;  // m, and relative for masses and inertias

Vec3 vec3(const mjtNum* v) { return {v[0], v[1], v[2]}; }
Mat3 mat3(const mjtNum* m) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[3 * i + j];
  return r;
}

// a body's inertia tensor about its centre in world axes, from MuJoCo's principal axes
Mat3 world_inertia(const MujocoModel& mj, int body) {
  const mjModel* m = mj.model();
  mjtNum frame[9];
  mju_quat2Mat(frame, m->body_iquat + 4 * body);
  const Mat3 r = mat3(mj.data()->xmat + 9 * body) * mat3(frame);
  const Vec3 d = vec3(m->body_inertia + 3 * body);
  return r * d.asDiagonal() * r.transpose();
}

BodyTree tree_of(const TestRobot& t, const sim::Settings& s) {
  auto tree = body_tree(t.robot, t.paths, s);
  EXPECT_TRUE(tree.ok()) << t.label << ": " << core::format_all(tree.diagnostics());
  return std::move(tree).value();
}

std::vector<double> numeric(const MujocoModel& mj, const std::string& name) {
  const int id = mj.id(mjOBJ_NUMERIC, name);
  if (id < 0) return {};
  const mjModel* m = mj.model();
  const mjtNum* d = m->numeric_data + m->numeric_adr[id];
  return {d, d + m->numeric_size[id]};
}

// everything the export promises, checked in MuJoCo at the start pose
void expect_mujoco_agrees(const TestRobot& t, const sim::Settings& s) {
  SCOPED_TRACE(t.label);
  const BodyTree tree = tree_of(t, s);
  const MujocoModel mj(write_mjcf(tree));
  ASSERT_TRUE(mj.ok()) << mj.error();
  const mjModel* m = mj.model();
  mjData* d = mj.data();
  mj_forward(m, d);
  EXPECT_TRUE(mj.warnings().empty()) << mj.warnings().front();

  // one MuJoCo body per rigid body besides the world, one geom per cube and the ground
  ASSERT_EQ(m->nbody, static_cast<int>(tree.rigid.bodies.size()) + 1);
  ASSERT_EQ(m->ngeom, static_cast<int>(tree.assembly.cubes.size()) + 1);
  for (std::size_t c = 0; c < tree.assembly.cubes.size(); ++c) {
    const int g = mj.id(mjOBJ_GEOM, tree.cube_names[c]);
    ASSERT_GE(g, 0) << tree.cube_names[c];
    const core::Pose& cube = tree.assembly.cubes[c];
    EXPECT_LE((vec3(d->geom_xpos + 3 * g) - cube.position).norm(), kTolerance) << tree.cube_names[c];
    EXPECT_LE((mat3(d->geom_xmat + 9 * g) - cube.rotation).cwiseAbs().maxCoeff(), kTolerance) << tree.cube_names[c];
  }

  // masses and inertias of each body, and in all
  const double total = tree.rigid.total_mass;
  EXPECT_NEAR(mj_getTotalmass(m), total, kTolerance * total);
  for (const TreeBody& b : tree.order) {
    const sim::RigidBody& body = tree.rigid.bodies[static_cast<std::size_t>(b.body)];
    const int id = mj.id(mjOBJ_BODY, b.name);
    ASSERT_GE(id, 1) << b.name;
    EXPECT_NEAR(m->body_mass[id], body.mass, kTolerance * body.mass) << b.name;
    EXPECT_LE((vec3(d->xipos + 3 * id) - body.centre).norm(), kTolerance) << b.name;
    EXPECT_LE(testing::relative_error(world_inertia(mj, id), body.inertia), kTolerance) << b.name;
    for (int c : body.cubes)
      EXPECT_EQ(m->geom_bodyid[mj.id(mjOBJ_GEOM, tree.cube_names[static_cast<std::size_t>(c)])], id) << b.name;
    if (b.parent < 0) {
      EXPECT_EQ(m->body_parentid[id], 0);
      continue;
    }
    EXPECT_EQ(m->body_parentid[id], mj.id(mjOBJ_BODY, tree.order[static_cast<std::size_t>(b.parent)].name));
  }

  // the hinges: where, about what, at which angle, how far, how driven
  const ServoActuator servo = servo_actuator(s);
  int powered = 0;
  for (std::size_t j = 0; j < tree.rigid.hinges.size(); ++j) {
    const sim::RigidHinge& h = tree.rigid.hinges[j];
    const sim::HingeControl& c = tree.controls[j];
    const std::string& path = tree.paths[static_cast<std::size_t>(h.module)];
    const int jid = mj.id(mjOBJ_JOINT, path);
    ASSERT_GE(jid, 0) << path;
    EXPECT_EQ(m->jnt_type[jid], mjJNT_HINGE);
    EXPECT_LE((vec3(d->xanchor + 3 * jid) - h.anchor).norm(), kTolerance) << path;
    // the body the joint moves turns about xaxis; for the body holding B that is the hinge's axis
    const int cube_b = mj.id(mjOBJ_GEOM, tree.cube_names[static_cast<std::size_t>(2 * h.module + 1)]);
    const bool moves_b = m->geom_bodyid[cube_b] == m->jnt_bodyid[jid];
    EXPECT_LE((vec3(d->xaxis + 3 * jid) - (moves_b ? h.axis : Vec3(-h.axis))).norm(), kTolerance) << path;
    EXPECT_DOUBLE_EQ(d->qpos[m->jnt_qposadr[jid]], c.rest) << path;
    EXPECT_TRUE(m->jnt_limited[jid]);
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * jid], -core::kPi / 2);
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * jid + 1], core::kPi / 2);
    const int dof = m->jnt_dofadr[jid];
    if (c.kind == robot::Kind::elastic) {
      EXPECT_EQ(m->jnt_stiffness[jid], s.elastic_stiffness) << path;
      EXPECT_EQ(m->qpos_spring[m->jnt_qposadr[jid]], c.rest) << path;
      EXPECT_EQ(m->dof_damping[dof], s.elastic_damping) << path;
      EXPECT_LT(mj.id(mjOBJ_ACTUATOR, path), 0) << path;
      EXPECT_TRUE(numeric(mj, "oscillator/" + path).empty()) << path;
      continue;
    }
    ++powered;
    EXPECT_EQ(m->jnt_stiffness[jid], 0) << path;
    EXPECT_EQ(m->dof_damping[dof], 0) << path;
    const int a = mj.id(mjOBJ_ACTUATOR, path);
    ASSERT_GE(a, 0) << path;
    EXPECT_EQ(m->actuator_trnid[2 * a], jid);
    EXPECT_EQ(m->actuator_gainprm[mjNGAIN * a], servo.kp);
    EXPECT_EQ(m->actuator_biasprm[mjNBIAS * a + 1], -servo.kp);
    EXPECT_EQ(m->actuator_biasprm[mjNBIAS * a + 2], -servo.kv);
    EXPECT_TRUE(m->actuator_forcelimited[a]);
    EXPECT_EQ(m->actuator_forcerange[2 * a + 1], servo.force_limit);
    EXPECT_EQ(numeric(mj, "oscillator/" + path), (std::vector<double>{c.amplitude, c.frequency, c.phase, c.rest}));
  }
  EXPECT_EQ(m->nu, powered);
  EXPECT_EQ(m->njnt, static_cast<int>(tree.rigid.hinges.size()) + 1);
  EXPECT_EQ(numeric(mj, "phases"), (std::vector<double>{s.settle, s.seconds}));
  EXPECT_EQ(numeric(mj, "servo"), (std::vector<double>{servo.kp, servo.kv, servo.force_limit, servo.speed_limit}));

  // the world: MuJoCo's step, gravity, the ground's friction; every geom a hard floor's
  EXPECT_EQ(m->opt.timestep, mujoco_step(s.dt));
  for (int g = 0; g < m->ngeom; ++g) EXPECT_EQ(m->geom_solref[mjNREF * g], 0.002) << g;
  EXPECT_EQ(m->opt.gravity[2], -s.gravity);
  const int ground = mj.id(mjOBJ_GEOM, "ground");
  ASSERT_GE(ground, 0);
  EXPECT_EQ(m->geom_type[ground], mjGEOM_PLANE);
  EXPECT_EQ(m->geom_friction[3 * ground], s.friction);
  // cubes touch each other with self_friction, the ground with the ground's (its priority)
  EXPECT_GT(m->geom_priority[ground], 0);
  for (int g = 0; g < m->ngeom; ++g) {
    if (g == ground) continue;
    EXPECT_EQ(m->geom_friction[3 * g], s.self_friction) << g;
    EXPECT_EQ(m->geom_priority[g], 0) << g;
  }
}

// MuJoCo's step resolves the contacts' time constant of 2 ms by four steps at least, and
// Adam's step is a whole number of them
TEST(Mjcf, MujocosStepDividesAdamsIntoStepsOfAtMostHalfAMillisecond) {
  for (const double dt : {0.01, 0.005, 0.003, 0.002, 0.0015, 0.001, 0.0007, 0.0005}) {
    const double step = mujoco_step(dt);
    const double n = std::round(dt / step);
    EXPECT_LE(step, 0.0005 * (1 + 1e-12)) << dt;
    EXPECT_NEAR(dt / step, n, 1e-9) << dt;
    if (n > 1) {
      EXPECT_GT(dt / (n - 1), 0.0005) << dt << ": one step fewer would do";
    }
  }
  EXPECT_EQ(mujoco_step(0.005), 0.0005);
  EXPECT_EQ(mujoco_step(0.0007), 0.00035);
}

TEST(Mjcf, MujocoAgreesOnEveryExample) {
  const auto robots = testing::example_robots();
  ASSERT_GE(robots.size(), 5u);
  for (const auto& t : robots) expect_mujoco_agrees(t, sim::Settings{});
}

TEST(Mjcf, MujocoAgreesOnAThousandRandomRobots) {
  for (const auto& t : testing::random_robots(1000, 21)) expect_mujoco_agrees(t, sim::Settings{});
}

// a joint's value is the hinge angle theta: set to any angle, MuJoCo puts the cubes where
// Adam's assembly at those angles puts them
TEST(Mjcf, JointValuesAreHingeAngles) {
  core::Rng rng(41);
  auto robots = testing::example_robots();
  for (auto& t : testing::random_robots(300, 42)) robots.push_back(std::move(t));
  for (const auto& t : robots) {
    SCOPED_TRACE(t.label);
    const BodyTree tree = tree_of(t, sim::Settings{});
    const MujocoModel mj(write_mjcf(tree));
    ASSERT_TRUE(mj.ok()) << mj.error();
    const testing::Bent b = testing::bent(t.robot, {}, rng);
    for (std::size_t j = 0; j < tree.rigid.hinges.size(); ++j) {
      const int module = tree.rigid.hinges[j].module;
      const int jid = mj.id(mjOBJ_JOINT, tree.paths[static_cast<std::size_t>(module)]);
      mj.data()->qpos[mj.model()->jnt_qposadr[jid]] = core::deg_to_rad(b.robot.modules[static_cast<std::size_t>(module)].angle);
    }
    mj_kinematics(mj.model(), mj.data());
    for (std::size_t c = 0; c < b.cubes.size(); ++c) {
      const int g = mj.id(mjOBJ_GEOM, tree.cube_names[c]);
      EXPECT_LE((vec3(mj.data()->geom_xpos + 3 * g) - b.cubes[c].position).norm(), kTolerance) << tree.cube_names[c];
      EXPECT_LE((mat3(mj.data()->geom_xmat + 9 * g) - b.cubes[c].rotation).cwiseAbs().maxCoeff(), kTolerance)
          << tree.cube_names[c];
    }
  }
}

TEST(Mjcf, MujocoAgreesOnRobotsOfAHundredModules) {
  for (const auto& t : testing::random_robots(3, 23, {}, 100, 100)) expect_mujoco_agrees(t, sim::Settings{});
}

TEST(Mjcf, MujocoAgreesUnderOtherSettings) {
  sim::Settings s;
  s.cube_size = 0.1;
  s.cube_mass = 0.7;
  s.dt = 0.005;
  s.gravity = 3.7;
  s.friction = 0.4;
  s.self_friction = 0.6;
  s.motor_stiffness = 9;
  s.motor_damping = 0.3;
  s.torque_limit = 4;
  s.speed_limit = 7;
  s.elastic_stiffness = 2;
  s.elastic_damping = 0.1;
  s.settle = 0.5;
  s.seconds = 3;
  const robot::Geometry g{s.cube_size, s.cube_mass};
  for (const auto& t : testing::example_robots(g)) expect_mujoco_agrees(t, s);
  for (const auto& t : testing::random_robots(100, 22, g)) expect_mujoco_agrees(t, s);
}

// a robot at rest stays at rest in MuJoCo: settled on the ground, the servos holding it,
// no warning from the engine
TEST(Mjcf, TheExamplesSettleQuietlyInMujoco) {
  for (const auto& t : testing::example_robots()) {
    SCOPED_TRACE(t.label);
    const BodyTree tree = tree_of(t, sim::Settings{});
    const MujocoModel mj(write_mjcf(tree));
    ASSERT_TRUE(mj.ok()) << mj.error();
    const mjModel* m = mj.model();
    mjData* d = mj.data();
    const ServoActuator servo = servo_actuator(tree.settings);
    const long steps = std::lround(0.5 / m->opt.timestep);
    for (long step = 0; step < steps; ++step) {
      for (int a = 0; a < m->nu; ++a) {
        const int j = m->actuator_trnid[2 * a];
        const double angle = d->qpos[m->jnt_qposadr[j]];
        d->ctrl[a] = servo_ctrl(servo, m->qpos0[m->jnt_qposadr[j]], angle, d->qvel[m->jnt_dofadr[j]]);
      }
      mj_step(m, d);
    }
    EXPECT_TRUE(mj.warnings().empty()) << mj.warnings().front();
    const Vec3 com = vec3(d->subtree_com + 3);
    EXPECT_LT(std::hypot(com.x() - tree.assembly.com.x(), com.y() - tree.assembly.com.y()), 0.02);
    EXPECT_NEAR(com.z(), tree.assembly.com.z(), 0.02);
  }
}

}  // namespace
}  // namespace adam::interop
