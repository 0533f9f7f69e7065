// Does a gait depend on one engine? Each robot is simulated by Adam (ODE, as `adam
// simulate` does) and, exported as MJCF, in MuJoCo under Adam's control law: the same
// oscillators and servo each step, read back from the exported file's custom data, for
// the same settling and timed phases. Prints one Markdown row per robot with both
// distances and their ratio.
// With --speed, each engine also runs every episode five times, one after the other, and the row gets the
// fastest as a real-time factor (simulated seconds per wall second) and their ratio: the
// peer benchmark at matched step. Adam's time is its whole episode (the world built from
// the robot, every step with its controllers and checks); MuJoCo's is mj_makeData and
// every step with the same control law, but not the parsing and compiling of the MJCF.
// --random N adds a random valid robot of N modules (a fixed seed per N).
//   bench_mujoco_crosscheck [--config C.toml] [--speed] [--random N]... [ROBOT.adam...]

#include <mujoco/mujoco.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "core/files.h"
#include "core/limits.h"
#include "core/numbers.h"
#include "interop/formats.h"
#include "interop/servo.h"
#include "runs/config.h"
#include "script/script.h"
#include "sim/controller.h"
#include "sim/episode.h"
#include "support/sized_robot.h"

namespace {

using namespace adam;

std::vector<std::string> g_warnings;
using Clock = std::chrono::steady_clock;
constexpr int kTimedRepeats = 5;

struct MujocoRun {
  double distance = 0.0;  ///< m, horizontal COM displacement over the timed phase
  double dx = 0.0, dy = 0.0;
  double seconds = 0.0;   ///< wall time of the episode's data and steps
  std::string problem;    ///< why the run is not to be trusted, if it is not
};

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::vector<double> numeric(const mjModel* m, const std::string& name) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name.c_str());
  if (id < 0) return {};
  const mjtNum* d = m->numeric_data + m->numeric_adr[id];
  return {d, d + m->numeric_size[id]};
}

mjModel* load(const std::string& xml, std::string& error) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  mj_makeEmptyFileVFS(vfs.get(), "robot.xml", static_cast<int>(xml.size()));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "robot.xml")], xml.data(), xml.size());
  char buf[1024] = "";
  mjModel* m = mj_loadXML("robot.xml", vfs.get(), buf, sizeof buf);
  mj_deleteVFS(vfs.get());
  error = buf;
  return m;
}

// the root body's subtree is the whole robot
void com(const mjModel* m, mjData* d, double& x, double& y) {
  mj_kinematics(m, d);
  mj_comPos(m, d);
  x = d->subtree_com[3];
  y = d->subtree_com[4];
}

// Adam's control law in MuJoCo, everything it needs read from the model
MujocoRun run_mujoco(const std::string& xml) {
  MujocoRun r;
  g_warnings.clear();
  std::string error;
  mjModel* m = load(xml, error);
  if (!m) {
    r.problem = "MuJoCo: " + error;
    return r;
  }
  const auto start = Clock::now();
  mjData* d = mj_makeData(m);
  const auto phases = numeric(m, "phases");
  const auto s = numeric(m, "servo");
  const interop::ServoActuator servo{s[0], s[1], s[2], s[3]};
  std::vector<sim::HingeControl> control(static_cast<std::size_t>(m->nu));
  std::vector<int> qadr(static_cast<std::size_t>(m->nu));
  std::vector<int> vadr(static_cast<std::size_t>(m->nu));
  for (int a = 0; a < m->nu; ++a) {
    const auto o = numeric(m, std::string("oscillator/") + mj_id2name(m, mjOBJ_ACTUATOR, a));
    control[static_cast<std::size_t>(a)] = {robot::Kind::powered, o[3], o[0], o[1], o[2]};
    qadr[static_cast<std::size_t>(a)] = m->jnt_qposadr[m->actuator_trnid[2 * a]];
    vadr[static_cast<std::size_t>(a)] = m->jnt_dofadr[m->actuator_trnid[2 * a]];
  }
  const double dt = m->opt.timestep;
  const long settle_steps = std::lround(phases[0] / dt);
  const long total_steps = settle_steps + std::lround(phases[1] / dt);
  double x0 = 0, y0 = 0;
  if (settle_steps == 0) com(m, d, x0, y0);
  for (long k = 0; k < total_steps; ++k) {
    const double tau = static_cast<double>(k) * dt - phases[0];
    for (int a = 0; a < m->nu; ++a) {
      const auto i = static_cast<std::size_t>(a);
      d->ctrl[a] = interop::servo_ctrl(servo, sim::target_angle(control[i], tau), d->qpos[qadr[i]], d->qvel[vadr[i]]);
    }
    mj_step(m, d);
    if (k + 1 == settle_steps) com(m, d, x0, y0);
  }
  double x1 = 0, y1 = 0;
  com(m, d, x1, y1);
  r.seconds = since(start);
  r.dx = x1 - x0;
  r.dy = y1 - y0;
  r.distance = std::hypot(r.dx, r.dy);
  for (int i = 0; i < mjNWARNING; ++i)
    if (d->warning[i].number > 0) r.problem += "MuJoCo warning " + std::to_string(i) + " x" + std::to_string(d->warning[i].number) + "; ";
  if (!g_warnings.empty()) r.problem += "MuJoCo: " + g_warnings.front();
  if (!std::isfinite(r.distance)) r.problem += "MuJoCo: not finite";
  mj_deleteData(d);
  mj_deleteModel(m);
  return r;
}

