#include "sim/episode.h"

#include <algorithm>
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
Check check_sane(const detail::World& w, const std::vector<std::string>& modules) {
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
      return {Stop::past_stops, "the hinge of module " + modules[static_cast<std::size_t>(m)] + " went to " +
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

// the given paths when there is one per module, else m0, m1, ...
std::vector<std::string> module_names(const robot::Robot& robot, const std::vector<std::string>* names) {
  if (names && names->size() == robot.modules.size()) return *names;
  std::vector<std::string> out;
  for (std::size_t m = 0; m < robot.modules.size(); ++m) out.push_back(robot::default_name(static_cast<int>(m)));
  return out;
}

void record_frame(const detail::World& w, double t, double edge, Trajectory& out) {
  TrajectoryFrame f;
  f.time = t;
  f.cubes = w.cube_poses();
  f.com = w.com();
  for (std::size_t j = 0; j < w.hinges().size(); ++j) {
    const detail::Hinge& h = w.hinges()[j];
    f.hinges.push_back({core::rad_to_deg(w.hinge_angle(static_cast<int>(j))), core::rad_to_deg(h.target),
                        core::rad_to_deg(w.hinge_rate(static_cast<int>(j))), h.torque, h.positive_work});
  }
  // no step has run at the first frame: nothing has pushed yet
  if (t > 0) f.ground_contacts = w.ground_contacts();
  for (const auto& cube : f.cubes)
    for (const auto& p : robot::cube_corners(cube, edge)) f.penetration = std::max(f.penetration, -p.z());
  out.frames.push_back(std::move(f));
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

long frame_stride(double fps, double dt) { return std::max(1L, std::lround(1.0 / (fps * dt))); }

double recorded_fps(double fps, double dt) { return 1.0 / (static_cast<double>(frame_stride(fps, dt)) * dt); }

EpisodeResult simulate(const robot::Robot& robot, const Settings& settings, const Recording* record,
                       Trajectory* trajectory, const std::vector<std::string>* names) {
  return simulate(robot, settings, Condition{}, record, trajectory, names);
}

EpisodeResult simulate(const robot::Robot& robot, const Settings& nominal, const Condition& condition,
                       const Recording* record, Trajectory* trajectory, const std::vector<std::string>* names) {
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
  const std::vector<std::string> modules = module_names(robot, names);
  const bool recording = record && trajectory;
  const long stride = recording ? frame_stride(record->fps, settings.dt) : 1;
  if (recording) {
    *trajectory = Trajectory{};
    trajectory->fps = recorded_fps(record->fps, settings.dt);
    trajectory->settle = settings.settle;
    trajectory->edge = settings.cube_size;
    trajectory->dt = settings.dt;
    trajectory->gravity = settings.gravity;
    trajectory->total_mass = world.total_mass();
    trajectory->modules = modules;
    for (const auto& h : world.hinges()) trajectory->hinge_modules.push_back(h.module);
    record_frame(world, 0.0, settings.cube_size, *trajectory);
  }

  EpisodeResult r;
  core::Vec3 com = world.com();
  r.max_height = com.z();
  r.start_com = com;
  // a hinge target that is not finite (a frequency near 1e308 Hz) would abort ODE
  for (const auto& h : world.hinges())
    if (h.control.kind == robot::Kind::powered && !std::isfinite(target_angle(h.control, settings.seconds))) {
      r.stop = Stop::not_finite;
      r.reason = "the hinge of module " + modules[static_cast<std::size_t>(h.module)] +
                 " would be driven to a non-finite angle";
      break;
    }
  for (long k = 0; k < total_steps && r.stop == Stop::completed; ++k) {
    world.step_controlled(static_cast<double>(k) * settings.dt);
    const double t = static_cast<double>(k + 1) * settings.dt;
    r.steps = k + 1;
    r.max_sink = std::max(r.max_sink, world.ground_depth());
    const Check c = check_sane(world, modules);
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
    if (recording && (k + 1) % stride == 0) record_frame(world, t, settings.cube_size, *trajectory);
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
