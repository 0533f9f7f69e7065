#include "report/lineage.h"

#include <algorithm>

namespace adam::report {

std::vector<evo::Record> mother_line(const std::vector<evo::Record>& records, std::uint64_t id) {
  const auto find = [&](std::uint64_t wanted) -> const evo::Record* {
    const auto it = std::lower_bound(records.begin(), records.end(), wanted,
                                     [](const evo::Record& r, std::uint64_t v) { return r.id < v; });
    return it != records.end() && it->id == wanted ? &*it : nullptr;
  };
  std::vector<evo::Record> line;
  const evo::Record* at = find(id);
  // ids only decrease along the line (a parent is born before its child), so it ends
  while (at) {
    line.push_back(*at);
    if (at->parents.empty() || at->parents.front() >= at->id) break;
    at = find(at->parents.front());
  }
  return line;
}

}  // namespace adam::report
