#include "farm/job_codec.h"

#include "core/bytes.h"
#include "robot/codec.h"

namespace adam::farm {

std::string encode_job(std::uint32_t index, const robot::Robot& robot, bool reference) {
  core::ByteWriter out;
  out.u32(index);
  out.u8(reference ? 1 : 0);
  robot::write_robot(out, robot);
  return out.bytes();
}

std::string encode_result(std::uint32_t index, const evo::Evaluation& evaluation) {
  core::ByteWriter out;
  out.u32(index);
  out.f64(evaluation.fitness);
  out.str(evaluation.failure);
  return out.bytes();
}

std::optional<Job> decode_job(std::string_view bytes) {
  core::ByteReader in(bytes);
  Job job;
  job.index = in.u32();
  const std::uint8_t reference = in.u8();
  if (reference > 1) return std::nullopt;
  job.reference = reference == 1;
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
  if (!in.ok() || !in.at_end()) return std::nullopt;
  return result;
}

}  // namespace adam::farm
