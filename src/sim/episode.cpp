#include "sim/episode.h"

#include <cmath>

#include "core/numbers.h"
#include "robot/assemble.h"
#include "sim/detail/ode_setup.h"
#include "sim/detail/world.h"

namespace adam::sim {

namespace {

constexpr double kMaxSpeed = 50.0;         // m/s
constexpr double kMaxDistance = 1000.0;    // m from the origin
constexpr double kStopSlack = 30.0;        // deg past a hinge's +-90 stop

struct Check {
  Stop stop = Stop::completed;
  std::string reason;
};

// the first sign that the simulation has gone wrong, if any
Check check_sane(const detail::World& w) {
  for (int i = 0; i < w.nbody(); ++i) {
    const dReal* p = dBodyGetPosition(w.body(i));
    const dReal* v = dBodyGetLinearVel(w.body(i));
    const dReal* a = dBodyGetAngularVel(w.body(i));
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(p[k]) || !std::isfinite(v[k]) || !std::isfinite(a[k]))
        return {Stop::not_finite, "the simulation produced a non-finite value"};
    const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (speed > kMaxSpeed)
      return {Stop::too_fast, "a body moved at " + core::format_fixed(speed, 1) + " m/s (limit 50 m/s)"};
    if (std::fabs(p[0]) > kMaxDistance || std::fabs(p[1]) > kMaxDistance || std::fabs(p[2]) > kMaxDistance)
      return {Stop::escaped, "a body left the 1 km box around the start"};
  }
  for (std::size_t j = 0; j < w.hinges().size(); ++j) {
    const double deg = core::rad_to_deg(std::fabs(w.hinge_angle(static_cast<int>(j))));
    if (deg > robot::kMaxAngle + kStopSlack) {
      const int m = w.hinges()[j].module;
      return {Stop::past_stops, "the hinge of module " + robot::default_name(m) + " went to " +
                                    core::format_fixed(deg, 1) + " degrees, past its 90 degree stop"};
    }
  }
  return {};
}

// the assembly turned by `deg` about the vertical through the origin
robot::Assembly turned(robot::Assembly a, double deg) {
  const core::Pose by{core::rotation_about(core::Vec3::UnitZ(), deg), core::Vec3::Zero()};
  for (auto& p : a.modules) p = by * p;
  for (auto& p : a.cubes) p = by * p;
  a.com = by.apply(a.com);
  return a;
}

// deg, farthest any hinge is past its stop now (0 when none is)
double stop_excess(const detail::World& w) {
  double out = 0;
  for (std::size_t j = 0; j < w.hinges().size(); ++j)
    out = std::max(out, core::rad_to_deg(std::fabs(w.hinge_angle(static_cast<int>(j)))) - robot::kMaxAngle);
  return out;
}

void record_frame(const detail::World& w, double t, Trajectory& out) {
  TrajectoryFrame frame;
  frame.time = t;
  frame.cubes = w.cube_poses();
  frame.com = w.com();
  out.frames.push_back(std::move(frame));
}

}  // namespace

const char* stop_name(Stop stop) {
  switch (stop) {
    case Stop::completed: return "completed";
    case Stop::not_finite: return "not_finite";
    case Stop::too_fast: return "too_fast";
    case Stop::escaped: return "escaped";
    case Stop::past_stops: return "past_stops";
  }
  return "completed";
}

EpisodeResult simulate(const robot::Robot& robot, const Settings& settings, const Recording* record,
                       Trajectory* trajectory) {
  return simulate(robot, settings, Condition{}, record, trajectory);
}

EpisodeResult simulate(const robot::Robot& robot, const Settings& nominal, const Condition& condition,
                       const Recording* record, Trajectory* trajectory) {
  detail::ensure_ode_initialized();
  detail::MessageCapture messages;
  // NOTE: QuickStep's constraint order comes from this process-global seed
  dRandSetSeed(condition.solver_seed);
  const Settings settings = apply(nominal, condition);
  const robot::Geometry geometry{settings.cube_size, settings.cube_mass};
  robot::Assembly assembly = robot::assemble(robot, geometry);
  if (condition.heading != 0) assembly = turned(assembly, condition.heading);
  detail::World world(robot, assembly, settings,
                      condition.exact_solver ? detail::Solver::exact : detail::Solver::quick);

  const long settle_steps = std::lround(settings.settle / settings.dt);
  const long total_steps = settle_steps + std::lround(settings.seconds / settings.dt);
  const bool recording = record && trajectory;
  if (recording) {
    *trajectory = Trajectory{};
    trajectory->fps = record->fps;
    trajectory->settle = settings.settle;
    trajectory->edge = settings.cube_size;
    trajectory->dt = settings.dt;
    record_frame(world, 0.0, *trajectory);
  }
  long next_frame = 1;

  EpisodeResult r;
  core::Vec3 com = world.com();
  r.max_height = com.z();
  r.start_com = com;
  // a hinge target that is not finite (a frequency near 1e308 Hz) would abort ODE
  for (const auto& h : world.hinges())
    if (h.control.kind == robot::Kind::powered && !std::isfinite(target_angle(h.control, settings.seconds))) {
      r.stop = Stop::not_finite;
      r.reason = "the hinge of module " + robot::default_name(h.module) + " would be driven to a non-finite angle";
      break;
    }
  for (long k = 0; k < total_steps && r.stop == Stop::completed; ++k) {
    world.step_controlled(static_cast<double>(k) * settings.dt);
    const double t = static_cast<double>(k + 1) * settings.dt;
    r.steps = k + 1;
    r.max_sink = std::max(r.max_sink, world.ground_depth());
    const Check c = check_sane(world);
    if (c.stop != Stop::completed) {
      r.stop = c.stop;
      r.reason = c.reason + " at t = " + core::format_fixed(t, 3) + " s";
      break;
    }
    r.max_stop_excess = std::max(r.max_stop_excess, stop_excess(world));
    const core::Vec3 now = world.com();
    if (k + 1 > settle_steps) r.path_length += std::hypot(now.x() - com.x(), now.y() - com.y());
    if (k + 1 == settle_steps) r.start_com = now;
    r.max_height = std::max(r.max_height, now.z());
    com = now;
    if (recording && t + 1e-9 >= static_cast<double>(next_frame) / record->fps) {
      record_frame(world, t, *trajectory);
      ++next_frame;
    }
  }
  r.final_com = com;
  r.seconds = static_cast<double>(std::max(0L, r.steps - settle_steps)) * settings.dt;
  r.distance = std::hypot(com.x() - r.start_com.x(), com.y() - r.start_com.y());
  r.mean_speed = r.seconds > 0 ? r.distance / r.seconds : 0.0;
  r.fitness = r.stop == Stop::completed ? r.distance : 0.0;
  r.engine_messages = messages.count();
  r.engine_message_samples = messages.messages();
  return r;
}

}  // namespace adam::sim
