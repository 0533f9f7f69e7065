#include "evo/detail/offspring.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "evo/detail/streams.h"
#include "evo/random_robot.h"
#include "evo_test_util.h"

namespace adam::evo {
namespace {

using testing::valid_under;

std::vector<Individual> population_of(const Config& c, std::uint64_t seed) {
  std::vector<Individual> pop;
  for (int i = 0; i < c.population; ++i) {
    core::Rng rng = stream(seed, 0, i, Purpose::initial_robot);
    Individual ind;
    ind.id = static_cast<std::uint64_t>(100 + i);
    ind.robot = random_robot(rng, c);
    ind.fitness = static_cast<double>((i * 7) % c.population);
    pop.push_back(std::move(ind));
  }
  return pop;
}

TEST(Offspring, ChildrenAreValidOrReplacedAndCounted) {
  Config c;
  c.population = 20;
  c.max_modules = 9;  // tight, so that crossover and growth often overshoot
  c.mutation.grow_rate = 0.5;
  const auto pop = population_of(c, 1);
  const Ranking ranking = rank_by_fitness([&] {
    std::vector<double> f;
    for (const auto& ind : pop) f.push_back(ind.fitness);
    return f;
  }());
  int replaced = 0, crossed = 0, mutated = 0;
  for (int it = 1; it <= 10; ++it)
    for (int k = 0; k < c.population; ++k) {
      const Child child = make_child(pop, ranking, c, 1, it, k);
      ASSERT_TRUE(valid_under(child.robot, c));
      ASSERT_LE(static_cast<int>(child.robot.modules.size()), c.max_modules);
      if (child.replaced_invalid) {
        ++replaced;
        EXPECT_EQ(child.op, Operator::replaced_invalid);
        EXPECT_TRUE(child.parents.empty());
        EXPECT_LE(static_cast<int>(child.robot.modules.size()), c.max_random_modules);
        continue;
      }
      if (child.op == Operator::mutation) {
        ++mutated;
        ASSERT_EQ(child.parents.size(), 1u);
      } else {
        ++crossed;
        EXPECT_TRUE(child.op == Operator::crossover || child.op == Operator::crossover_mutation);
        ASSERT_EQ(child.parents.size(), 2u);
      }
      for (auto id : child.parents) {
        EXPECT_GE(id, 100u);
        EXPECT_LT(id, 120u);
      }
    }
  EXPECT_GT(replaced, 5);
  EXPECT_GT(crossed, 40);
  EXPECT_GT(mutated, 40);
}

TEST(Offspring, ABodyIsAsOldAsItsFirstAppearance) {
  Config c;
  c.population = 20;
  auto pop = population_of(c, 3);
  for (std::size_t i = 0; i < pop.size(); ++i) pop[i].body_born = static_cast<int>(i % 4);
  const Ranking ranking = rank_by_fitness(std::vector<double>(pop.size(), 1.0));
  const auto mother_of = [&](const Child& child) -> const Individual& {
    return *std::find_if(pop.begin(), pop.end(), [&](const Individual& ind) { return ind.id == child.parents[0]; });
  };
  int kept = 0, new_bodies = 0;
  for (int k = 0; k < 400; ++k) {
    const Child child = make_child(pop, ranking, c, 3, 5, k);
    if (child.replaced_invalid) {
      EXPECT_EQ(child.body_born, 5);
      continue;
    }
    const Individual& mother = mother_of(child);
    if (robot::same_body(mother.robot, child.robot)) {
      EXPECT_EQ(child.body_born, mother.body_born);
      ++kept;
    } else {
      EXPECT_EQ(child.body_born, 5);
      ++new_bodies;
    }
  }
  // the default rates make both common
  EXPECT_GT(kept, 40);
  EXPECT_GT(new_bodies, 40);
}

TEST(Offspring, AChildDependsOnlyOnItsSeedIterationAndIndex) {
  const Config c = testing::small_config();
  const auto pop = population_of(c, 2);
  const Ranking ranking = rank_by_fitness(std::vector<double>(pop.size(), 1.0));
  const Child a = make_child(pop, ranking, c, 2, 3, 4);
  const Child b = make_child(pop, ranking, c, 2, 3, 4);
  EXPECT_TRUE(robot::identical(a.robot, b.robot));
  EXPECT_EQ(a.parents, b.parents);
  EXPECT_FALSE(robot::identical(a.robot, make_child(pop, ranking, c, 2, 3, 5).robot));
  EXPECT_FALSE(robot::identical(a.robot, make_child(pop, ranking, c, 2, 4, 4).robot));
  EXPECT_FALSE(robot::identical(a.robot, make_child(pop, ranking, c, 3, 3, 4).robot));
}

TEST(Offspring, NoCrossoverAtRateZeroOnlyCrossoverAtRateOne) {
  Config c = testing::small_config();
  const auto pop = population_of(c, 3);
  const Ranking ranking = rank_by_fitness(std::vector<double>(pop.size(), 1.0));
  for (double rate : {0.0, 1.0}) {
    c.crossover_rate = rate;
    for (int k = 0; k < 40; ++k) {
      const Child child = make_child(pop, ranking, c, 3, 1, k);
      if (child.replaced_invalid) continue;
      EXPECT_EQ(child.parents.size(), rate == 0 ? 1u : 2u);
    }
  }
}

}  // namespace
}  // namespace adam::evo
