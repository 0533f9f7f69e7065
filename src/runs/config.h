#pragma once
// The run configuration file (TOML): `seed`, the [evolution] section (with its
// [evolution.mutation] and [evolution.genes] tables) and the [simulation] section.
// Unknown keys and values out of range are errors naming the key, the value and the
// allowed range, at the file, line and column where they stand.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "evo/config.h"
#include "sim/settings.h"

namespace adam::runs {

struct RunConfig {
  std::uint64_t seed = 1;     ///< of every random draw in a run, in [0, 2^63)
  evo::Config evolution;      ///< its geometry follows the simulation's cube size and mass
  sim::Settings simulation;
};

/// Parses a config file's text; `file` is used in messages. Missing keys keep defaults.
core::Result<RunConfig> parse_config(std::string_view text, const std::string& file);

/// Reads and parses a config file; an empty path gives the defaults.
core::Result<RunConfig> load_config(const std::string& path);

/// The config as TOML with every key written out (defaults included).
std::string write_config(const RunConfig& config);

/// Every key whose value differs between `before` and `after`, as "simulation.seconds 10 ->
/// 5", in the order of the field tables. The keys that only say how evaluation is spread
/// (evolution.workers, evolution.worker_time_limit) are left out: they change no result.
std::vector<std::string> config_differences(const RunConfig& before, const RunConfig& after);

/// One key of a config, named as its file names it, and its value.
struct ConfigValue {
  std::string key;  ///< "evolution.mutation.kind_rate", "simulation.dt"
  double value = 0.0;
  bool integer = false;
};

/// Every key of `config` but the seed: the evolution's fields, then the simulation's.
std::vector<ConfigValue> config_values(const RunConfig& config);

/// The keys, seed aside, whose values differ between `a` and `b`, in that order.
std::vector<std::string> differing_keys(const RunConfig& a, const RunConfig& b);

/// A value as TOML writes it: a whole number without a fraction, any other with one.
std::string toml_number(double value, bool integer);

}  // namespace adam::runs
