#include <algorithm>
#include <filesystem>
#include <optional>
#include <ostream>

#include "app/commands.h"
#include "app/plugins.h"
#include "core/interrupt_guard.h"
#include "core/files.h"
#include "core/numbers.h"
#include "runs/robot_file.h"
#include "runs/run_lock.h"

namespace adam::app {

namespace fs = std::filesystem;

namespace {

// a dossier replaces what is at its folder: only an earlier dossier, never an input
core::Result<bool> check_dossier_folder(const std::string& dir, const std::string& target) {
  std::error_code ec;
  if (dir.empty()) return core::error_at("", 0, 0, "--out: the path is empty");
  const fs::path folder = fs::weakly_canonical(dir, ec);
  const fs::path input = fs::weakly_canonical(target, ec);
  const auto [end, rest] = std::mismatch(folder.begin(), folder.end(), input.begin(), input.end());
  if (end == folder.end())
    return core::error_at(dir, 0, 0, "--out holds " + target + ", which the dossier would replace; choose another --out");
  if (!fs::exists(folder, ec)) return true;
  const auto page = core::read_text_file((folder / "index.html").string(), 1 << 20);
  if (!fs::is_directory(folder, ec) || !page || page->find("Adam dossier") == std::string::npos)
    return core::error_at(dir, 0, 0, "exists and is not a dossier, which --out would replace; choose another --out");
  return true;
}

}  // namespace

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
  if (!dir.empty())
    if (auto checked = check_dossier_folder(dir, options.target); !checked) return fail(err, checked.diagnostics());
  // one process at a time in a run folder
  std::optional<runs::RunLock> lock;
  if (run) {
    auto locked = runs::RunLock::acquire(options.target);
    if (!locked) return fail(err, locked.diagnostics());
    lock.emplace(std::move(locked).value());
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
