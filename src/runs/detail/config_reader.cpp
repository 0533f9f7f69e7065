#include "runs/detail/config_reader.h"

#include <cmath>

#include "core/numbers.h"

namespace adam::runs::detail {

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

void ConfigReader::error(const toml::node& at, std::string message) { m_diags.push_back(at_node(at, std::move(message))); }

core::Diagnostic ConfigReader::at_node(const toml::node& at, std::string message) const {
  const auto& src = at.source().begin;
  return core::error_at(m_file, static_cast<int>(src.line), static_cast<int>(src.column), std::move(message));
}

// a number (a whole one when asked) in [min, max]; an error at the value otherwise
bool ConfigReader::number(const toml::node& node, const std::string& key, double min, double max, bool integer,
                          double& out) {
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

void ConfigReader::simulation(const toml::table& table, sim::Settings& s) {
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
    if (number(node, "simulation." + key, field->min, field->max, field->integer, v)) {
      sim::set(s, *field, v);
      m_keys.push_back("simulation." + key);
    }
  }
}

// values are only type-checked here; evo::validate checks the ranges afterwards and
// its messages are put back at the keys' positions
void ConfigReader::evolution(const toml::table& table, const std::string& prefix, evo::Config& c) {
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
    m_keys.push_back("evolution." + path);
  }
}

void ConfigReader::read(const toml::table& table, RunConfig& config, const std::set<std::string>& others,
                        bool seed_allowed) {
  for (const auto& [k, node] : table) {
    const std::string key(k.str());
    if (others.count(key)) continue;
    if (key == "seed" && seed_allowed) {
      double v = 0;
      if (number(node, "seed", 0, 9.2e18, true, v)) {
        config.seed = static_cast<std::uint64_t>(*node.value<std::int64_t>());
        m_keys.push_back("seed");
      }
    } else if (key == "seed") {
      error(node, "seed: each run's seed comes from the experiment's 'seeds'");
    } else if (key == "simulation" || key == "evolution") {
      const auto* t = node.as_table();
      if (!t) error(node, "'" + key + "' must be a table ([" + key + "])");
      else if (key == "simulation") simulation(*t, config.simulation);
      else evolution(*t, "", config.evolution);
    } else {
      std::string known;
      for (const auto& o : others) known += o + ", ";
      if (seed_allowed) known += "seed, ";
      error(node, "unknown key '" + key + "' (known: " + known + "[evolution], [simulation])");
    }
  }
}

void ConfigReader::check(RunConfig& config) {
  config.evolution.geometry = {config.simulation.cube_size, config.simulation.cube_mass};
  if (!m_diags.empty()) return;
  for (const auto& d : evo::validate(config.evolution)) {
    // "mutation.angle_sigma 1.5 outside [0, 1]" -> at that key, in the file's words
    const auto space = d.message.find(' ');
    const std::string field = d.message.substr(0, space);
    std::string message = "evolution." + field + ": value" + d.message.substr(space);
    const auto at = m_positions.find(field);
    if (at != m_positions.end()) m_diags.push_back(at_node(*at->second, std::move(message)));
    else m_diags.push_back(core::error_at(m_file, 0, 0, std::move(message)));
  }
}

std::string ConfigReader::known_evolution_keys(const std::string& prefix) {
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

}  // namespace adam::runs::detail
