#include <ostream>

#include "app/commands.h"
#include "core/files.h"
#include "core/limits.h"
#include "core/numbers.h"
#include "robot/stats.h"
#include "script/script.h"

namespace adam::app {

namespace {
void print_summary(const std::string& file, const script::Loaded& loaded, std::ostream& out) {
  const robot::Geometry geometry;
  const auto assembly = robot::assemble(loaded.robot, geometry);
  const auto stats = robot::compute_stats(loaded.robot, assembly, geometry);
  const auto& k = stats.modules_by_kind;
  const auto size = stats.size();
  const auto m = [](double v) { return core::format_fixed(v, 3); };
  out << file << ": robot '" << loaded.robot.name << "'\n"
      << "  modules  " << stats.modules << " (" << k[0] << " rigid, " << k[1] << " elastic, " << k[2]
      << " powered)\n"
      << "  mass     " << m(stats.mass) << " kg\n"
      << "  size     " << m(size.x()) << " x " << m(size.y()) << " x " << m(size.z()) << " m\n";
}
}  // namespace

int run_check(const CheckOptions& options, std::ostream& out, std::ostream& err) {
  int code = kExitOk;
  for (const auto& file : options.files) {
    const auto text = core::read_text_file(file, core::kMaxScriptBytes);
    if (!text) {
      err << core::format_all(text.diagnostics());
      code = kExitInvalid;
      continue;
    }
    const auto loaded = script::load(*text, core::display_name(file));
    if (!loaded) {
      err << core::format_all(loaded.diagnostics());
      code = kExitInvalid;
      continue;
    }
    print_summary(core::display_name(file), *loaded, out);
  }
  return code;
}

}  // namespace adam::app
