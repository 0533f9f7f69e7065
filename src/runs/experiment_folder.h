#pragma once
// The folder of an experiment (run_files.h names its files): experiment.toml, the
// experiment as run, and under runs/ one ordinary run folder per variant and seed, each
// written and read by run_folder.h. The folder is the experiment's only record: resuming
// reads experiment.toml back and finds each run's state in its own folder.

#include <cstdint>
#include <string>

#include "core/result.h"
#include "runs/experiment.h"

namespace adam::runs {

/// Makes `dir` for a new experiment and writes its experiment.toml; refuses a folder that
/// holds anything but leftover temp files.
core::Result<bool> create_experiment_folder(const std::string& dir, const Experiment& experiment);

/// Whether `dir` holds an experiment.toml.
bool is_experiment_folder(const std::string& dir);

/// The experiment of the folder `dir`, from its experiment.toml.
core::Result<Experiment> read_experiment_folder(const std::string& dir);

/// The folder of the run of `variant` and `seed` inside the experiment folder `dir`.
std::string experiment_run_dir(const std::string& dir, const Variant& variant, std::uint64_t seed);

}  // namespace adam::runs
