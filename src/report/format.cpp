#include "report/format.h"

#include <cmath>

#include "core/numbers.h"

namespace adam::report {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) seconds = 0.0;
  if (seconds < 1.0) return core::format_fixed(seconds, 2) + " s";
  if (seconds < 60.0) return core::format_fixed(seconds, 1) + " s";
  const auto whole = static_cast<std::int64_t>(std::llround(seconds));
  if (whole < 3600) return std::to_string(whole / 60) + " min " + std::to_string(whole % 60) + " s";
  const std::int64_t minutes = (whole % 3600) / 60;
  return std::to_string(whole / 3600) + " h " + (minutes < 10 ? "0" : "") + std::to_string(minutes) + " min";
}

std::string format_count(std::int64_t count) {
  const std::string digits = std::to_string(count < 0 ? -count : count);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += "\u202f";
    out += digits[i];
  }
  return count < 0 ? "-" + out : out;
}

std::string format_measure(double value, int decimals, const std::string& unit) {
  return core::format_fixed(value, decimals) + " " + unit;
}

std::string format_utc(const std::string& iso) {
  if (iso.size() != 20 || iso[10] != 'T' || iso[19] != 'Z') return iso;
  return iso.substr(0, 10) + " " + iso.substr(11, 8) + " UTC";
}

std::string format_machine(const core::Machine& m) {
  if (m.hostname.empty() && m.cpus == 0 && m.system.empty()) return "unknown";
  std::string out = m.hostname.empty() ? "unknown host" : m.hostname;
  if (m.cpus > 0) out += " \u00b7 " + std::to_string(m.cpus) + " CPUs";
  if (!m.system.empty()) out += " \u00b7 " + m.system;
  return out;
}

}  // namespace adam::report
