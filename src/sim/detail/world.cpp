#include "sim/detail/world.h"

#include <algorithm>
#include <limits>

#include "sim/detail/ode_setup.h"

namespace adam::sim::detail {

using core::Mat3;
using core::Pose;
using core::Vec3;

namespace {

constexpr int kMaxContactsPerPair = 4;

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

World::World(const robot::Robot& robot, const robot::Assembly& assembly, const Settings& settings)
    : m_settings(settings) {
  ensure_ode_initialized();
  m_world = dWorldCreate();
  dWorldSetGravity(m_world, 0, 0, -settings.gravity);
  dWorldSetERP(m_world, 0.2);
  dWorldSetCFM(m_world, 1e-6);
  dWorldSetContactSurfaceLayer(m_world, 0.0005);
  dWorldSetContactMaxCorrectingVel(m_world, 1.0);
  dWorldSetQuickStepNumIterations(m_world, settings.solver_iterations);
  dWorldSetAutoDisableFlag(m_world, 0);
  m_space = dHashSpaceCreate(nullptr);
  m_contact_group = dJointGroupCreate(0);
  m_ground = dCreatePlane(m_space, 0, 0, 1, 0);

  const BodyPlan plan = plan_bodies(robot);
  const double edge = settings.cube_size;
  m_cube_body = plan.cube_body;
  m_cube_offset.resize(assembly.cubes.size());
  m_geoms.resize(assembly.cubes.size());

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
      dGeomID g = dCreateBox(m_space, edge, edge, edge);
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
    dJointSetHingeParam(j, dParamLoStop, -core::kPi / 2);
    dJointSetHingeParam(j, dParamHiStop, core::kPi / 2);
    // the motor row is the controller's damper: its force is (velocity - rate) / CFM
    const double damping = m.kind == robot::Kind::powered ? settings.motor_damping : settings.elastic_damping;
    if (damping > 0) dJointSetHingeParam(j, dParamCFM, 1.0 / damping);
    Hinge hinge;
    hinge.module = h.module;
    hinge.joint = j;
    hinge.control = {m.kind, rest, core::deg_to_rad(m.amplitude), m.frequency,
                     core::deg_to_rad(m.phase)};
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
  for (const Hinge& h : m_hinges) {
    const double angle = dJointGetHingeAngle(h.joint);
    const double rate = dJointGetHingeAngleRate(h.joint);
    const bool powered = h.control.kind == robot::Kind::powered;
    const double target = powered ? target_angle(h.control, tau) : h.control.rest;
    // ODE drives a motor that sits on a stop with its full force limit, whatever the
    // law asks; there the law is applied as a plain torque and the motor is off
    const bool at_stop = angle <= -core::kPi / 2 || angle >= core::kPi / 2;
    if (at_stop) {
      dJointSetHingeParam(h.joint, dParamFMax, 0);
      dJointAddHingeTorque(h.joint, powered ? powered_torque(target, angle, rate, m_settings)
                                            : elastic_torque(target, angle, rate, m_settings));
      continue;
    }
    const MotorCommand c = powered ? powered_motor(target, angle, m_settings)
                                   : elastic_motor(target, angle, rate, m_settings);
    dJointSetHingeParam(h.joint, dParamVel, c.velocity);
    dJointSetHingeParam(h.joint, dParamFMax, c.max_torque);
    if (c.torque != 0) dJointAddHingeTorque(h.joint, c.torque);
  }
  step();
}

void World::step() {
  m_contacts = 0;
  dSpaceCollide(m_space, this, &World::near_callback);
  dWorldQuickStep(m_world, m_settings.dt);
  dJointGroupEmpty(m_contact_group);
}

void World::near_callback(void* data, dGeomID a, dGeomID b) { static_cast<World*>(data)->collide(a, b); }

void World::collide(dGeomID a, dGeomID b) {
  dBodyID ba = dGeomGetBody(a);
  dBodyID bb = dGeomGetBody(b);
  // no contacts inside a body, nor between the two sides of one hinge
  if (ba == bb) return;
  if (ba && bb && dAreConnectedExcluding(ba, bb, dJointTypeContact)) return;
  dContact contacts[kMaxContactsPerPair];
  const int n = dCollide(a, b, kMaxContactsPerPair, &contacts[0].geom, sizeof(dContact));
  for (int i = 0; i < n; ++i) {
    dSurfaceParameters& s = contacts[i].surface;
    s.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    s.mu = m_settings.friction;
    s.soft_erp = 0.2;
    s.soft_cfm = 1e-5;
    dJointID c = dJointCreateContact(m_world, m_contact_group, &contacts[i]);
    dJointAttach(c, ba, bb);
    ++m_contacts;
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
