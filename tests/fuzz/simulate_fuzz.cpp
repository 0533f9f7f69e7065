// libFuzzer target: the whole path from a script to a short simulation (check, assemble,
// 1 s of physics), so that a number the physics cannot take is found.
#include <cstdio>
#include <cstdlib>

#include "checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string problem = adam::fuzz::check_simulation(data, size);
  if (!problem.empty()) {
    std::fprintf(stderr, "%s\n", problem.c_str());
    std::abort();
  }
  return 0;
}
