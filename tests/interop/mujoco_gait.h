#pragma once
// Adam's gait in MuJoCo: an exported MJCF model run under Adam's control law, everything
// read from the file's custom data (the oscillators, the servo, the settling and timed
// phases), as docs/export.md describes.

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "interop/servo.h"
#include "sim/controller.h"

namespace adam::testing {

struct MujocoGait {
  double distance = 0.0;  ///< m, horizontal displacement of the centre of mass over the timed phase
  double dx = 0.0, dy = 0.0;
  double sink = 0.0;      ///< m, the deepest a cube went into the ground
  double seconds = 0.0;   ///< wall time of the episode's data and steps
  std::vector<std::string> warnings;  ///< mjData's warning counters that went up
};

/// The numbers of the custom numeric `name`; empty if the model has none.
inline std::vector<double> mujoco_numeric(const mjModel* m, const std::string& name) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name.c_str());
  if (id < 0) return {};
  const mjtNum* d = m->numeric_data + m->numeric_adr[id];
  return {d, d + m->numeric_size[id]};
}

/// The whole robot's centre of mass, x and y (the root body's subtree is the robot).
inline void mujoco_com(const mjModel* m, mjData* d, double& x, double& y) {
  mj_kinematics(m, d);
  mj_comPos(m, d);
  x = d->subtree_com[3];
  y = d->subtree_com[4];
}

/// One episode of the gait in `m`, on fresh data, at the model's own step.
inline MujocoGait run_mujoco_gait(const mjModel* m) {
  MujocoGait r;
  const auto start = std::chrono::steady_clock::now();
  mjData* d = mj_makeData(m);
  const auto phases = mujoco_numeric(m, "phases");
  const auto s = mujoco_numeric(m, "servo");
  const interop::ServoActuator servo{s[0], s[1], s[2], s[3]};
  const auto nu = static_cast<std::size_t>(m->nu);
  std::vector<sim::HingeControl> control(nu);
  std::vector<int> qadr(nu), vadr(nu);
  for (std::size_t a = 0; a < nu; ++a) {
    const auto o = mujoco_numeric(m, std::string("oscillator/") + mj_id2name(m, mjOBJ_ACTUATOR, static_cast<int>(a)));
    control[a] = {robot::Kind::powered, o[3], o[0], o[1], o[2]};
    qadr[a] = m->jnt_qposadr[m->actuator_trnid[2 * a]];
    vadr[a] = m->jnt_dofadr[m->actuator_trnid[2 * a]];
  }
  const int ground = mj_name2id(m, mjOBJ_GEOM, "ground");
  const double dt = m->opt.timestep;
  const long settle_steps = std::lround(phases[0] / dt);
  const long total_steps = settle_steps + std::lround(phases[1] / dt);
  double x0 = 0, y0 = 0;
  if (settle_steps == 0) mujoco_com(m, d, x0, y0);
  for (long k = 0; k < total_steps; ++k) {
    const double tau = static_cast<double>(k) * dt - phases[0];
    for (std::size_t a = 0; a < nu; ++a)
      d->ctrl[a] = interop::servo_ctrl(servo, sim::target_angle(control[a], tau), d->qpos[qadr[a]], d->qvel[vadr[a]]);
    mj_step(m, d);
    for (int c = 0; c < d->ncon; ++c)
      if (d->contact[c].geom1 == ground || d->contact[c].geom2 == ground) r.sink = std::max(r.sink, -d->contact[c].dist);
    if (k + 1 == settle_steps) mujoco_com(m, d, x0, y0);
  }
  double x1 = 0, y1 = 0;
  mujoco_com(m, d, x1, y1);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.dx = x1 - x0;
  r.dy = y1 - y0;
  r.distance = std::hypot(r.dx, r.dy);
  for (int i = 0; i < mjNWARNING; ++i)
    if (d->warning[i].number > 0) r.warnings.push_back("MuJoCo warning " + std::to_string(i) + " x" + std::to_string(d->warning[i].number));
  mj_deleteData(d);
  return r;
}

}  // namespace adam::testing
