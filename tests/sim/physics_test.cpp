// Analytic checks of the physics: the engine and our use of it must get textbook cases
// right before any gait can be trusted.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "robot/assemble.h"
#include "sim/detail/world.h"

namespace adam::sim {
namespace {

using core::Vec3;

robot::Robot one_module(robot::Kind kind, double angle = 0) {
  robot::Robot r;
  robot::Module m;
  m.kind = kind;
  m.angle = angle;
  r.modules = {m};
  return r;
}

// moves and turns a whole assembly rigidly
robot::Assembly transformed(robot::Assembly a, const core::Pose& by) {
  for (auto& p : a.modules) p = by * p;
  for (auto& p : a.cubes) p = by * p;
  a.com = by.apply(a.com);
  return a;
}

// times at which x(t) crosses zero going up, linearly interpolated
std::vector<double> upward_crossings(const std::vector<double>& t, const std::vector<double>& x) {
  std::vector<double> out;
  for (std::size_t i = 1; i < x.size(); ++i)
    if (x[i - 1] < 0 && x[i] >= 0) out.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-x[i - 1]) / (x[i] - x[i - 1]));
  return out;
}

double mean_period(const std::vector<double>& crossings) {
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

TEST(Physics, FreeFallTimeWithinTwoPercent) {
  const Settings s;
  const double h = 2.0;
  const auto robot = one_module(robot::Kind::rigid);
  const auto rest = robot::assemble(robot, {s.cube_size, s.cube_mass});
  detail::World w(robot, transformed(rest, {core::Mat3::Identity(), Vec3(0, 0, h)}), s);
  double t = 0;
  while (w.lowest_point() > 0 && t < 2) {
    w.step();
    t += s.dt;
  }
  const double want = std::sqrt(2 * h / s.gravity);
  EXPECT_NEAR(t, want, 0.02 * want);
}

TEST(Physics, SlidingBlockStopsAfterVSquaredOverTwoMuGWithinTwoPercent) {
  Settings s;
  s.friction = 0.5;
  const double v0 = 1.5;
  const auto robot = one_module(robot::Kind::rigid);
  detail::World w(robot, robot::assemble(robot, {s.cube_size, s.cube_mass}), s);
  for (int i = 0; i < 40; ++i) w.step();  // let it settle on its contacts
  const Vec3 start = w.com();
  dBodySetLinearVel(w.body(0), v0, 0, 0);
  for (int i = 0; i < 2000; ++i) {
    w.step();
    if (std::fabs(dBodyGetLinearVel(w.body(0))[0]) < 1e-4) break;
  }
  const double slid = w.com().x() - start.x();
  const double want = v0 * v0 / (2 * s.friction * s.gravity);
  EXPECT_NEAR(slid, want, 0.02 * want);
  EXPECT_NEAR(w.com().y() - start.y(), 0, 1e-5);
}

// module hung from cube A (fixed to the world), x axis down: cube B is a pendulum
struct Hung {
  robot::Robot robot;
  std::unique_ptr<detail::World> world;
};

Hung hung(robot::Robot robot, const Settings& s) {
  Hung h;
  h.robot = std::move(robot);
  const core::Pose down{core::rotation_about(Vec3::UnitY(), 90), Vec3(0, 0, 1.0)};
  const auto a = transformed(robot::assemble_local(h.robot, {s.cube_size, s.cube_mass}), down);
  h.world = std::make_unique<detail::World>(h.robot, a, s);
  dJointID fix = dJointCreateFixed(h.world->world(), nullptr);
  dJointAttach(fix, h.world->body(0), nullptr);
  dJointSetFixed(fix);
  return h;
}

Hung hung_module(robot::Kind kind, double angle, const Settings& s) { return hung(one_module(kind, angle), s); }

// the hinge angle over `steps` controlled steps, and the time after each
struct Swing {
  std::vector<double> t, angle;
};

Swing record_swing(detail::World& w, int steps, double dt) {
  Swing s;
  for (int i = 0; i < steps; ++i) {
    w.step_controlled(i * dt);
    s.t.push_back((i + 1) * dt);
    s.angle.push_back(w.hinge_angle(0));
  }
  return s;
}

TEST(Physics, HingePendulumSmallAnglePeriodWithinTwoPercent) {
  const Settings s;
  // zero torque: an elastic hinge with no spring
  Settings free = s;
  free.elastic_stiffness = 0;
  free.elastic_damping = 0;
  Hung h = hung_module(robot::Kind::elastic, 5, free);
  const Swing swing = record_swing(*h.world, 1200, s.dt);
  const auto up = upward_crossings(swing.t, swing.angle);
  ASSERT_GE(up.size(), 5u);
  // physical pendulum: a cube turning about its face's centre line
  const double L = s.cube_size;
  const double want = 2 * core::kPi * std::sqrt(5 * L / (6 * s.gravity));
  EXPECT_NEAR(mean_period(up), want, 0.02 * want);
}

TEST(Physics, ElasticHingeFrequencyWithinFivePercent) {
  Settings s;
  s.gravity = 0;
  s.elastic_damping = 0;
  Hung h = hung_module(robot::Kind::elastic, 0, s);
  // kick cube B about the hinge
  dBodySetAngularVel(h.world->body(1), 0, 2.0, 0);
  const Swing swing = record_swing(*h.world, 1000, s.dt);
  const auto up = upward_crossings(swing.t, swing.angle);
  ASSERT_GE(up.size(), 5u);
  const double L = s.cube_size;
  const double inertia = s.cube_mass * L * L * 5.0 / 12.0;
  const double want = std::sqrt(s.elastic_stiffness / inertia) / (2 * core::kPi);
  EXPECT_NEAR(1.0 / mean_period(up), want, 0.05 * want);
}

TEST(Physics, DampedElasticHingeRingsDownAtItsRate) {
  // the damper runs as ODE's hinge motor; it must act as the damping c of the law
  Settings s;
  s.gravity = 0;
  Hung h = hung_module(robot::Kind::elastic, 0, s);
  dBodySetAngularVel(h.world->body(1), 0, 2.0, 0);
  const Swing swing = record_swing(*h.world, 300, s.dt);
  const auto& angle = swing.angle;
  const double L = s.cube_size;
  const double inertia = s.cube_mass * L * L * 5.0 / 12.0;
  const double decay = s.elastic_damping / (2 * inertia);  // 1/s
  const double w0 = std::sqrt(s.elastic_stiffness / inertia);
  const auto up = upward_crossings(swing.t, angle);
  ASSERT_GE(up.size(), 4u);
  const double want_f = std::sqrt(w0 * w0 - decay * decay) / (2 * core::kPi);
  EXPECT_NEAR(1.0 / mean_period(up), want_f, 0.05 * want_f);
  // peak amplitudes one period apart shrink by exp(-decay T)
  std::vector<double> peaks;
  for (std::size_t i = 1; i + 1 < angle.size(); ++i)
    if (angle[i] > angle[i - 1] && angle[i] >= angle[i + 1] && angle[i] > 0) peaks.push_back(angle[i]);
  ASSERT_GE(peaks.size(), 3u);
  const double ratio = peaks[2] / peaks[1];
  const double want_ratio = std::exp(-decay / want_f);
  EXPECT_NEAR(ratio, want_ratio, 0.1 * want_ratio);
}

TEST(Physics, PoweredModuleTracksItsTarget) {
  // 1 Hz, 45 degrees, on the ground; RMS error after the first second under 5 degrees
  Settings s;
  s.settle = 0;
  auto robot = one_module(robot::Kind::powered);
  robot.modules[0].amplitude = 45;
  robot.modules[0].frequency = 1;
  detail::World w(robot, robot::assemble(robot, {s.cube_size, s.cube_mass}), s);
  double sq = 0;
  int n = 0;
  for (int i = 0; i < static_cast<int>(5.0 / s.dt); ++i) {
    w.step_controlled(i * s.dt);
    const double t = (i + 1) * s.dt;
    if (t < 1.0) continue;
    const double err = w.hinge_angle(0) - target_angle(w.hinges()[0].control, t);
    sq += err * err;
    ++n;
  }
  const double rms = core::rad_to_deg(std::sqrt(sq / n));
  EXPECT_LT(rms, 5.0);
  RecordProperty("rms_error_deg", std::to_string(rms));
}

// a powered module hung from cube A driven to a fixed target: amplitude A at phase 90
// with no frequency holds theta_target = rest + A from the start
Hung driven_module(double rest, double target, const Settings& s) {
  robot::Robot r = one_module(robot::Kind::powered, rest);
  r.modules[0].amplitude = target - rest;
  r.modules[0].frequency = 0;
  r.modules[0].phase = 90;
  return hung(std::move(r), s);
}

TEST(Physics, UnloadedServoTurnsAtItsNoLoadSpeed) {
  Settings s;
  s.settle = 0;
  s.gravity = 0;
  Hung h = driven_module(-80, 80, s);
  double fastest = 0;
  for (int i = 0; i < static_cast<int>(0.5 / s.dt); ++i) {
    h.world->step_controlled(i * s.dt);
    fastest = std::max(fastest, h.world->hinge_rate(0));
  }
  // the torque-speed line leaves no torque at speed_limit, so the hinge gets there and no further
  EXPECT_NEAR(fastest, s.speed_limit, 0.02 * s.speed_limit);
  EXPECT_NEAR(core::rad_to_deg(h.world->hinge_angle(0)), 80, 1);
}

TEST(Physics, ServoHoldsUpToItsStallTorqueAndNoMore) {
  // cube B sticks out from the hinge; at theta from hanging straight down gravity pulls it
  // back with m g (L/2) sin(theta). Told to hold it level (89 deg), the servo does, less
  // the PD law's error, while m g L/2 is below torque_limit; above it, it sags to where
  // the pull equals the stall torque: sin(theta) = torque_limit / (m g L/2)
  Settings s;
  s.settle = 0;
  const double stall_mass = s.torque_limit / (s.gravity * s.cube_size / 2);  // kg
  for (const double share : {0.9, 1.25}) {
    SCOPED_TRACE(share);
    Settings heavy = s;
    heavy.cube_mass = share * stall_mass;
    Hung h = driven_module(89, 89, heavy);
    for (int i = 0; i < static_cast<int>(2.0 / s.dt); ++i) h.world->step_controlled(i * s.dt);
    const double deg = core::rad_to_deg(h.world->hinge_angle(0));
    const double want = share < 1 ? 89 - core::rad_to_deg(share * s.torque_limit / s.motor_stiffness)
                                  : core::rad_to_deg(std::asin(1 / share));
    EXPECT_NEAR(deg, want, 1.0);
  }
}

TEST(Physics, HingePassesItsStopByUnderOneDegree) {
  // a free hinge (no spring, no damper, no weight) flung at the stop at twice the servo's
  // top speed must stop there, not one step's travel (3.4 deg) beyond
  Settings s;
  s.gravity = 0;
  s.elastic_stiffness = 0;
  s.elastic_damping = 0;
  for (const double rate : {3.0, 12.4}) {
    SCOPED_TRACE(rate);
    Hung h = hung_module(robot::Kind::elastic, 60, s);
    dBodySetAngularVel(h.world->body(1), 0, rate, 0);
    double farthest = -90;
    for (int i = 0; i < static_cast<int>(0.5 / s.dt); ++i) {
      h.world->step_controlled(i * s.dt);
      farthest = std::max(farthest, core::rad_to_deg(h.world->hinge_angle(0)));
    }
    EXPECT_GT(farthest, 89.9);
    EXPECT_LT(farthest, 91.0);
  }
  // a servo told to go beyond its stop goes to it
  s.settle = 0;
  Hung d = driven_module(-60, 150, s);
  for (int i = 0; i < static_cast<int>(1.0 / s.dt); ++i) d.world->step_controlled(i * s.dt);
  EXPECT_NEAR(core::rad_to_deg(d.world->hinge_angle(0)), 90, 1.0);
}

TEST(Physics, FallingCubesLandOnTheGroundNotInIt) {
  // a rigid module dropped flat from 20 cm hits the ground at 2 m/s, ten times its
  // depth per step; the speculative contacts stop it at the surface
  const Settings s;
  const auto robot = one_module(robot::Kind::rigid);
  const auto rest = robot::assemble(robot, {s.cube_size, s.cube_mass});
  detail::World w(robot, transformed(rest, {core::Mat3::Identity(), Vec3(0, 0, 0.2)}), s);
  double deepest = 0;
  for (int i = 0; i < static_cast<int>(1.0 / s.dt); ++i) {
    w.step();
    deepest = std::max(deepest, -w.lowest_point());
  }
  EXPECT_LT(deepest, 0.5e-3);
  EXPECT_LT(std::fabs(w.lowest_point()), 0.2e-3);  // and rests there
}

TEST(Physics, ModulesPressedFaceToFaceKeepTheirContacts) {
  // two legs side by side, face to face, on a rigid pelvis: their hips hold still, and
  // the contacts between the legs must neither come and go nor push them apart
  robot::Robot r;
  r.modules.resize(3);
  r.modules[1] = {robot::Kind::powered, 0, 0, 1, 0, 0, 4, 0, 1};
  r.modules[2] = {robot::Kind::powered, 0, 0, 1, 0, 0, 9, 0, 1};
  Settings s;
  detail::World w(r, robot::assemble(r, {s.cube_size, s.cube_mass}), s);
  const auto first = w.cube_poses();
  std::vector<int> counts;
  for (int i = 0; i < static_cast<int>(2.0 / s.dt); ++i) {
    w.step_controlled(i * s.dt);
    counts.push_back(w.self_contact_count());
  }
  EXPECT_GT(counts.front(), 0);
  EXPECT_EQ(std::count(counts.begin(), counts.end(), counts.front()), static_cast<long>(counts.size()))
      << "the contacts between the legs came and went";
  // nor push each other apart: the legs' cubes B stay one edge apart, to 0.05 mm
  const auto gap = [](const std::vector<core::Pose>& p) { return (p[3].position - p[5].position).norm(); };
  EXPECT_NEAR(gap(first), s.cube_size, 1e-9);
  EXPECT_NEAR(gap(w.cube_poses()), s.cube_size, 5e-5);
}

TEST(Physics, HingeAngleIsTheModulesTheta) {
  // the ODE hinge starts at the module's initial angle, with the spec's sign
  const Settings s;
  const auto robot = one_module(robot::Kind::powered, 30);
  detail::World w(robot, robot::assemble(robot, {s.cube_size, s.cube_mass}), s);
  EXPECT_NEAR(core::rad_to_deg(w.hinge_angle(0)), 30, 1e-9);
  // a positive torque turns B about +y relative to A: theta grows
  Settings weightless = s;
  weightless.gravity = 0;
  detail::World z(robot, robot::assemble(robot, {s.cube_size, s.cube_mass}), weightless);
  for (int i = 0; i < 20; ++i) {
    dJointAddHingeTorque(z.hinges()[0].joint, 0.01);
    z.step();
  }
  EXPECT_GT(core::rad_to_deg(z.hinge_angle(0)), 30.5);
}

}  // namespace
}  // namespace adam::sim
