#include "script/script.h"

namespace adam::script {

core::Result<Loaded> load(std::string_view text, const std::string& file, const robot::Geometry& geometry,
                          const robot::Limits& limits) {
  core::Diagnostics diagnostics;
  Document doc = parse(text, file, diagnostics);
  if (!diagnostics.empty()) return diagnostics;
  auto built = build(doc, file, geometry, limits);
  if (!built) return built.diagnostics();
  return Loaded{std::move(doc), std::move(built->robot), std::move(built->paths)};
}

core::Result<std::string> format(std::string_view text, const std::string& file) {
  auto loaded = load(text, file);
  if (!loaded) return loaded.diagnostics();
  return print(loaded->document);
}

}  // namespace adam::script
