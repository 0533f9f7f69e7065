// Does a gait depend on one engine? Each robot is simulated by Adam (ODE, as `adam
// simulate` does) and, exported as MJCF, in MuJoCo under Adam's control law: the same
// oscillators and servo each step, read back from the exported file's custom data, for
// the same settling and timed phases. MuJoCo runs the file as exported: its own step and
// a floor as hard as Adam's (docs/export.md). Prints one Markdown row per robot with both
// distances, their ratio, the angle between the two headings and the deepest a cube
// sank into MuJoCo's ground (mm).
// --mujoco NAME=VALUE changes one of MuJoCo's numbers after loading, to see what a result
// depends on: step=SECONDS, solref=TIMECONST (every geom's, damping ratio 1; MuJoCo's own
// default is 0.02), limit=TIMECONST (the same for every joint's limits), cone=elliptic|pyramidal,
// impratio=R, noslip=ITERATIONS.
// With --speed, each engine also runs every episode five times, one after the other, and
// the row gets the fastest as a real-time factor (simulated seconds per wall second) and
// their ratio. Adam's time is its whole episode (the world built from the robot, every
// step with its controllers and checks); MuJoCo's is mj_makeData and every step with the
// same control law, but not the parsing and compiling of the MJCF, at the settings that
// gave its distance (`--mujoco step=0.005 --mujoco solref=0.02`: at Adam's default step).
// --random N adds a random valid robot of N modules (a fixed seed per N).
//   bench_mujoco_crosscheck [--config C.toml] [--speed] [--random N]... [--mujoco NAME=VALUE]... [ROBOT.adam...]

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "core/math.h"
#include "core/numbers.h"
#include "interop/formats.h"
#include "interop/mujoco_gait.h"
#include "interop/mujoco_model.h"
#include "runs/config.h"
#include "runs/robot_file.h"
#include "sim/episode.h"
#include "support/sized_robot.h"

namespace {

using namespace adam;

using Clock = std::chrono::steady_clock;
constexpr int kTimedRepeats = 5;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

struct MujocoOverride {
  std::string name;
  double value = 0.0;
};
// empty for a name it does not know or a value it cannot take
std::optional<MujocoOverride> parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) return std::nullopt;
  MujocoOverride o{text.substr(0, eq), 0.0};
  const std::string value = text.substr(eq + 1);
  if (o.name == "cone") {
    if (value != "elliptic" && value != "pyramidal") return std::nullopt;
    o.value = value == "elliptic" ? mjCONE_ELLIPTIC : mjCONE_PYRAMIDAL;
  } else if (o.name == "impratio" || o.name == "noslip" || o.name == "solref" || o.name == "step" || o.name == "limit") {
    const auto number = core::parse_double(value);
    if (!number || !(*number > 0)) return std::nullopt;
    o.value = *number;
  } else {
    return std::nullopt;
  }
  return o;
}

void apply_overrides(mjModel* m, const std::vector<MujocoOverride>& overrides) {
  for (const MujocoOverride& o : overrides) {
    if (o.name == "cone") m->opt.cone = static_cast<int>(o.value);
    else if (o.name == "impratio") m->opt.impratio = o.value;
    else if (o.name == "noslip") m->opt.noslip_iterations = static_cast<int>(o.value);
    else if (o.name == "step") m->opt.timestep = o.value;
    else if (o.name == "limit")
      for (int j = 0; j < m->njnt; ++j) {
        m->jnt_solref[mjNREF * j] = o.value;
        m->jnt_solref[mjNREF * j + 1] = 1.0;
      }
    else if (o.name == "solref")
      for (int g = 0; g < m->ngeom; ++g) {
        m->geom_solref[mjNREF * g] = o.value;
        m->geom_solref[mjNREF * g + 1] = 1.0;
      }
  }
}

