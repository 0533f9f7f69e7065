#include "runs/baselines.h"

#include "script/script.h"

namespace adam::runs {

core::Result<std::vector<Baseline>> load_baselines(const robot::Geometry& geometry) {
  std::vector<Baseline> out;
  for (const auto& file : embedded_baselines()) {
    auto loaded = script::load(file.text, std::string(file.name), geometry);
    if (!loaded) return loaded.diagnostics();
    out.push_back({loaded->robot.name, std::string(file.text), loaded->robot});
  }
  return out;
}

}  // namespace adam::runs
