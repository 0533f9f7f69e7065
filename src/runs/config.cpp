#include "runs/config.h"

#include <toml++/toml.h>

#include <cmath>
#include <map>
#include <sstream>

#include "core/files.h"
#include "core/limits.h"
#include "core/numbers.h"

namespace adam::runs {

namespace {

std::string describe(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::floating_point: return "number " + core::format_double(*node.value<double>());
    case toml::node_type::integer: return "number " + std::to_string(*node.value<std::int64_t>());
    default: return "a date or time";
  }
}

class Reader {
 public:
  explicit Reader(const std::string& file) : m_file(file) {}

  void error(const toml::node& at, std::string message) { m_diags.push_back(at_node(at, std::move(message))); }

  core::Diagnostic at_node(const toml::node& at, std::string message) const {
    const auto& src = at.source().begin;
    return core::error_at(m_file, static_cast<int>(src.line), static_cast<int>(src.column), std::move(message));
  }

  // a number (a whole one when asked) in [min, max]; an error at the value otherwise
  bool number(const toml::node& node, const std::string& key, double min, double max, bool integer, double& out) {
    const std::string range = "[" + core::format_double(min) + ", " + core::format_double(max) + "]";
    if (integer && !node.is_integer()) {
      error(node, key + ": expected a whole number in " + range + ", found " + describe(node));
      return false;
    }
    if (!node.is_number()) {
      error(node, key + ": expected a number in " + range + ", found " + describe(node));
      return false;
    }
    const double v = node.is_integer() ? static_cast<double>(*node.value<std::int64_t>()) : *node.value<double>();
    if (!(std::isfinite(v) && v >= min && v <= max)) {
      error(node, key + ": value " + core::format_double(v) + " outside " + range);
      return false;
    }
    out = v;
    return true;
  }

  void simulation(const toml::table& table, sim::Settings& s) {
    for (const auto& [k, node] : table) {
      const std::string key(k.str());
      const sim::SettingField* field = nullptr;
      for (const auto& f : sim::setting_fields())
        if (key == f.key) field = &f;
      if (!field) {
        std::string known;
        for (const auto& f : sim::setting_fields()) known += (known.empty() ? "" : ", ") + std::string(f.key);
        error(node, "unknown key 'simulation." + key + "' (known: " + known + ")");
        continue;
      }
      double v = 0;
      if (number(node, "simulation." + key, field->min, field->max, field->integer, v)) sim::set(s, *field, v);
    }
  }

  // values are only type-checked here; evo::validate checks the ranges afterwards and
  // its messages are put back at the keys' positions
  void evolution(const toml::table& table, const std::string& prefix, evo::Config& c) {
    for (const auto& [k, node] : table) {
      const std::string path = prefix + std::string(k.str());
      if (node.is_table() && (path == "mutation" || path == "genes")) {
        evolution(*node.as_table(), path + ".", c);
        continue;
      }
      const evo::ConfigField* key = nullptr;
      for (const auto& f : evo::config_fields())
        if (path == f.key) key = &f;
      if (!key) {
        error(node, "unknown key 'evolution." + path + "' (known: " + known_evolution_keys(prefix) + ")");
        continue;
      }
      double v = 0;
      if (!number(node, "evolution." + path, -1e300, 1e300, key->integer, v)) continue;
      if (key->integer && std::fabs(v) > 1e9) v = std::copysign(1e9, v);  // out of every range; validate says so
      evo::set(c, *key, v);
      m_positions[path] = &node;
    }
  }

  void check_evolution(const evo::Config& c) {
    for (const auto& d : evo::validate(c)) {
      // "mutation.angle_sigma 1.5 outside [0, 1]" -> at that key, in the file's words
      const auto space = d.message.find(' ');
      const std::string field = d.message.substr(0, space);
      std::string message = "evolution." + field + ": value" + d.message.substr(space);
      const auto at = m_positions.find(field);
      if (at != m_positions.end()) m_diags.push_back(at_node(*at->second, std::move(message)));
      else m_diags.push_back(core::error_at(m_file, 0, 0, std::move(message)));
    }
  }

  void root(const toml::table& table, RunConfig& config) {
    for (const auto& [k, node] : table) {
      const std::string key(k.str());
      if (key == "seed") {
        double v = 0;
        if (number(node, "seed", 0, 9.2e18, true, v)) config.seed = static_cast<std::uint64_t>(*node.value<std::int64_t>());
      } else if (key == "simulation" || key == "evolution") {
        const auto* t = node.as_table();
        if (!t) error(node, "'" + key + "' must be a table ([" + key + "])");
        else if (key == "simulation") simulation(*t, config.simulation);
        else evolution(*t, "", config.evolution);
      } else {
        error(node, "unknown key '" + key + "' (known: seed, [evolution], [simulation])");
      }
    }
  }

  core::Diagnostics& diagnostics() { return m_diags; }

 private:
  static std::string known_evolution_keys(const std::string& prefix) {
    std::string s;
    for (const auto& f : evo::config_fields()) {
      const std::string path = f.key;
      if (path.rfind(prefix, 0) != 0) continue;
      const std::string rest = path.substr(prefix.size());
      if (rest.find('.') != std::string::npos) continue;
      s += (s.empty() ? "" : ", ") + rest;
    }
    return prefix.empty() ? s + ", [evolution.mutation], [evolution.genes]" : s;
  }

  const std::string& m_file;
  core::Diagnostics m_diags;
  std::map<std::string, const toml::node*> m_positions;  ///< evolution key path -> its value
};

std::string toml_number(double v, bool integer) {
  if (integer) return std::to_string(static_cast<long long>(v));
  std::string s = core::format_double(v);
  // a TOML float needs a fraction or an exponent
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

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
  Reader reader(file);
  reader.root(table, config);
  config.evolution.geometry = {config.simulation.cube_size, config.simulation.cube_mass};
  if (reader.diagnostics().empty()) reader.check_evolution(config.evolution);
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

}  // namespace adam::runs
