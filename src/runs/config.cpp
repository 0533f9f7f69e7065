#include "runs/config.h"

#include <toml++/toml.h>

#include <sstream>

#include "core/files.h"
#include "core/limits.h"
#include "core/numbers.h"
#include "runs/detail/config_reader.h"

namespace adam::runs {

std::string toml_number(double v, bool integer) {
  if (integer) return std::to_string(static_cast<long long>(v));
  std::string s = core::format_double(v);
  // a TOML float needs a fraction or an exponent
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

core::Result<RunConfig> parse_config(std::string_view text, const std::string& file) {
  RunConfig config;
  toml::table table;
  try {
    table = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source().begin;
    return core::error_at(file, static_cast<int>(src.line), static_cast<int>(src.column),
                          std::string(e.description()));
  }
  detail::ConfigReader reader(file);
  reader.read(table, config);
  reader.check(config);
  if (!reader.diagnostics().empty()) return reader.diagnostics();
  return config;
}

core::Result<RunConfig> load_config(const std::string& path) {
  if (path.empty()) return RunConfig{};
  const auto text = core::read_text_file(path, core::kMaxConfigBytes);
  if (!text) return text.diagnostics();
  return parse_config(*text, path);
}

std::string write_config(const RunConfig& config) {
  std::ostringstream out;
  const auto line = [&](const std::string& key, const std::string& value, const std::string& doc,
                        const std::string& unit) {
    out << key << " = " << value << "  # " << doc << (unit.empty() ? "" : " (" + unit + ")") << "\n";
  };
  out << "seed = " << config.seed << "  # of every random draw in the run\n";
  // a TOML table's own keys come before its sub-tables
  for (const std::string section : {"", "mutation.", "genes."}) {
    out << "\n[evolution" << (section.empty() ? "" : "." + section.substr(0, section.size() - 1)) << "]\n";
    for (const auto& f : evo::config_fields()) {
      const std::string key = f.key;
      const auto dot = key.find('.');
      if (section.empty() ? dot != std::string::npos : key.rfind(section, 0) != 0) continue;
      line(key.substr(section.size()), toml_number(evo::get(config.evolution, f), f.integer), f.doc, f.unit);
    }
  }
  out << "\n[simulation]\n";
  for (const auto& f : sim::setting_fields())
    line(f.key, toml_number(sim::get(config.simulation, f), f.integer), f.doc, f.unit);
  return out.str();
}

std::vector<std::string> config_differences(const RunConfig& before, const RunConfig& after) {
  std::vector<std::string> out;
  if (before.seed != after.seed)
    out.push_back("seed " + std::to_string(before.seed) + " -> " + std::to_string(after.seed));
  for (const auto& f : evo::config_fields()) {
    const std::string key = f.key;
    if (key == "workers" || key == "worker_time_limit") continue;
    const double a = evo::get(before.evolution, f), b = evo::get(after.evolution, f);
    if (a != b) out.push_back("evolution." + key + " " + evo::format_value(f, a) + " -> " + evo::format_value(f, b));
  }
  for (const auto& f : sim::setting_fields()) {
    const double a = sim::get(before.simulation, f), b = sim::get(after.simulation, f);
    if (a != b)
      out.push_back(std::string("simulation.") + f.key + " " + core::format_double(a) + " -> " + core::format_double(b));
  }
  return out;
}

std::vector<ConfigValue> config_values(const RunConfig& config) {
  std::vector<ConfigValue> values;
  for (const auto& f : evo::config_fields())
    values.push_back({"evolution." + std::string(f.key), evo::get(config.evolution, f), f.integer});
  for (const auto& f : sim::setting_fields())
    values.push_back({"simulation." + std::string(f.key), sim::get(config.simulation, f), f.integer});
  return values;
}

std::vector<std::string> differing_keys(const RunConfig& a, const RunConfig& b) {
  const auto va = config_values(a);
  const auto vb = config_values(b);
  std::vector<std::string> keys;
  for (std::size_t i = 0; i < va.size(); ++i)
    if (va[i].value != vb[i].value) keys.push_back(va[i].key);
  return keys;
}

}  // namespace adam::runs
