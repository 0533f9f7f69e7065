#include "evo/detail/mutation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "evo/random_robot.h"
#include "evo_test_util.h"

namespace adam::evo {
namespace {

using testing::expect_genes_in_range;
using testing::frequencies;
using testing::valid_under;

// a config whose mutation does nothing at all
Config quiet() {
  Config c;
  MutationConfig& m = c.mutation;
  m.number_rate = m.parent_face_rate = m.child_face_rate = m.orient_rate = m.kind_rate = m.delete_rate =
      m.grow_rate = 0;
  return c;
}

std::vector<robot::Robot> some_robots(int n, std::uint64_t seed) {
  std::vector<robot::Robot> out;
  core::Rng rng(seed);
  for (int i = 0; i < n; ++i) out.push_back(random_robot(rng, Config{}));
  return out;
}

TEST(Mutation, GaussianNoiseStaysInRange) {
  core::Rng rng(1);
  int low = 0, high = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = perturb_clamped(rng.uniform(-90, 90), -90, 90, 0.5, rng);
    ASSERT_GE(x, -90);
    ASSERT_LE(x, 90);
    low += x == -90;
    high += x == 90;
    const double p = perturb_phase(rng.uniform(0, 360), 0.5, rng);
    ASSERT_GE(p, 0);
    ASSERT_LT(p, 360);
  }
  EXPECT_GT(low, 100);  // wide noise is clamped, not redrawn
  EXPECT_GT(high, 100);
  EXPECT_EQ(perturb_phase(-1e-300, 0, rng), 0.0);  // -tiny wraps to 360 - tiny, which rounds to 360
  EXPECT_EQ(perturb_phase(370, 0, rng), 10.0);
}

TEST(Mutation, SigmaIsAFractionOfTheRange) {
  core::Rng rng(2);
  double sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double d = perturb_clamped(0, -1000, 1000, 0.01, rng);  // sigma 20, far from the ends
    sum2 += d * d;
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 20.0, 0.5);
}

TEST(Mutation, NothingHappensAtZeroRates) {
  const Config c = quiet();
  core::Rng rng(3);
  for (auto r : some_robots(50, 3)) {
    const robot::Robot before = r;
    EXPECT_EQ(mutate(r, rng, c).total(), 0);
    EXPECT_TRUE(robot::identical(before, r));
  }
}

TEST(Mutation, NumbersChangeAndStayInTheirRanges) {
  Config c = quiet();
  c.mutation.number_rate = 1;
  c.mutation.angle_sigma = c.mutation.amplitude_sigma = c.mutation.frequency_sigma = c.mutation.phase_sigma = 0.3;
  core::Rng rng(4);
  for (auto r : some_robots(100, 4)) {
    const robot::Robot before = r;
    const MutationCounts counts = mutate(r, rng, c);
    EXPECT_EQ(counts.total(), counts.numbers);
    EXPECT_GT(counts.numbers, 0);
    ASSERT_EQ(r.modules.size(), before.modules.size());
    for (std::size_t i = 0; i < r.modules.size(); ++i) {
      const auto& m = r.modules[i];
      EXPECT_EQ(m.kind, before.modules[i].kind);
      EXPECT_EQ(m.parent_face, before.modules[i].parent_face);
      expect_genes_in_range(m, c);
    }
  }
}

int powered(const robot::Robot& r) {
  int n = 0;
  for (const auto& m : r.modules) n += m.kind == robot::Kind::powered;
  return n;
}

TEST(Mutation, OneFrequencyMovesForTheWholeRobot) {
  Config c;  // the default rates: new modules, new kinds and grafted limbs among them
  c.genes.one_frequency = 1;
  core::Rng rng(5);
  int moved = 0, kept_by_newcomers = 0;
  for (auto r : some_robots(300, 5)) {
    const auto before = first_frequency(r);
    for (int round = 0; round < 5; ++round) {
      const auto hz = first_frequency(r);
      const int powered_before = powered(r);
      mutate(r, rng, c);
      const auto after = first_frequency(r);
      ASSERT_LE(frequencies(r).size(), 1u);
      if (hz && after) {
        EXPECT_LE(std::abs(*after - *hz), 0.5);  // one Gaussian step of 5 % of 1.5 Hz, not a new draw
        kept_by_newcomers += powered(r) > powered_before;
      }
    }
    moved += before && first_frequency(r) && *first_frequency(r) != *before;
  }
  EXPECT_GT(moved, 100);
  EXPECT_GT(kept_by_newcomers, 10);  // modules powered or grown took the robot's frequency
}

TEST(Mutation, OneFrequencyPerModuleWhenAsked) {
  Config c = quiet();
  c.genes.one_frequency = 0;
  c.mutation.number_rate = 1;
  core::Rng rng(6);
  int apart = 0;
  for (auto r : some_robots(200, 6)) {
    robot::Robot shared = r;
    set_frequency(shared, 1.0);
    mutate(shared, rng, c);
    apart += frequencies(shared).size() > 1;
  }
  EXPECT_GT(apart, 50);  // each module's frequency took its own draw
}

