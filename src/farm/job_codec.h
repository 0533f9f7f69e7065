#pragma once
// What an evaluating process receives and sends back, as bytes: a job is a robot with its
// place in the batch and which of its episodes to run, a result is that place with the
// robot's evaluation. Worker processes and MPI ranks speak it alike.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "evo/evaluator.h"
#include "robot/robot.h"

namespace adam::farm {

struct Job {
  std::uint32_t index = 0;  ///< the robot's place in its batch
  robot::Robot robot;
  bool reference = false;   ///< the reference conditions (evo::Evaluator::evaluate_reference), not its own
};

struct JobResult {
  std::uint32_t index = 0;
  evo::Evaluation evaluation;
};

std::string encode_job(std::uint32_t index, const robot::Robot& robot, bool reference = false);
std::string encode_result(std::uint32_t index, const evo::Evaluation& evaluation);

/// nullopt when `bytes` is not exactly one job (or one result)
std::optional<Job> decode_job(std::string_view bytes);
std::optional<JobResult> decode_result(std::string_view bytes);

}  // namespace adam::farm
