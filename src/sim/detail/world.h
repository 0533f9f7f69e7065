#pragma once
// An ODE world built from an assembled robot: one body per group of rigidly joined cubes
// (box geoms at their cube offsets), a hinge joint for every powered and elastic module
// with stops at +-90 degrees, the ground z = 0 with Coulomb friction, and contacts between
// any two bodies that are not the same body nor the two sides of one hinge. Ground
// contacts and stops are rows made each step, speculative near their limits (see
// docs/physics.md). The World owns its ODE world, space and contact group.
//
// NOTE: determinism. dWorldQuickStep reorders constraints with ODE's process-global
// random seed; the episode calls dRandSetSeed before building a World, and no two
// Worlds may step concurrently in one process.

#include <ode/ode.h>

#include <vector>

#include "core/math.h"
#include "robot/assemble.h"
#include "robot/robot.h"
#include "sim/controller.h"
#include "sim/detail/body_plan.h"
#include "sim/settings.h"

namespace adam::sim::detail {

struct Hinge {
  int module = 0;
  dJointID joint = nullptr;
  dJointID stops = nullptr;  ///< the angular motor joint whose two rows are the stops
  HingeControl control;
  // what the last controlled step did (zero before the first)
  MotorCommand command;        ///< the law's command
  double target = 0.0;         ///< rad, its target (the rest angle of an elastic hinge)
  double torque = 0.0;         ///< N·m, applied_torque(command, the rate at the end of the step)
  double positive_work = 0.0;  ///< J, sum over the controlled steps so far of max(0, torque x that rate) dt
};

/// ODE's iterative solver (dWorldQuickStep) or its exact one (dWorldStep, a dense LCP whose
/// cost grows with the cube of the constraint rows).
enum class Solver { quick, exact };

class World {
 public:
  /// Bodies at the poses of `assembly` (usually robot::assemble(robot, ...)), at rest.
  World(const robot::Robot& robot, const robot::Assembly& assembly, const Settings& settings,
        Solver solver = Solver::quick);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Applies the hinge controllers for time `t` (s since the episode start), then one step.
  void step_controlled(double t);
  /// Collision, one solver step of dt, contacts cleared; no control.
  void step();

  int nbody() const { return static_cast<int>(m_bodies.size()); }
  dBodyID body(int i) const { return m_bodies[static_cast<std::size_t>(i)]; }
  dWorldID world() const { return m_world; }
  dSpaceID space() const { return m_space; }
  dJointGroupID contact_group() const { return m_contact_group; }
  const std::vector<Hinge>& hinges() const { return m_hinges; }
  double hinge_angle(int j) const;  ///< rad, theta of the module (0 = straight)
  double hinge_rate(int j) const;   ///< rad/s

  core::Vec3 com() const;  ///< mass-weighted centre of the bodies
  double total_mass() const { return m_total_mass; }  ///< kg
  /// Pose of every cube, A of module i at 2i, B at 2i+1.
  std::vector<core::Pose> cube_poses() const;
  /// Lowest z of any cube corner.
  double lowest_point() const;
  int contact_count() const { return m_contacts; }  ///< with the ground and between parts, last step
  int self_contact_count() const { return m_self_contacts; }  ///< between two parts of the robot, last step
  /// m, deepest penetration of a cube into the ground at the start of the last step.
  double ground_depth() const { return m_ground_depth; }
  /// The cubes the ground pushed in the last step (a contact's normal force > 0), ascending.
  std::vector<int> ground_contacts() const;

 private:
  static void near_callback(void* data, dGeomID a, dGeomID b);
  void collide(dGeomID a, dGeomID b);
  void collide_ground();
  void set_stops();

  Settings m_settings;
  Solver m_solver = Solver::quick;
  dWorldID m_world = nullptr;
  dSpaceID m_space = nullptr;
  dJointGroupID m_contact_group = nullptr;
  std::vector<dBodyID> m_bodies;               ///< (nbody)
  std::vector<double> m_body_mass;             ///< (nbody) kg
  std::vector<int> m_cube_body;                ///< (ncube)
  std::vector<core::Pose> m_cube_offset;       ///< (ncube) cube pose in its body's frame
  std::vector<dGeomID> m_geoms;                ///< (ncube)
  std::vector<Hinge> m_hinges;                 ///< (nhinge)
  double m_total_mass = 0.0;
  int m_contacts = 0;                          ///< contact joints made in the last step
  int m_self_contacts = 0;                     ///< of them, between two parts of the robot
  double m_ground_depth = 0.0;                 ///< m, deepest ground contact of the last step
  // the forces of the last step's ground contacts (at most 8 per cube, so never reallocated
  // while ODE holds pointers into it) and the cube of each
  std::vector<dJointFeedback> m_ground_feedback;  ///< (8 ncube)
  std::vector<int> m_ground_feedback_cube;        ///< (8 ncube)
  std::size_t m_ground_feedbacks = 0;             ///< used in the last step
};

core::Pose pose_of(dBodyID body);

}  // namespace adam::sim::detail