TEST(Mutation, DeletionRemovesALimbNeverTheRoot) {
  Config c = quiet();
  c.mutation.delete_rate = 1;
  core::Rng rng(5);
  for (auto r : some_robots(100, 5)) {
    const robot::Robot before = r;
    const MutationCounts counts = mutate(r, rng, c);
    EXPECT_GE(counts.deleted, 1);
    EXPECT_EQ(r.modules.size() + static_cast<std::size_t>(counts.deleted), before.modules.size());
    EXPECT_EQ(r.modules[0], before.modules[0]);
    EXPECT_TRUE(robot::validate_structure(r).empty());
  }
  robot::Robot single;
  single.modules.resize(1);
  EXPECT_EQ(mutate(single, rng, c).deleted, 0);
  EXPECT_EQ(single.modules.size(), 1u);
}

TEST(Mutation, GrowthAddsOneModule) {
  Config c = quiet();
  c.mutation.grow_rate = 1;
  core::Rng rng(6);
  for (auto r : some_robots(100, 6)) {
    const std::size_t before = r.modules.size();
    EXPECT_EQ(mutate(r, rng, c).grown, 1);
    EXPECT_EQ(r.modules.size(), before + 1);
    for (const auto& p : robot::validate(r, c.geometry, robot::Limits{}))
      EXPECT_EQ(p.check, robot::Check::intersection) << p.message;
  }
}

TEST(Mutation, KindFaceAndOrientChangesDoWhatTheySay) {
  Config c = quiet();
  c.mutation.kind_rate = c.mutation.parent_face_rate = c.mutation.child_face_rate = c.mutation.orient_rate = 1;
  core::Rng rng(7);
  for (auto r : some_robots(100, 7)) {
    const robot::Robot before = r;
    const MutationCounts counts = mutate(r, rng, c);
    const int n = static_cast<int>(r.modules.size());
    EXPECT_EQ(counts.kinds, n);
    EXPECT_EQ(counts.orients, n - 1);
    for (int i = 0; i < n; ++i) {
      const auto& m = r.modules[static_cast<std::size_t>(i)];
      const auto& was = before.modules[static_cast<std::size_t>(i)];
      EXPECT_NE(m.kind, was.kind);
      EXPECT_EQ(m.parent, was.parent);
      if (i > 0) {
        EXPECT_NE(m.orient, was.orient);
      }
      if (m.kind == robot::Kind::powered && was.kind != robot::Kind::powered) {
        EXPECT_GT(m.amplitude + m.phase, 0);  // a newly powered module gets its own control
      }
      if (m.kind != robot::Kind::powered) {
        EXPECT_EQ(m.amplitude, robot::kDefaultAmplitude);
      }
    }
    // faces moved only to free ones: never a face used twice
    for (const auto& p : robot::validate(r, c.geometry, robot::Limits{}))
      EXPECT_EQ(p.check, robot::Check::intersection) << p.message;
    EXPECT_GT(counts.parent_faces + counts.child_faces, 0);
  }
}

TEST(Mutation, DefaultRatesSometimesBreakValidityAndTheLimit) {
  // mutation alone does not repair: the caller must check and replace
  Config c;
  c.max_modules = 8;
  c.mutation.grow_rate = 1;
  core::Rng rng(8);
  int invalid = 0;
  for (auto r : some_robots(200, 8)) {
    mutate(r, rng, c);
    invalid += !valid_under(r, c);
  }
  EXPECT_GT(invalid, 10);
}

// the step a mutation took on the phases of `before`, as a multiple of phase_sigma: the
// RMS of the phase changes (each wrapped into [-180, 180)) over sigma * 360 deg
double phase_step(const robot::Robot& before, const robot::Robot& after, double sigma) {
  double sum2 = 0;
  int n = 0;
  for (std::size_t i = 0; i < before.modules.size(); ++i) {
    if (before.modules[i].kind != robot::Kind::powered) continue;
    const double d = std::fmod(after.modules[i].phase - before.modules[i].phase + 540.0, 360.0) - 180.0;
    sum2 += d * d;
    ++n;
  }
  return std::sqrt(sum2 / n) / (sigma * 360.0);
}

// the steps of `children` mutations of one robot of 20 powered modules, sorted
std::vector<double> phase_steps(double smallest_scale, int children) {
  Config c = quiet();
  c.mutation.number_rate = 1;
  c.mutation.smallest_scale = smallest_scale;
  c.min_random_modules = c.max_random_modules = c.max_modules = 20;
  core::Rng rng(9);
  robot::Robot r = random_robot(rng, c);
  for (auto& m : r.modules) {
    m.kind = robot::Kind::powered;
    randomize_control(m, rng, c.genes);
  }
  std::vector<double> steps;
  for (int k = 0; k < children; ++k) {
    robot::Robot child = r;
    mutate(child, rng, c);
    steps.push_back(phase_step(r, child, c.mutation.phase_sigma));
  }
  std::sort(steps.begin(), steps.end());
  return steps;
}

TEST(Mutation, EachChildScalesItsSigmasByOneLogUniformFactor) {
  // log-uniform in [0.1, 1]: a median of sqrt(0.1) = 0.32, a tenth under 0.1^0.9 = 0.13
  const std::vector<double> spread = phase_steps(0.1, 400);
  EXPECT_NEAR(spread[200], 0.316, 0.07);
  EXPECT_LT(spread[40], 0.2);
  EXPECT_GT(spread[360], 0.6);
  // at 1 every child steps at the full sigmas (20 phases estimate it within about 16 %)
  const std::vector<double> full = phase_steps(1.0, 400);
  EXPECT_NEAR(full[200], 1.0, 0.1);
  EXPECT_GT(full[40], 0.7);
}

}  // namespace
}  // namespace adam::evo
