#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/files.h"
#include "core/limits.h"
#include "core/numbers.h"
#include "robot/module_rows.h"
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

// the module rows in columns as wide as their widest cell
void print_modules(const script::Loaded& loaded, std::ostream& out) {
  std::vector<std::vector<std::string>> rows = {{"index", "path", "kind", "parent", "attach"}};
  for (const auto& r : robot::module_rows(loaded.robot, loaded.paths))
    rows.push_back({r.index, r.path, r.kind, r.parent, r.attach});
  std::vector<std::size_t> widths(rows.front().size(), 0);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], row[c].size());
  for (const auto& row : rows) {
    std::string line = "   ";
    for (std::size_t c = 0; c < row.size(); ++c) {
      // the index right-aligned, the rest left-aligned; no padding after the last column
      const std::string pad(widths[c] - row[c].size(), ' ');
      line += "  " + (c == 0 ? pad + row[c] : row[c] + (c + 1 < row.size() ? pad : ""));
    }
    out << line << "\n";
  }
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
    if (options.modules) print_modules(*loaded, out);
  }
  return code;
}

}  // namespace adam::app
