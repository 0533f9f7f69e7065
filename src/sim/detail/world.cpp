#include "sim/detail/world.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/detail/ode_setup.h"

namespace adam::sim::detail {

using core::Mat3;
using core::Pose;
using core::Vec3;

namespace {

constexpr int kMaxContactsPerPair = 4;
// m: the boxes that find contacts between two parts of the robot are this much larger on
// every side than the cubes, so that faces that touch, or will within a step, already
// have their contacts (see World::collide)
constexpr double kSelfMargin = 0.002;
// the hinges' own error correction and softness, and the fastest a penetration is pushed
// out: the convergence study (docs/physics.md) found no robust gait that depends on them
constexpr double kJointErp = 0.2;
constexpr double kJointCfm = 1e-6;
constexpr double kMaxCorrectingVelocity = 1.0;  // m/s

void to_ode(const Mat3& r, dMatrix3 out) {
  // dMatrix3 is 3x4, row-major
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[4 * i + j] = r(i, j);
    out[4 * i + 3] = 0;
  }
}

Mat3 from_ode(const dReal* r) {
  Mat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[4 * i + j];
  return m;
}

}  // namespace

Pose pose_of(dBodyID body) {
  const dReal* p = dBodyGetPosition(body);
  return {from_ode(dBodyGetRotation(body)), Vec3(p[0], p[1], p[2])};
}

World::World(const robot::Robot& robot, const robot::Assembly& assembly, const Settings& settings, Solver solver)
    : m_settings(settings), m_solver(solver) {
  ensure_ode_initialized();
  m_world = dWorldCreate();
  dWorldSetGravity(m_world, 0, 0, -settings.gravity);
  dWorldSetERP(m_world, kJointErp);
  dWorldSetCFM(m_world, kJointCfm);
  dWorldSetContactSurfaceLayer(m_world, settings.contact_layer);
  dWorldSetContactMaxCorrectingVel(m_world, kMaxCorrectingVelocity);
  dWorldSetQuickStepNumIterations(m_world, settings.solver_iterations);
  dWorldSetAutoDisableFlag(m_world, 0);
  // every pair of boxes tested, in the order they were made: for a robot's few dozen boxes
  // that costs less than ODE's hash space (1.4-1.7x faster steps from 10 to 100 modules,
  // tests/bench/scaling_bench.cpp), and the pairs come in a fixed order
  m_space = dSimpleSpaceCreate(nullptr);
  m_contact_group = dJointGroupCreate(0);

  const BodyPlan plan = plan_bodies(robot);
  const double edge = settings.cube_size;
  m_cube_body = plan.cube_body;
  m_cube_offset.resize(assembly.cubes.size());
  m_geoms.resize(assembly.cubes.size());
  m_ground_feedback.resize(8 * assembly.cubes.size());
  m_ground_feedback_cube.resize(8 * assembly.cubes.size());

  // 1. one body per group of cubes, its frame at the group's centre, axes as the world's
  for (const auto& cubes : plan.bodies) {
    Vec3 centre = Vec3::Zero();
    for (int c : cubes) centre += assembly.cubes[static_cast<std::size_t>(c)].position;
    centre /= static_cast<double>(cubes.size());
    dMass total;
    dMassSetZero(&total);
    for (int c : cubes) {
      const Pose& cube = assembly.cubes[static_cast<std::size_t>(c)];
      dMass m;
      dMassSetBoxTotal(&m, settings.cube_mass, edge, edge, edge);
      dMatrix3 r;
      to_ode(cube.rotation, r);
      dMassRotate(&m, r);
      const Vec3 off = cube.position - centre;
      dMassTranslate(&m, off.x(), off.y(), off.z());
      dMassAdd(&total, &m);
      m_cube_offset[static_cast<std::size_t>(c)] = {cube.rotation, off};
    }
    // the rounding of the centre leaves c a few ulps off zero; ODE wants it exactly there
    dMassTranslate(&total, -total.c[0], -total.c[1], -total.c[2]);
    dBodyID body = dBodyCreate(m_world);
    dBodySetPosition(body, centre.x(), centre.y(), centre.z());
    dBodySetMass(body, &total);
    m_bodies.push_back(body);
    m_body_mass.push_back(total.mass);
    m_total_mass += total.mass;
    for (int c : cubes) {
      const Pose& cube = assembly.cubes[static_cast<std::size_t>(c)];
      const double box = edge + 2 * kSelfMargin;
      dGeomID g = dCreateBox(m_space, box, box, box);
      dGeomSetBody(g, body);
      dGeomSetOffsetWorldPosition(g, cube.position.x(), cube.position.y(), cube.position.z());
      dMatrix3 r;
      to_ode(cube.rotation, r);
      dGeomSetOffsetWorldRotation(g, r);
      m_geoms[static_cast<std::size_t>(c)] = g;
    }
  }

  // 2. a hinge per powered or elastic module. Body 1 is B's side, so ODE's angle grows
  //    as B turns about +y relative to A. The offset makes it read theta itself (0 =
  //    straight): the stops sit at +-90 degrees, far from where the reading wraps at
  //    +-180. (With both bodies' frames aligned, ODE reads minus the offset given.)
  for (const auto& h : plan.hinges) {
    const robot::Module& m = robot.modules[static_cast<std::size_t>(h.module)];
    const Pose& frame = assembly.modules[static_cast<std::size_t>(h.module)];
    const Vec3 axis = frame.rotation.col(1);
    const double rest = core::deg_to_rad(m.angle);
    dJointID j = dJointCreateHinge(m_world, nullptr);
    dJointAttach(j, body(h.body_b), body(h.body_a));
    dJointSetHingeAnchor(j, frame.position.x(), frame.position.y(), frame.position.z());
    dJointSetHingeAxisOffset(j, axis.x(), axis.y(), axis.z(), -rest);
    Hinge hinge;
    hinge.module = h.module;
    hinge.joint = j;
    hinge.stops = dJointCreateAMotor(m_world, nullptr);
    dJointAttach(hinge.stops, body(h.body_b), body(h.body_a));
    dJointSetAMotorMode(hinge.stops, dAMotorUser);
    dJointSetAMotorNumAxes(hinge.stops, 2);
    dJointSetAMotorParam(hinge.stops, dParamLoStop, -dInfinity);
    dJointSetAMotorParam(hinge.stops, dParamHiStop2, dInfinity);
    dJointSetAMotorParam(hinge.stops, dParamStopCFM, settings.stop_cfm);
    dJointSetAMotorParam(hinge.stops, dParamStopCFM2, settings.stop_cfm);
    hinge.control = {m.kind, rest, core::deg_to_rad(m.amplitude), m.frequency,
                     core::deg_to_rad(m.phase)};
    hinge.target = rest;  // what settling holds
    m_hinges.push_back(hinge);
  }
}

