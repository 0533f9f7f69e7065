#pragma once
// The experiment file (TOML): one question asked of several configurations over many
// seeds. A base config, the variants that each change some of its keys, and the seeds:
//
//   name = "crossover"          # the experiment's folder is out/<name> unless --out says
//   seeds = 10                  # seeds 1 to 10, or a list: seeds = [3, 5, 8]
//   base = "demo.toml"          # a config file (relative to this one), or a [base] table
//
//   [[variant]]
//   name = "with crossover"
//   evolution.crossover_rate = 0.5
//
//   [[variant]]
//   name = "mutation only"
//   evolution.crossover_rate = 0.0
//
// Every (variant, seed) is an ordinary run: the base config, the variant's keys, the seed.
// The base's own seed is not used. A variant may set any key of a config file but the
// seed and evolution.workers (the runs share their workers); problems are reported at the
// file, line and column where they stand, as in a config file.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "runs/config.h"

namespace adam::runs {

inline constexpr std::size_t kMaxSeeds = 1000;
inline constexpr std::size_t kMaxVariants = 26;

struct Variant {
  std::string name;               ///< as the file gives it ("mutation only")
  std::string folder;             ///< its folder: the name in lowercase letters, digits and '-' ("mutation-only")
  std::vector<std::string> keys;  ///< the keys it sets ("evolution.crossover_rate"), in the file's order
  RunConfig config;               ///< the base with those keys set; each run sets its own seed
};

struct Experiment {
  std::string name;                  ///< of its folder, letters, digits, '-', '_' and '.'
  RunConfig base;
  std::vector<Variant> variants;     ///< (1 to kMaxVariants) names and folders distinct
  std::vector<std::uint64_t> seeds;  ///< (1 to kMaxSeeds) distinct
};

/// Parses an experiment file's text; `file` names it in messages and `base_dir` is where
/// a `base` file is looked for.
core::Result<Experiment> parse_experiment(std::string_view text, const std::string& file,
                                          const std::string& base_dir = ".");

/// Reads and parses an experiment file; its name defaults to the file's stem.
core::Result<Experiment> load_experiment(const std::string& path);

/// The experiment as a file that stands alone: the base with every key written out as a
/// [base] table, the seeds as a list, each variant's keys. It parses back to the same
/// experiment.
std::string write_experiment(const Experiment& experiment);

/// The config of one run: the variant's, with `seed`.
RunConfig run_config(const Variant& variant, std::uint64_t seed);

/// `name` as a folder name: lowercase ASCII letters and digits, every other run of
/// characters one '-', none at either end; empty when nothing is left.
std::string folder_name(std::string_view name);

}  // namespace adam::runs
