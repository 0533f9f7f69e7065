#pragma once
// What an evaluating process receives and sends back, as bytes: a job is a robot with its
// place in the batch and what to run (its own evaluation, or one part of its reference
// evaluation), a result is that place with the evaluation. Worker processes and MPI ranks
// speak it alike.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "evo/evaluator.h"
#include "robot/robot.h"

namespace adam::farm {

struct Job {
  std::uint32_t index = 0;  ///< the job's place in its batch
  robot::Robot robot;
  /// -1: the robot's own evaluation; k >= 0: part k of its reference evaluation
  /// (evo::Evaluator::evaluate_reference, evo::EvaluationParts)
  std::int32_t part = -1;
};

struct JobResult {
  std::uint32_t index = 0;
  evo::Evaluation evaluation;
};

std::string encode_job(std::uint32_t index, const robot::Robot& robot, std::int32_t part = -1);
std::string encode_result(std::uint32_t index, const evo::Evaluation& evaluation);

/// nullopt when `bytes` is not exactly one job (or one result)
std::optional<Job> decode_job(std::string_view bytes);
std::optional<JobResult> decode_result(std::string_view bytes);

}  // namespace adam::farm