std::string fixed(double v, int decimals = 3) { return core::format_fixed(v, decimals); }

struct Subject {
  std::string name;
  robot::Robot robot;
  std::vector<std::string> paths;
};

}  // namespace

int main(int argc, char** argv) {
  std::string config_path;
  std::vector<std::string> robots;
  std::vector<int> random_sizes;
  bool speed = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--config" && i + 1 < argc) config_path = argv[++i];
    else if (a == "--random" && i + 1 < argc) random_sizes.push_back(std::atoi(argv[++i]));
    else if (a == "--speed") speed = true;
    else robots.push_back(a);
  }
  if (robots.empty() && random_sizes.empty()) {
    std::fprintf(stderr, "usage: bench_mujoco_crosscheck [--config C.toml] [--speed] [--random N]... [ROBOT.adam...]\n");
    return 2;
  }
  mju_user_warning = [](const char* text) { g_warnings.emplace_back(text); };
  const auto config = runs::load_config(config_path);
  if (!config) {
    std::fputs(core::format_all(config.diagnostics()).c_str(), stderr);
    return 1;
  }
  const sim::Settings& settings = config->simulation;
  std::printf("| robot | modules | Adam (ODE) m | MuJoCo m | MuJoCo / Adam | heading difference |%s notes |\n",
              speed ? " Adam x real time | MuJoCo x real time | Adam / MuJoCo speed |" : "");
  std::printf("|---|---|---|---|---|---|%s---|\n", speed ? "---|---|---|" : "");
  int failures = 0;
  std::vector<Subject> subjects;
  for (const auto& file : robots) {
    const auto text = core::read_text_file(file, core::kMaxScriptBytes);
    auto loaded = text ? script::load(*text, file, {settings.cube_size, settings.cube_mass})
                       : core::Result<script::Loaded>(text.diagnostics());
    if (!loaded) {
      std::fputs(core::format_all(loaded.diagnostics()).c_str(), stderr);
      ++failures;
      continue;
    }
    subjects.push_back({file.substr(file.find_last_of('/') + 1), loaded->robot, loaded->paths});
  }
  for (const int n : random_sizes)
    subjects.push_back({"random, " + std::to_string(n) + " modules", testing::sized_robot(n), {}});
  for (const Subject& subject : subjects) {
    const std::vector<std::string> paths = subject.paths.empty() ? robot::default_names(subject.robot) : subject.paths;
    const auto xml = interop::export_robot(interop::Format::mjcf, subject.robot, paths, settings);
    if (!xml) {
      std::fputs(core::format_all(xml.diagnostics()).c_str(), stderr);
      ++failures;
      continue;
    }
    auto start = Clock::now();
    const sim::EpisodeResult adam = sim::simulate(subject.robot, settings);
    double adam_seconds = since(start);
    MujocoRun mj = run_mujoco(*xml);
    for (int k = 1; speed && k < kTimedRepeats; ++k) {
      start = Clock::now();
      (void)sim::simulate(subject.robot, settings);
      adam_seconds = std::min(adam_seconds, since(start));
      mj.seconds = std::min(mj.seconds, run_mujoco(*xml).seconds);
    }
    std::string notes = mj.problem;
    if (adam.stop != sim::Stop::completed) notes += "Adam stopped: " + adam.reason;
    const double ax = adam.final_com.x() - adam.start_com.x();
    const double ay = adam.final_com.y() - adam.start_com.y();
    const double heading = std::abs(std::remainder(std::atan2(mj.dy, mj.dx) - std::atan2(ay, ax), 2 * core::kPi));
    std::string timing;
    if (speed) {
      const double simulated = settings.settle + settings.seconds;
      timing = " " + fixed(simulated / adam_seconds, 0) + " | " + fixed(simulated / mj.seconds, 0) + " | " +
               fixed(mj.seconds / adam_seconds, 2) + " |";
    }
    std::printf("| %s | %zu | %s | %s | %s | %s° |%s %s |\n", subject.name.c_str(), subject.robot.modules.size(),
                fixed(adam.distance).c_str(), fixed(mj.distance).c_str(),
                adam.distance > 0 ? fixed(mj.distance / adam.distance, 2).c_str() : "-",
                fixed(core::rad_to_deg(heading), 0).c_str(), timing.c_str(), notes.c_str());
  }
  return failures == 0 ? 0 : 1;
}
