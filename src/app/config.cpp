#include "app/config.h"

#include <toml++/toml.h>

#include <cmath>
#include <sstream>

#include "app/files.h"
#include "core/numbers.h"

namespace adam::app {

namespace {

class Reader {
 public:
  Reader(const std::string& file) : m_file(file) {}

  void error(const toml::node& at, std::string message) {
    const auto& src = at.source().begin;
    m_diags.push_back(core::error_at(m_file, static_cast<int>(src.line), static_cast<int>(src.column), std::move(message)));
  }

  // a number in [min, max] (an integer when asked), or an error at the value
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
        error(node, "unknown key 'simulation." + key + "' (known: " + known_simulation_keys() + ")");
        continue;
      }
      double v = 0;
      if (number(node, "simulation." + key, field->min, field->max, field->integer, v)) sim::set(s, *field, v);
    }
  }

  void root(const toml::table& table, RunConfig& config) {
    for (const auto& [k, node] : table) {
      const std::string key(k.str());
      if (key == "seed") {
        double v = 0;
        if (number(node, "seed", 0, 9.2e18, true, v)) config.seed = static_cast<std::uint64_t>(*node.value<std::int64_t>());
      } else if (key == "simulation") {
        if (const auto* t = node.as_table()) simulation(*t, config.simulation);
        else error(node, "'simulation' must be a table ([simulation])");
      } else {
        error(node, "unknown key '" + key + "' (known: seed, [simulation])");
      }
    }
  }

  core::Diagnostics& diagnostics() { return m_diags; }

 private:
  static std::string describe(const toml::node& node) {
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
  static std::string known_simulation_keys() {
    std::string s;
    for (const auto& f : sim::setting_fields()) s += (s.empty() ? "" : ", ") + std::string(f.key);
    return s;
  }

  const std::string& m_file;
  core::Diagnostics m_diags;
};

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
  if (!reader.diagnostics().empty()) return reader.diagnostics();
  return config;
}

core::Result<RunConfig> load_config(const std::string& path) {
  if (path.empty()) return RunConfig{};
  const auto text = read_text_file(path);
  if (!text) return text.diagnostics();
  return parse_config(*text, path);
}

std::string write_config(const RunConfig& config) {
  std::ostringstream out;
  out << "seed = " << config.seed << "\n\n[simulation]\n";
  for (const auto& f : sim::setting_fields()) {
    const double v = sim::get(config.simulation, f);
    out << f.key << " = " << (f.integer ? std::to_string(static_cast<long long>(v)) : core::format_double(v));
    // TOML floats need a fraction or exponent
    if (!f.integer && core::format_double(v).find_first_of(".e") == std::string::npos) out << ".0";
    out << "  # " << f.doc << (f.unit[0] ? std::string(" (") + f.unit + ")" : "") << "\n";
  }
  return out.str();
}

}  // namespace adam::app
