#pragma once
// The line of descent of one robot through its mothers (first parents): the chain that
// the report's lineage table shows.

#include <cstdint>
#include <vector>

#include "evo/individual.h"

namespace adam::report {

/// `id`, its mother, her mother, ... back to an ancestor with no parents (a robot of the
/// first population, or a random robot that stood in for an invalid child), newest
/// first. `records` is in ascending id, as Evolution::ancestry gives it. Empty when `id`
/// is not among them; the chain stops early at a mother that is missing.
std::vector<evo::Record> mother_line(const std::vector<evo::Record>& records, std::uint64_t id);

}  // namespace adam::report
