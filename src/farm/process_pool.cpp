#include "farm/process_pool.h"

#include <unistd.h>

#include <cstdint>
#include <string>

#include "core/machine.h"
#include "farm/batch_jobs.h"
#include "farm/job_codec.h"

namespace adam::farm {

namespace {

// the worker's side of one job: a robot in, its evaluation out; a job that cannot be read
// ends the worker, which the caller reports
std::string serve_robot(const evo::EvaluateOne& fn, const evo::EvaluationParts& reference, std::string_view bytes) {
  const auto job = decode_job(bytes);
  if (!job) ::_exit(3);
  return encode_result(job->index, evaluate_job(*job, fn, reference));
}

}  // namespace

PoolOptions pool_options(const evo::Config& config) {
  return {config.workers == 0 ? core::processor_count() : config.workers, config.worker_time_limit};
}

ProcessPool::ProcessPool(evo::EvaluateOne fn, PoolOptions options, evo::EvaluationParts reference)
    : m_reference_parts(reference.count),
      m_pool([fn = std::move(fn), reference = std::move(reference)](std::string_view job) {
        return serve_robot(fn, reference, job);
      }, options) {}

std::vector<evo::Evaluation> ProcessPool::evaluate(const std::vector<robot::Robot>& robots) {
  const BatchJobs batch = BatchJobs::own(robots);
  return batch.fold(run(batch.jobs()));
}

std::vector<evo::Evaluation> ProcessPool::evaluate_reference(const std::vector<robot::Robot>& robots) {
  if (!m_reference_parts)
    return std::vector<evo::Evaluation>(robots.size(), {0.0, "this pool has no reference conditions"});
  const BatchJobs batch = BatchJobs::reference(robots, m_reference_parts);
  return batch.fold(run(batch.jobs()));
}

std::vector<evo::Evaluation> ProcessPool::run(const std::vector<std::string>& jobs) {
  const std::vector<Reply> replies = m_pool.run(jobs);
  std::vector<evo::Evaluation> out(jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (!replies[i].failure.empty()) {
      out[i] = {0.0, replies[i].failure};
      continue;
    }
    const auto result = decode_result(replies[i].bytes);
    out[i] = result && result->index == i ? result->evaluation : evo::Evaluation{0.0, "worker sent a malformed reply"};
  }
  return out;
}

}  // namespace adam::farm
