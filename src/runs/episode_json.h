#pragma once
// An episode's result as JSON, as `adam simulate --json` prints it.

#include <string>

#include "sim/episode.h"
#include "sim/settings.h"

namespace adam::runs {

/// One JSON object (indented, no trailing newline) for robot `name`.
std::string episode_json(const std::string& name, const sim::EpisodeResult& result, const sim::Settings& settings);

}  // namespace adam::runs
