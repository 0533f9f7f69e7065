#include "evo/evaluator.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "core/numbers.h"

namespace adam::evo {

Evaluation evaluate_guarded(const EvaluateOne& fn, const robot::Robot& robot) {
  try {
    return fn(robot);
  } catch (const std::exception& e) {
    return {0.0, std::string("evaluation failed: ") + e.what()};
  } catch (...) {
    return {0.0, "evaluation failed: unknown exception"};
  }
}

Evaluation sanitized(Evaluation e) {
  if (!std::isfinite(e.fitness)) {
    if (e.failure.empty()) e.failure = "fitness " + core::format_double(e.fitness) + " is not finite";
    e.fitness = 0.0;
  }
  if (!e.failure.empty()) e.fitness = 0.0;
  return e;
}

Evaluation least_of(const Evaluation& own, const Evaluation& reference) {
  if (!own.failure.empty()) return own;
  if (!reference.failure.empty()) return reference;
  return {std::min(own.fitness, reference.fitness), ""};
}

std::vector<Evaluation> Evaluator::evaluate_reference(const std::vector<robot::Robot>&) {
  throw std::logic_error("this evaluator has no reference conditions");
}

namespace {
std::vector<Evaluation> each(const EvaluateOne& fn, const std::vector<robot::Robot>& robots) {
  std::vector<Evaluation> out;
  out.reserve(robots.size());
  for (const auto& r : robots) out.push_back(evaluate_guarded(fn, r));
  return out;
}
}  // namespace

std::vector<Evaluation> FunctionEvaluator::evaluate(const std::vector<robot::Robot>& robots) { return each(m_fn, robots); }

std::vector<Evaluation> FunctionEvaluator::evaluate_reference(const std::vector<robot::Robot>& robots) {
  if (!m_reference) return Evaluator::evaluate_reference(robots);
  return each(m_reference, robots);
}

}  // namespace adam::evo
