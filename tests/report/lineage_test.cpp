// The lineage follows mothers back to an ancestor with no parents.

#include "report/lineage.h"

#include <gtest/gtest.h>

namespace adam::report {
namespace {

evo::Record rec(std::uint64_t id, std::vector<std::uint64_t> parents, evo::Operator op, int born, double fitness) {
  return {id, std::move(parents), op, born, fitness};
}

std::vector<evo::Record> archive() {
  using evo::Operator;
  return {rec(0, {}, Operator::random, 0, 0.1),
          rec(1, {}, Operator::random, 0, 0.2),
          rec(2, {}, Operator::random, 0, 0.05),
          rec(4, {1}, Operator::mutation, 1, 0.3),
          rec(5, {}, Operator::replaced_invalid, 1, 0.0),
          rec(7, {4, 0}, Operator::crossover, 2, 0.4),
          rec(9, {7, 2}, Operator::crossover_mutation, 3, 0.5),
          rec(10, {5}, Operator::mutation, 3, 0.1)};
}

std::vector<std::uint64_t> ids(const std::vector<evo::Record>& line) {
  std::vector<std::uint64_t> out;
  for (const auto& r : line) out.push_back(r.id);
  return out;
}

TEST(Lineage, FollowsTheMotherBackToTheFirstPopulation) {
  const auto line = mother_line(archive(), 9);
  EXPECT_EQ(ids(line), (std::vector<std::uint64_t>{9, 7, 4, 1}));
  EXPECT_EQ(line.back().born, 0);
  EXPECT_EQ(line.front().op, evo::Operator::crossover_mutation);
}

TEST(Lineage, EndsAtARandomStandIn) {
  EXPECT_EQ(ids(mother_line(archive(), 10)), (std::vector<std::uint64_t>{10, 5}));
}

TEST(Lineage, AFirstPopulationRobotIsItsOwnLine) {
  EXPECT_EQ(ids(mother_line(archive(), 2)), (std::vector<std::uint64_t>{2}));
}

TEST(Lineage, UnknownIdsAndMissingMothers) {
  EXPECT_TRUE(mother_line(archive(), 3).empty());
  auto gap = archive();
  gap.erase(gap.begin() + 3);  // robot 4, the mother of 7
  EXPECT_EQ(ids(mother_line(gap, 9)), (std::vector<std::uint64_t>{9, 7}));
}

}  // namespace
}  // namespace adam::report
