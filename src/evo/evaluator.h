#pragma once
// How robots get their fitness: a batch interface, so that an implementation can spread
// one batch over worker processes, and the in-process implementation.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "robot/robot.h"

namespace adam::evo {

struct Evaluation {
  double fitness = 0.0;
  std::string failure;  ///< why it failed, empty when ok; a failed evaluation scores 0
  /// m, the farthest distance of the episodes it combines (least_of); below `fitness`
  /// it means `fitness`, as for one episode
  double farthest = 0.0;
  /// m, the distance of its first episode, the nominal one for a robot's own evaluation
  /// (least_of keeps its first argument's); never below the least, so below `fitness` it
  /// means `fitness`, as for one episode
  double nominal = 0.0;

  bool operator==(const Evaluation&) const = default;
};

/// Scores one robot. It must depend on the robot alone (no state carried from one call to
/// the next), since which process and which call order score a robot are not fixed.
using EvaluateOne = std::function<Evaluation(const robot::Robot&)>;

/// A robot's evaluation cut into parts that can run in different processes at once:
/// `count(robot)` parts, part k (0 <= k < count) scored by `part(robot, k)`, and the robot's
/// evaluation is least_of_parts of theirs. The reference conditions are one part each, so
/// that the few robots of a verification round still keep every worker busy. Both
/// functions must depend on the robot alone, as EvaluateOne does.
struct EvaluationParts {
  std::function<int(const robot::Robot&)> count;
  std::function<Evaluation(const robot::Robot&, int)> part;
  explicit operator bool() const { return count && part; }
};

/// `fn` as a robot's only part.
EvaluationParts one_part(EvaluateOne fn);

/// The first failure among `parts`, in their order, else the least distance; no parts at
/// all is a failure.
Evaluation least_of_parts(const std::vector<Evaluation>& parts);

/// How many parts `robot` has, into `parts`; a `count` that throws is the robot's
/// failure, returned as evaluate_guarded would (empty when counted).
Evaluation count_parts(const std::function<int(const robot::Robot&)>& count, const robot::Robot& robot, int& parts);

/// All the parts of `robot` in this process, one after the other, each guarded as by
/// evaluate_guarded; the first failure ends it, as it decides the result.
Evaluation evaluate_parts(const EvaluationParts& parts, const robot::Robot& robot);

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  /// One evaluation per robot, in the same order.
  virtual std::vector<Evaluation> evaluate(const std::vector<robot::Robot>& robots) = 0;
  /// The same under the reference conditions of `adam verify` (Config::verify_top), one
  /// per robot; this default, for evaluators that have none, throws std::logic_error.
  virtual std::vector<Evaluation> evaluate_reference(const std::vector<robot::Robot>& robots);
};

/// Calls `fn` and turns an exception into a failed evaluation.
Evaluation evaluate_guarded(const EvaluateOne& fn, const robot::Robot& robot);

/// The rules every evaluation obeys before it enters the population: a failure scores 0,
/// and so does a fitness that is not finite (with that as the reason).
Evaluation sanitized(Evaluation evaluation);

/// A robot's evaluation once it has also run the reference conditions: the least of the
/// two distances, the farthest of both and the nominal distance of `own`, or the first
/// failure (its own, then the reference one).
Evaluation least_of(const Evaluation& own, const Evaluation& reference);

/// The farthest distance `e` has seen: e.farthest, or its fitness when that is farther.
double farthest_of(const Evaluation& e);
/// The distance of e's first episode: e.nominal, or its fitness when that is farther.
double nominal_of(const Evaluation& e);

/// m: episodes closer than this agree whatever their ratio (a robot that barely moves has
/// no meaningful ratio); sim::kAgreeDistance, the same tolerance for `adam verify`.
inline constexpr double kAgreeDistance = 0.02;

/// `e` once verified (Config::verify_agreement): fragile, and failed, as `adam verify`
/// would call it with `agreement` as its robust ratio: when its least distance is under
/// `agreement` times the nominal one, or its farthest over the nominal one divided by
/// `agreement`, kAgreeDistance or more away from it. A gait whose distance changes that
/// much with the solver's conditions has no distance of its own. 0 leaves `e` as it is.
Evaluation judged_agreement(const Evaluation& e, double agreement);

/// Whether `failure` is judged_agreement's: the robot was fragile.
bool is_fragile(std::string_view failure);

/// Evaluates the batch one robot after the other in this process: by `fn`, and under the
/// reference conditions by `reference` (without it, as the base class does).
class FunctionEvaluator final : public Evaluator {
 public:
  explicit FunctionEvaluator(EvaluateOne fn, EvaluationParts reference = {})
      : m_fn(std::move(fn)), m_reference(std::move(reference)) {}
  std::vector<Evaluation> evaluate(const std::vector<robot::Robot>& robots) override;
  std::vector<Evaluation> evaluate_reference(const std::vector<robot::Robot>& robots) override;

 private:
  EvaluateOne m_fn;
  EvaluationParts m_reference;
};

}  // namespace adam::evo
