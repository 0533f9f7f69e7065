#include "farm/job_codec.h"

#include <cstdint>

#include "core/bytes.h"
#include "robot/codec.h"

namespace adam::farm {

std::string encode_job(std::uint32_t index, const robot::Robot& robot, std::int32_t part) {
  core::ByteWriter out;
  out.u32(index);
  out.u8(part >= 0 ? 1 : 0);
  if (part >= 0) out.u32(static_cast<std::uint32_t>(part));
  robot::write_robot(out, robot);
  return out.bytes();
}

std::string encode_result(std::uint32_t index, const evo::Evaluation& evaluation) {
  core::ByteWriter out;
  out.u32(index);
  out.f64(evaluation.fitness);
  out.str(evaluation.failure);
  out.f64(evaluation.farthest);
  out.f64(evaluation.nominal);
  return out.bytes();
}

std::optional<Job> decode_job(std::string_view bytes) {
  core::ByteReader in(bytes);
  Job job;
  job.index = in.u32();
  const std::uint8_t reference = in.u8();
  if (reference > 1) return std::nullopt;
  if (reference == 1) {
    const std::uint32_t part = in.u32();
    if (part > static_cast<std::uint32_t>(INT32_MAX)) return std::nullopt;
    job.part = static_cast<std::int32_t>(part);
  }
  job.robot = robot::read_robot(in);
  if (!in.ok() || !in.at_end()) return std::nullopt;
  return job;
}

std::optional<JobResult> decode_result(std::string_view bytes) {
  core::ByteReader in(bytes);
  JobResult result;
  result.index = in.u32();
  result.evaluation.fitness = in.f64();
  result.evaluation.failure = in.str();
  result.evaluation.farthest = in.f64();
  result.evaluation.nominal = in.f64();
  if (!in.ok() || !in.at_end()) return std::nullopt;
  return result;
}

}  // namespace adam::farm
