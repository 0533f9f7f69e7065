#pragma once
// The project's own random generator and distributions (xoshiro256** seeded through
// splitmix64). std:: distributions differ between standard libraries; these do not.
//
// NOTE: determinism. Every random draw in a run comes from an Rng seeded by
// derive_seed(run seed, iteration, index, ...), never from a shared generator, so results
// do not depend on thread or process count.

#include <cstdint>
#include <initializer_list>

namespace adam::core {

/// Mixes a list of integers into one 64-bit seed (order matters).
std::uint64_t derive_seed(std::initializer_list<std::uint64_t> parts);

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);

  std::uint64_t next_u64();
  /// Uniform in [0, 1), 53 random bits.
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi);
  /// Uniform integer in [0, n); n must be > 0.
  std::uint64_t below(std::uint64_t n);
  /// Uniform integer in [lo, hi] (inclusive).
  int between(int lo, int hi);
  /// Standard normal (Box-Muller, one value per call).
  double normal();
  /// True with probability p.
  bool chance(double p);

 private:
  std::uint64_t m_s[4];
};

}  // namespace adam::core
