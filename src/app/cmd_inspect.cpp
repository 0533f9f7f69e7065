#include <filesystem>
#include <ostream>

#include "app/commands.h"
#include "app/plugins.h"
#include "core/interrupt_guard.h"
#include "core/numbers.h"
#include "runs/robot_file.h"

namespace adam::app {

namespace fs = std::filesystem;

int run_inspect(const InspectOptions& options, std::ostream& out, std::ostream& err) {
  std::error_code ec;
  const bool run = fs::is_directory(options.target, ec);
  if (!run && (options.id || options.best)) {
    err << options.target << ": error: --id and --best choose a robot of a run folder, and this is not a folder\n";
    return kExitUsage;
  }
  if (run && !options.config.empty()) {
    err << options.target << ": error: a run's robots are inspected under the run's own config; leave out --config\n";
    return kExitUsage;
  }
  report::DossierRobot robot;
  std::string dir = options.out;
  if (!run) {
    auto file = runs::load_robot_file(options.target, options.config);
    if (!file) return fail(err, file.diagnostics());
    robot.robot = file->loaded.robot;
    robot.paths = file->loaded.paths;
    robot.script = file->text;
    robot.settings = file->settings;
    robot.source = "Script " + options.target;
    if (dir.empty()) dir = "out/" + fs::path(options.target).stem().string() + "-dossier";
  }
  const auto media = media_plugin();
  if (!media) return fail(err, media.diagnostics());
  core::InterruptGuard interrupt;
  out << "inspecting " << (run ? "a robot of run " : "") << options.target << " (simulating, filming, verifying)\n"
      << std::flush;
  const auto made = run ? (*media)->make_run_dossier(options.target, options.id, dir)
                        : (*media)->make_dossier(robot, dir);
  if (core::InterruptGuard::interrupted()) {
    err << "adam: " << core::interrupt_name(core::InterruptGuard::signal_number()) << "; no dossier was written\n";
    return 128 + core::InterruptGuard::signal_number();
  }
  if (!made) return fail(err, made.diagnostics());
  err << core::format_all(made->notes);
  out << "dossier: " << made->index << " (" << core::format_fixed(static_cast<double>(made->bytes) / 1e6, 1)
      << " MB; distance " << core::format_fixed(made->distance, 3) << " m)\n";
  return kExitOk;
}

}  // namespace adam::app
