#include "app/config.h"

#include <toml++/toml.h>

#include <cmath>
#include <map>
#include <sstream>

#include "app/files.h"
#include "core/numbers.h"

namespace adam::app {

namespace {

// [evolution] keys, as paths below the section, and the Config field each one sets;
// their ranges live in evo::validate
struct EvolutionKey {
  const char* path;
  const char* doc;
  double* (*real)(evo::Config&);
  int* (*whole)(evo::Config&);
};

#define ADAM_REAL(path, member, doc) {path, doc, [](evo::Config& c) { return &c.member; }, nullptr}
#define ADAM_WHOLE(path, member, doc) {path, doc, nullptr, [](evo::Config& c) { return &c.member; }}

const std::vector<EvolutionKey>& evolution_keys() {
  static const std::vector<EvolutionKey> kKeys = {
      ADAM_WHOLE("population", population, "individuals in the population"),
      ADAM_WHOLE("iterations", iterations, "iterations; each makes `population` children"),
      ADAM_REAL("crossover_rate", crossover_rate, "probability that a child starts as a crossover of two parents"),
      ADAM_WHOLE("min_random_modules", min_random_modules, "fewest modules of a random robot"),
      ADAM_WHOLE("max_random_modules", max_random_modules, "most modules of a random robot"),
      ADAM_WHOLE("max_modules", max_modules, "most modules of any robot; a child above it is replaced"),
      ADAM_WHOLE("workers", workers, "evaluation processes; 0 = one per core (results do not depend on it)"),
      ADAM_REAL("worker_time_limit", worker_time_limit, "s; an evaluation taking longer scores 0"),
      ADAM_REAL("mutation.number_rate", mutation.number_rate, "per number: probability of Gaussian noise"),
      ADAM_REAL("mutation.angle_sigma", mutation.angle_sigma, "noise on initial angles, as a fraction of 180 deg"),
      ADAM_REAL("mutation.amplitude_sigma", mutation.amplitude_sigma, "noise on amplitudes, fraction of their range"),
      ADAM_REAL("mutation.frequency_sigma", mutation.frequency_sigma, "noise on frequencies, fraction of their range"),
      ADAM_REAL("mutation.phase_sigma", mutation.phase_sigma, "noise on phases, as a fraction of 360 deg"),
      ADAM_REAL("mutation.parent_face_rate", mutation.parent_face_rate, "per module: moved to another face of its parent"),
      ADAM_REAL("mutation.child_face_rate", mutation.child_face_rate, "per module: attached by another of its faces"),
      ADAM_REAL("mutation.orient_rate", mutation.orient_rate, "per module: another orient"),
      ADAM_REAL("mutation.kind_rate", mutation.kind_rate, "per module: another joint kind"),
      ADAM_REAL("mutation.delete_rate", mutation.delete_rate, "per child: a limb is removed"),
      ADAM_REAL("mutation.grow_rate", mutation.grow_rate, "per child: a random module grows on a free face"),
      ADAM_REAL("genes.max_amplitude", genes.max_amplitude, "deg; amplitudes stay in [0, max_amplitude]"),
      ADAM_REAL("genes.min_frequency", genes.min_frequency, "Hz; lowest oscillator frequency"),
      ADAM_REAL("genes.max_frequency", genes.max_frequency, "Hz; highest (equal to the lowest fixes it)"),
  };
  return kKeys;
}

#undef ADAM_REAL
#undef ADAM_WHOLE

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
      const EvolutionKey* key = nullptr;
      for (const auto& e : evolution_keys())
        if (path == e.path) key = &e;
      if (!key) {
        error(node, "unknown key 'evolution." + path + "' (known: " + known_evolution_keys(prefix) + ")");
        continue;
      }
      double v = 0;
      if (!number(node, "evolution." + path, -1e300, 1e300, key->whole != nullptr, v)) continue;
      if (key->whole) {
        if (std::fabs(v) > 1e9) v = std::copysign(1e9, v);  // out of every range; validate says so
        *key->whole(c) = static_cast<int>(v);
      } else {
        *key->real(c) = v;
      }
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
    for (const auto& e : evolution_keys()) {
      const std::string path = e.path;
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
  const auto text = read_text_file(path);
  if (!text) return text.diagnostics();
  return parse_config(*text, path);
}

std::string write_config(const RunConfig& config) {
  std::ostringstream out;
  const auto line = [&](const std::string& key, const std::string& value, const std::string& doc) {
    out << key << " = " << value << "  # " << doc << "\n";
  };
  out << "seed = " << config.seed << "  # of every random draw in the run\n";
  evo::Config evolution = config.evolution;
  std::string table;
  for (const auto& e : evolution_keys()) {
    const std::string path = e.path;
    const auto dot = path.find('.');
    const std::string section = dot == std::string::npos ? "evolution" : "evolution." + path.substr(0, dot);
    if (section != table) {
      out << "\n[" << section << "]\n";
      table = section;
    }
    const std::string key = dot == std::string::npos ? path : path.substr(dot + 1);
    line(key, e.whole ? std::to_string(*e.whole(evolution)) : toml_number(*e.real(evolution), false), e.doc);
  }
  out << "\n[simulation]\n";
  for (const auto& f : sim::setting_fields())
    line(f.key, toml_number(sim::get(config.simulation, f), f.integer),
         std::string(f.doc) + (f.unit[0] ? std::string(" (") + f.unit + ")" : ""));
  return out.str();
}

}  // namespace adam::app
