#include <algorithm>
#include <ostream>

#include "app/commands.h"
#include "core/numbers.h"
#include "runs/robot_file.h"
#include "runs/verification_json.h"
#include "script/script.h"
#include "sim/verify.h"

namespace adam::app {

namespace {

void print_verification(const std::string& name, const sim::Verification& v, double seconds, std::ostream& out) {
  const auto f = [](double x, int d = 3) { return core::format_fixed(x, d); };
  out << name << ": " << f(v.nominal) << " m in " << core::format_double(seconds) << " s (nominal"
      << (v.nominal_stop == sim::Stop::completed ? "" : std::string(", stopped: ") + sim::stop_name(v.nominal_stop))
      << ")\n";
  std::size_t width = 9;
  for (const auto& c : v.conditions) width = std::max(width, c.name.size());
  out << "  " << std::string("condition") << std::string(width - 9, ' ') << "  distance   ratio\n";
  for (const auto& c : v.conditions) {
    out << "  " << c.name << std::string(width - c.name.size(), ' ') << "  " << f(c.distance) << " m  " << f(c.ratio)
        << (c.agrees ? "" : "  disagrees") << (c.stop == sim::Stop::completed ? "" : " (stopped: " + c.reason + ")")
        << "\n";
  }
  out << sim::verdict_name(v);
  if (!v.robust) out << ": broken by " << v.broken_by;
  out << " (worst ratio " << f(v.worst_ratio) << (v.worst_condition.empty() ? "" : ", " + v.worst_condition) << ")\n";
}

}  // namespace

int run_verify(const VerifyOptions& options, std::ostream& out, std::ostream& err) {
  const auto file = runs::load_robot_file(options.robot, options.config);
  if (!file) return fail(err, file.diagnostics());
  const sim::Settings& settings = file->settings;
  const script::Loaded* loaded = &file->loaded;
  const sim::Verification v = sim::verify(loaded->robot, settings, &loaded->paths);
  if (options.json) out << runs::verification_json(loaded->robot.name, v) << "\n";
  else print_verification(loaded->robot.name, v, settings.seconds, out);
  return kExitOk;
}

}  // namespace adam::app
