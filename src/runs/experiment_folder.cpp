#include "runs/experiment_folder.h"

#include <filesystem>

#include "core/atomic_file.h"
#include "core/files.h"
#include "core/limits.h"
#include "runs/run_files.h"

namespace adam::runs {

namespace fs = std::filesystem;

namespace {
core::Diagnostic fail(const std::string& path, const std::string& what) { return core::error_at(path, 0, 0, what); }
}  // namespace

core::Result<bool> create_experiment_folder(const std::string& dir, const Experiment& experiment) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) return fail(dir, "exists and is not a folder");
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      if (e.is_regular_file() && core::is_atomic_temp_name(e.path().filename().string())) continue;
      return fail(dir, "is not empty: continue that experiment with 'adam experiment --resume " + dir +
                           "', or choose another folder with --out");
    }
  }
  fs::create_directories(dir, ec);
  if (ec) return fail(dir, "cannot create the experiment's folder: " + ec.message());
  return core::write_file_atomic(dir + "/" + kExperimentFile, write_experiment(experiment));
}

bool is_experiment_folder(const std::string& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir + "/" + kExperimentFile, ec);
}

core::Result<Experiment> read_experiment_folder(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return fail(dir, "is not an experiment folder (no such folder)");
  const std::string path = dir + "/" + kExperimentFile;
  if (!fs::exists(path, ec))
    return fail(dir, std::string("is not an experiment folder of 'adam experiment' (no ") + kExperimentFile + ")");
  const auto text = core::read_text_file(path, core::kMaxConfigBytes);
  if (!text) return text.diagnostics();
  return parse_experiment(*text, path, dir);
}

std::string experiment_run_dir(const std::string& dir, const Variant& variant, std::uint64_t seed) {
  return dir + "/" + experiment_run(variant.folder, seed);
}

}  // namespace adam::runs
