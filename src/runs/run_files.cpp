#include "runs/run_files.h"

namespace adam::runs {

std::string zero_padded(std::uint64_t v, int width) {
  std::string s = std::to_string(v);
  return std::string(s.size() < static_cast<std::size_t>(width) ? static_cast<std::size_t>(width) - s.size() : 0, '0') + s;
}

std::string best_file(int iteration, std::uint64_t id) {
  return std::string(kBestDir) + "/" + zero_padded(static_cast<std::uint64_t>(iteration), 4) + "_id" +
         zero_padded(id, 6) + ".adam";
}

std::string fame_file(int rank, std::uint64_t id) {
  return std::string(kHallOfFameDir) + "/" + zero_padded(static_cast<std::uint64_t>(rank), 2) + "_id" +
         zero_padded(id, 6) + ".adam";
}

std::string experiment_run(const std::string& variant_folder, std::uint64_t seed) {
  return std::string(kRunsDir) + "/" + variant_folder + "/seed-" + std::to_string(seed);
}

}  // namespace adam::runs
