#include <ostream>
#include <utility>
#include <vector>

#include "app/commands.h"
#include "core/atomic_file.h"
#include "core/outputs.h"
#include "interop/formats.h"
#include "runs/robot_file.h"
#include "script/script.h"

namespace adam::app {

int run_export(const ExportOptions& options, std::ostream& out, std::ostream& err) {
  // what to write where, the format of --out from its extension
  std::vector<std::pair<interop::Format, std::string>> outputs;
  if (!options.mjcf.empty()) outputs.emplace_back(interop::Format::mjcf, options.mjcf);
  if (!options.urdf.empty()) outputs.emplace_back(interop::Format::urdf, options.urdf);
  if (!options.out.empty()) {
    const auto format = interop::format_from_path(options.out);
    if (!format) {
      err << "adam export: cannot tell the format of '" << options.out
          << "' from its extension: expected .xml or .mjcf (MJCF) or .urdf (URDF), or use --mjcf or --urdf\n";
      return kExitUsage;
    }
    outputs.emplace_back(*format, options.out);
  }
  if (outputs.empty()) {
    err << "adam export: nothing to write: give --mjcf F.xml, --urdf F.urdf or --out F\n";
    return kExitUsage;
  }

  std::vector<core::Output> checked_outputs;
  for (const auto& [format, path] : outputs) checked_outputs.push_back({"output", path, {}});
  if (auto checked = core::check_outputs({options.robot, options.config}, checked_outputs); !checked) {
    err << core::format_all(checked.diagnostics());
    return kExitInvalid;
  }
  const auto file = runs::load_robot_file(options.robot, options.config);
  if (!file) return fail(err, file.diagnostics());
  const sim::Settings& settings = file->settings;
  const script::Loaded* loaded = &file->loaded;

  // every text made before any file is written
  std::vector<std::string> texts;
  for (const auto& [format, path] : outputs) {
    auto made = interop::export_robot(format, loaded->robot, loaded->paths, settings);
    if (!made) return fail(err, made.diagnostics());
    texts.push_back(std::move(made).value());
  }
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const auto& [format, path] = outputs[i];
    const auto written = core::write_file_atomic(path, texts[i]);
    if (!written) return fail(err, written.diagnostics());
    out << loaded->robot.name << ": " << interop::format_name(format) << " written to " << path << "\n";
  }
  return kExitOk;
}

}  // namespace adam::app
