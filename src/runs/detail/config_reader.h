#pragma once
// The keys of a config read from a parsed TOML table: a config file's root, or an
// experiment's base and variants (experiment.h). Each value is checked against its field's
// range, and a problem is reported at the file, line and column where the value stands.

#include <toml++/toml.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "runs/config.h"

namespace adam::runs::detail {

class ConfigReader {
 public:
  explicit ConfigReader(const std::string& file) : m_file(file) {}

  /// Sets the keys of `table` (seed, [evolution], [simulation]) in `config`; keys it does
  /// not hold keep their values. `others` are keys the caller reads itself (skipped here);
  /// without `seed_allowed` a seed is an error.
  void read(const toml::table& table, RunConfig& config, const std::set<std::string>& others = {},
            bool seed_allowed = true);

  /// Once every key is in: the ranges of the evolution fields, some bounded by others,
  /// and the module geometry taken from the simulation.
  void check(RunConfig& config);

  /// The key of every value set, as a dotted path ("evolution.mutation.kind_rate"), in
  /// the order read.
  const std::vector<std::string>& keys() const { return m_keys; }

  void error(const toml::node& at, std::string message);
  core::Diagnostic at_node(const toml::node& at, std::string message) const;
  core::Diagnostics& diagnostics() { return m_diags; }

 private:
  bool number(const toml::node& node, const std::string& key, double min, double max, bool integer, double& out);
  void simulation(const toml::table& table, sim::Settings& s);
  void evolution(const toml::table& table, const std::string& prefix, evo::Config& c);
  static std::string known_evolution_keys(const std::string& prefix);

  const std::string& m_file;
  core::Diagnostics m_diags;
  std::vector<std::string> m_keys;
  std::map<std::string, const toml::node*> m_positions;  ///< evolution key path -> its value
};

/// "a string", "number 2.5", ...: what a value is, for messages.
std::string describe(const toml::node& node);

}  // namespace adam::runs::detail