World::~World() {
  dJointGroupDestroy(m_contact_group);
  dSpaceDestroy(m_space);  // destroys the geoms it holds
  dWorldDestroy(m_world);  // destroys bodies and joints
}

double World::hinge_angle(int j) const { return dJointGetHingeAngle(m_hinges[static_cast<std::size_t>(j)].joint); }
double World::hinge_rate(int j) const { return dJointGetHingeAngleRate(m_hinges[static_cast<std::size_t>(j)].joint); }

void World::step_controlled(double t) {
  const double tau = t - m_settings.settle;
  for (Hinge& h : m_hinges) {
    const double angle = dJointGetHingeAngle(h.joint);
    const double rate = dJointGetHingeAngleRate(h.joint);
    const bool powered = h.control.kind == robot::Kind::powered;
    h.target = powered ? target_angle(h.control, tau) : h.control.rest;
    const MotorCommand c = powered ? powered_motor(h.target, angle, rate, m_settings)
                                   : elastic_motor(h.target, angle, rate, m_settings);
    // the motor row is the law's damper: its torque is gain (velocity - rate')
    const bool on = motor_on(c);
    dJointSetHingeParam(h.joint, dParamVel, on ? c.velocity : 0.0);
    dJointSetHingeParam(h.joint, dParamFMax, on ? c.max_torque : 0.0);
    if (on) dJointSetHingeParam(h.joint, dParamCFM, 1.0 / c.gain);
    if (c.torque != 0) dJointAddHingeTorque(h.joint, c.torque);
    h.command = c;
  }
  step();
  // the torque each law applied, and its work: the hinge turns by rate' dt in the step
  for (Hinge& h : m_hinges) {
    const double rate = dJointGetHingeAngleRate(h.joint);
    h.torque = applied_torque(h.command, rate);
    h.positive_work += std::max(0.0, h.torque * rate) * m_settings.dt;
  }
}

