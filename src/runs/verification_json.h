#pragma once
// A verification (sim::verify) as JSON, as `adam verify --json` prints it.

#include <string>

#include "sim/verify.h"

namespace adam::runs {

/// One JSON object (indented, no trailing newline) for robot `name`: the nominal distance,
/// the verdict, the worst ratio and its condition, and every condition's distance and ratio.
std::string verification_json(const std::string& name, const sim::Verification& v);

}  // namespace adam::runs
