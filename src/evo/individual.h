#pragma once
// A member of the population and the compact record kept of it for the lineage.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "robot/robot.h"

namespace adam::evo {

/// How an individual was made.
enum class Operator : std::uint8_t {
  random,              ///< a random robot of the first population
  mutation,            ///< a mutated copy of one parent
  crossover,           ///< a crossover of two parents that mutation left unchanged
  crossover_mutation,  ///< a crossover of two parents, then mutated
  replaced_invalid,    ///< a random robot standing in for an invalid child
};

inline constexpr int kOperatorCount = 5;

/// "random", "mutation", "crossover", "crossover+mutation", "replaced-invalid".
std::string_view operator_name(Operator op);
std::optional<Operator> operator_from_name(std::string_view name);

struct Individual {
  std::uint64_t id = 0;                ///< sequential from 0 in order of birth
  std::vector<std::uint64_t> parents;  ///< 0, 1 or 2 ids: none, the parent, or mother then father
  Operator op = Operator::random;
  int born = 0;                        ///< iteration; 0 is the first population
  robot::Robot robot;
  double fitness = 0.0;
  std::string failure;                 ///< why the evaluation failed (fitness 0); empty when ok
  int body_born = 0;                   ///< iteration at which its body (robot::same_body) first appeared
  bool verified = false;               ///< its fitness includes the reference conditions (Config::verify_top)
  double farthest = 0.0;               ///< m, the farthest distance of its episodes (evo::farthest_of)
  double nominal = 0.0;                ///< m, the distance of its nominal episode (evo::nominal_of)

  bool operator==(const Individual&) const = default;
};

/// What the lineage needs of an individual once its robot is gone.
struct Record {
  std::uint64_t id = 0;
  std::vector<std::uint64_t> parents;
  Operator op = Operator::random;
  int born = 0;
  double fitness = 0.0;

  bool operator==(const Record&) const = default;
};

Record record_of(const Individual& individual);

}  // namespace adam::evo