void World::step() {
  m_contacts = 0;
  m_self_contacts = 0;
  m_ground_depth = 0;
  m_ground_feedbacks = 0;
  dSpaceCollide(m_space, this, &World::near_callback);
  collide_ground();
  set_stops();
  if (m_solver == Solver::exact) dWorldStep(m_world, m_settings.dt);
  else dWorldQuickStep(m_world, m_settings.dt);
  dJointGroupEmpty(m_contact_group);
}

void World::near_callback(void* data, dGeomID a, dGeomID b) { static_cast<World*>(data)->collide(a, b); }

// Contacts between two parts of the robot, found between the enlarged boxes. Their
// depth less the two margins is the cubes' own: where that is negative the faces are
// still apart and the contact is speculative (it lets them close the gap within the step
// and no more). So two modules pressed face to face, as the robot's description allows,
// keep the same contacts from step to step, instead of making and breaking them as the
// faces part and meet by a hair, which pushed them apart at random and let a gait live
// on that jitter.
void World::collide(dGeomID a, dGeomID b) {
  dBodyID ba = dGeomGetBody(a);
  dBodyID bb = dGeomGetBody(b);
  // no contacts inside a body, nor between the two sides of one hinge
  if (ba == bb || dAreConnectedExcluding(ba, bb, dJointTypeContact)) return;
  dContact contacts[kMaxContactsPerPair];
  const int n = dCollide(a, b, kMaxContactsPerPair, &contacts[0].geom, sizeof(dContact));
  for (int i = 0; i < n; ++i) {
    dContact& c = contacts[i];
    const double depth = c.geom.depth - 2 * kSelfMargin;
    dSurfaceParameters& s = c.surface;
    s.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    s.mu = m_settings.self_friction;
    s.soft_erp = m_settings.contact_erp;
    s.soft_cfm = m_settings.contact_cfm;
    if (depth < 0 && m_solver == Solver::exact) continue;  // as for the ground
    if (depth < 0) {
      s.mode |= dContactMotionN;
      s.motionN = depth / m_settings.dt;
    }
    c.geom.depth = std::max(0.0, depth);
    dJointAttach(dJointCreateContact(m_world, m_contact_group, &c), ba, bb);
    ++m_contacts;
    ++m_self_contacts;
  }
}

// Every cube corner below the ground, or near enough to reach it within this step, gets a
// contact. One still above it is speculative: the contact lets it approach at gap/dt and
// no faster (dContactMotionN = -gap/dt), so a falling cube lands on the ground instead of
// sinking into it by its speed times dt before any contact exists; while the corner
// stays clear, the contact pushes nothing and, with Approx1, holds no friction.
void World::collide_ground() {
  const double half = m_settings.cube_size / 2;
  const double dt = m_settings.dt;
  const double fall = m_settings.gravity * dt * dt;
  for (std::size_t cube = 0; cube < m_geoms.size(); ++cube) {
    dGeomID g = m_geoms[cube];
    dBodyID b = dGeomGetBody(g);
    const dReal* p = dGeomGetPosition(g);
    const dReal* r = dGeomGetRotation(g);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    // a cube whose lowest corner cannot reach the ground this step needs no test
    const double extent = half * (std::fabs(r[8]) + std::fabs(r[9]) + std::fabs(r[10]));
    const double spin = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    const double reach = 2 * (std::max(0.0, -v[2]) * dt + spin * 2 * half * dt + fall);
    if (p[2] - extent > reach) continue;
    for (int k = 0; k < 8; ++k) {
      const double sx = (k & 1) ? half : -half, sy = (k & 2) ? half : -half, sz = (k & 4) ? half : -half;
      const double x = p[0] + r[0] * sx + r[1] * sy + r[2] * sz;
      const double y = p[1] + r[4] * sx + r[5] * sy + r[6] * sz;
      const double z = p[2] + r[8] * sx + r[9] * sy + r[10] * sz;
      dVector3 pv;
      dBodyGetPointVel(b, x, y, z, pv);
      if (z >= 2 * (std::max(0.0, -pv[2]) * dt + fall)) continue;
      dContact c{};
      c.geom.pos[0] = x;
      c.geom.pos[1] = y;
      c.geom.pos[2] = z;
      c.geom.normal[2] = 1;
      c.geom.g1 = g;
      c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      c.surface.mu = m_settings.friction;
      c.surface.soft_erp = m_settings.contact_erp;
      c.surface.soft_cfm = m_settings.contact_cfm;
      // friction's two directions along and across the corner's sliding, not the world's
      // x and y: Approx1 bounds each by mu N, a box that would favour headings at 45 deg
      const double slide = std::hypot(pv[0], pv[1]);
      if (slide > 1e-9) {
        c.surface.mode |= dContactFDir1;
        c.fdir1[0] = pv[0] / slide;
        c.fdir1[1] = pv[1] / slide;
      }
      // the exact solver bounds friction by the normal forces of the problem solved
      // without friction first, so a speculative contact, idle there, would get none
      if (z > 0 && m_solver == Solver::exact) continue;
      if (z > 0) {
        c.surface.mode |= dContactMotionN;
        c.surface.motionN = -z / dt;
      } else {
        c.geom.depth = -z;
        m_ground_depth = std::max(m_ground_depth, -z);
      }
      dJointID joint = dJointCreateContact(m_world, m_contact_group, &c);
      dJointAttach(joint, b, nullptr);
      m_ground_feedback_cube[m_ground_feedbacks] = static_cast<int>(cube);
      dJointSetFeedback(joint, &m_ground_feedback[m_ground_feedbacks++]);
      ++m_contacts;
    }
  }
}