testing::MujocoGait run_mujoco(const std::string& xml, const std::vector<MujocoOverride>& overrides,
                               std::string& problem) {
  testing::MujocoModel mj(xml);
  if (!mj.ok()) {
    problem = "MuJoCo: " + mj.error();
    return {};
  }
  apply_overrides(mj.model(), overrides);
  testing::MujocoGait r = testing::run_mujoco_gait(mj.model());
  for (const auto& w : r.warnings) problem += w + "; ";
  if (!testing::mujoco_warnings().empty()) problem += "MuJoCo: " + testing::mujoco_warnings().front();
  if (!std::isfinite(r.distance)) problem += "MuJoCo: not finite";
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
  std::vector<MujocoOverride> overrides;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--config" && i + 1 < argc) config_path = argv[++i];
    else if (a == "--random" && i + 1 < argc) {
      // a module count: a whole number in [1, 200], as max_modules allows
      const auto n = core::parse_double(argv[++i]);
      if (!n || *n != std::floor(*n) || *n < 1 || *n > 200) {
        std::fprintf(stderr, "bench_mujoco_crosscheck: --random %s: not a module count in [1, 200]\n", argv[i]);
        return 2;
      }
      random_sizes.push_back(static_cast<int>(*n));
    }
    else if (a == "--speed") speed = true;
    else if (a == "--mujoco" && i + 1 < argc) {
      const auto o = parse_override(argv[++i]);
      if (!o) {
        std::fprintf(stderr, "bench_mujoco_crosscheck: --mujoco %s: not one of step=S, solref=T, limit=T, cone=elliptic|pyramidal, impratio=R, noslip=N\n", argv[i]);
        return 2;
      }
      overrides.push_back(*o);
    } else {
      robots.push_back(a);
    }
  }
  if (robots.empty() && random_sizes.empty()) {
    std::fprintf(stderr, "usage: bench_mujoco_crosscheck [--config C.toml] [--speed] [--random N]... [--mujoco NAME=VALUE]... [ROBOT.adam...]\n");
    return 2;
  }
  const auto config = runs::load_config(config_path);
  if (!config) {
    std::fputs(core::format_all(config.diagnostics()).c_str(), stderr);
    return 1;
  }
  const sim::Settings& settings = config->simulation;
  std::printf("| robot | modules | Adam (ODE) m | MuJoCo m | MuJoCo / Adam | heading difference | MuJoCo's deepest sink mm |%s notes |\n",
              speed ? " Adam x real time | MuJoCo x real time | Adam / MuJoCo speed |" : "");
  std::printf("|---|---|---|---|---|---|---|%s---|\n", speed ? "---|---|---|" : "");
  int failures = 0;
  std::vector<Subject> subjects;
  for (const auto& file : robots) {
    const auto loaded = runs::load_robot_file(file, config_path);  // built at the config's cube size and mass
    if (!loaded) {
      std::fputs(core::format_all(loaded.diagnostics()).c_str(), stderr);
      ++failures;
      continue;
    }
    subjects.push_back({file.substr(file.find_last_of('/') + 1), loaded->loaded.robot, loaded->loaded.paths});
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
    std::string notes;
    const testing::MujocoGait mj = run_mujoco(*xml, overrides, notes);
    std::string ignored;
    double mj_seconds = mj.seconds;
    for (int k = 1; speed && k < kTimedRepeats; ++k) {
      start = Clock::now();
      (void)sim::simulate(subject.robot, settings);
      adam_seconds = std::min(adam_seconds, since(start));
      mj_seconds = std::min(mj_seconds, run_mujoco(*xml, overrides, ignored).seconds);
    }
    if (adam.stop != sim::Stop::completed) notes += "Adam stopped: " + adam.reason;
    const double ax = adam.final_com.x() - adam.start_com.x();
    const double ay = adam.final_com.y() - adam.start_com.y();
    const double heading = std::abs(std::remainder(std::atan2(mj.dy, mj.dx) - std::atan2(ay, ax), 2 * core::kPi));
    std::string timing;
    if (speed) {
      const double simulated = settings.settle + settings.seconds;
      timing = " " + fixed(simulated / adam_seconds, 0) + " | " + fixed(simulated / mj_seconds, 0) + " | " +
               fixed(mj_seconds / adam_seconds, 2) + " |";
    }
    std::printf("| %s | %zu | %s | %s | %s | %s° | %s |%s %s |\n", subject.name.c_str(), subject.robot.modules.size(),
                fixed(adam.distance).c_str(), fixed(mj.distance).c_str(),
                adam.distance > 0 ? fixed(mj.distance / adam.distance, 2).c_str() : "-",
                fixed(core::rad_to_deg(heading), 0).c_str(), fixed(mj.sink * 1000, 1).c_str(), timing.c_str(), notes.c_str());
  }
  return failures == 0 ? 0 : 1;
}
