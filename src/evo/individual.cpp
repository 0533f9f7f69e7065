#include "evo/individual.h"

namespace adam::evo {

namespace {
constexpr std::string_view kNames[kOperatorCount] = {"random", "mutation", "crossover", "crossover+mutation",
                                                     "replaced-invalid"};
}  // namespace

std::string_view operator_name(Operator op) { return kNames[static_cast<int>(op)]; }

std::optional<Operator> operator_from_name(std::string_view name) {
  for (int i = 0; i < kOperatorCount; ++i)
    if (kNames[i] == name) return static_cast<Operator>(i);
  return std::nullopt;
}

Record record_of(const Individual& individual) {
  return {individual.id, individual.parents, individual.op, individual.born, individual.fitness};
}

}  // namespace adam::evo
