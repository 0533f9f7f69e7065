#include "evo/evaluator.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "core/numbers.h"

namespace adam::evo {

namespace {
constexpr std::string_view kFragile = "fragile: ";  // how judged_agreement's reasons begin
}  // namespace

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
  return {std::min(own.fitness, reference.fitness), "", std::max(farthest_of(own), farthest_of(reference)),
          nominal_of(own)};
}

double farthest_of(const Evaluation& e) { return std::max(e.farthest, e.fitness); }

double nominal_of(const Evaluation& e) { return std::max(e.nominal, e.fitness); }

Evaluation judged_agreement(const Evaluation& e, double agreement) {
  if (agreement <= 0 || !e.failure.empty()) return e;
  const double nominal = nominal_of(e), least = e.fitness, farthest = farthest_of(e);
  // as sim::verify judges each condition against the nominal distance, both ways
  const bool low = least < agreement * nominal && nominal - least >= kAgreeDistance;
  const bool high = farthest * agreement > nominal && farthest - nominal >= kAgreeDistance;
  if (!low && !high) return e;
  return {0.0,
          std::string(kFragile) + "its episodes went " + core::format_fixed(least, 3) + " to " +
              core::format_fixed(farthest, 3) + " m against " + core::format_fixed(nominal, 3) +
              " m nominal, outside " + core::format_fixed(agreement, 2) + " to " + core::format_fixed(1 / agreement, 2) +
              " of it",
          farthest, nominal};
}

bool is_fragile(std::string_view failure) { return failure.rfind(kFragile, 0) == 0; }

EvaluationParts one_part(EvaluateOne fn) {
  return {[](const robot::Robot&) { return 1; },
          [fn = std::move(fn)](const robot::Robot& robot, int) { return fn(robot); }};
}

Evaluation least_of_parts(const std::vector<Evaluation>& parts) {
  if (parts.empty()) return {0.0, "nothing to evaluate"};
  Evaluation out = parts.front();
  for (std::size_t k = 1; k < parts.size(); ++k) out = least_of(out, parts[k]);
  return out;
}

Evaluation count_parts(const std::function<int(const robot::Robot&)>& count, const robot::Robot& robot, int& parts) {
  parts = 0;
  return evaluate_guarded(
      [&](const robot::Robot& r) {
        parts = count(r);
        return Evaluation{};
      },
      robot);
}

Evaluation evaluate_parts(const EvaluationParts& parts, const robot::Robot& robot) {
  int count = 0;
  const Evaluation counted = count_parts(parts.count, robot, count);
  if (!counted.failure.empty()) return counted;
  std::vector<Evaluation> each;
  for (int k = 0; k < count; ++k) {
    each.push_back(evaluate_guarded([&](const robot::Robot& r) { return parts.part(r, k); }, robot));
    if (!each.back().failure.empty()) break;
  }
  return least_of_parts(each);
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
  return each([this](const robot::Robot& r) { return evaluate_parts(m_reference, r); }, robots);
}

}  // namespace adam::evo
