#include "runs/robot_file.h"

#include "core/files.h"
#include "core/limits.h"
#include "runs/config.h"

namespace adam::runs {

core::Result<RobotFile> load_robot_file(const std::string& robot, const std::string& config,
                                        std::optional<double> seconds) {
  auto loaded_config = load_config(config);
  if (!loaded_config) return loaded_config.diagnostics();
  RobotFile f;
  f.settings = loaded_config->simulation;
  if (seconds) f.settings.seconds = *seconds;
  if (auto problems = sim::validate(f.settings); !problems.empty()) return problems;
  auto text = core::read_text_file(robot, core::kMaxScriptBytes);
  if (!text) return text.diagnostics();
  f.text = std::move(text).value();
  auto loaded = script::load(f.text, core::display_name(robot), {f.settings.cube_size, f.settings.cube_mass});
  if (!loaded) return loaded.diagnostics();
  f.loaded = std::move(loaded).value();
  return f;
}

}  // namespace adam::runs