std::vector<int> World::ground_contacts() const {
  std::vector<int> out;
  for (std::size_t i = 0; i < m_ground_feedbacks; ++i) {
    // the ground is the contact's second body; f1 is the force on the cube, the normal +z
    const int cube = m_ground_feedback_cube[i];
    if (m_ground_feedback[i].f1[2] > 0 && (out.empty() || out.back() != cube)) out.push_back(cube);
  }
  return out;
}

// The stops at +-90 degrees are rows of an angular motor joint of ODE's (dAMotorUser, one
// axis per stop, along the hinge) whose angle is fed each step, so that near a stop its
// row is speculative like a ground contact: the hinge may close the gap to the stop
// within the step and no more (a stop ERP of -1 turns the fed gap into the allowed
// rate gap/dt), and a hinge turning at w passes its stop by ~0 instead of w dt. Past a
// stop the row pushes back by stop_erp of the overshoot per step. ODE's own hinge stops
// act only once a hinge is past them, and while one acts ODE replaces the motor by a
// fixed torque.
void World::set_stops() {
  const double dt = m_settings.dt;
  for (const Hinge& h : m_hinges) {
    const double angle = dJointGetHingeAngle(h.joint);
    const double rate = dJointGetHingeAngleRate(h.joint);
    const double reach = 2 * dt * (std::fabs(rate) + m_settings.speed_limit);
    const double gaps[2] = {core::kPi / 2 - angle, angle + core::kPi / 2};  // to the high and the low stop
    dVector3 axis;
    dJointGetHingeAxis(h.joint, axis);
    for (int side = 0; side < 2; ++side) {
      dJointSetAMotorAxis(h.stops, side, 0, axis[0], axis[1], axis[2]);
      const double gap = gaps[side];
      const bool near = gap < reach;
      // fed angle and stop: the row is active iff near; its error is -gap past the stop
      const double sign = side == 0 ? 1.0 : -1.0;
      const int stop = side == 0 ? dParamHiStop : dParamLoStop2;
      const int erp = side == 0 ? dParamStopERP : dParamStopERP2;
      dJointSetAMotorParam(h.stops, stop, near ? 0.0 : sign * dInfinity);
      dJointSetAMotorParam(h.stops, erp, gap > 0 ? -1.0 : m_settings.stop_erp);
      dJointSetAMotorAngle(h.stops, side, near ? sign * std::fabs(gap) : 0.0);
    }
  }
}

Vec3 World::com() const {
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < m_bodies.size(); ++i) {
    const dReal* p = dBodyGetPosition(m_bodies[i]);
    sum += m_body_mass[i] * Vec3(p[0], p[1], p[2]);
  }
  return sum / m_total_mass;
}

std::vector<Pose> World::cube_poses() const {
  std::vector<Pose> out(m_cube_body.size());
  for (std::size_t c = 0; c < m_cube_body.size(); ++c)
    out[c] = pose_of(m_bodies[static_cast<std::size_t>(m_cube_body[c])]) * m_cube_offset[c];
  return out;
}

double World::lowest_point() const {
  double z = std::numeric_limits<double>::infinity();
  for (const auto& c : cube_poses())
    for (const auto& p : robot::cube_corners(c, m_settings.cube_size)) z = std::min(z, p.z());
  return z;
}

}  // namespace adam::sim::detail
