#include "farm/batch_jobs.h"

#include <cstdint>
#include <stdexcept>

#include "farm/job_codec.h"

namespace adam::farm {

BatchJobs BatchJobs::own(const std::vector<robot::Robot>& robots) {
  BatchJobs b;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    b.m_first.push_back(i);
    b.m_failure.emplace_back();
    b.m_jobs.push_back(encode_job(static_cast<std::uint32_t>(i), robots[i]));
  }
  b.m_first.push_back(robots.size());
  return b;
}

BatchJobs BatchJobs::reference(const std::vector<robot::Robot>& robots,
                               const std::function<int(const robot::Robot&)>& count) {
  BatchJobs b;
  for (const robot::Robot& robot : robots) {
    b.m_first.push_back(b.m_jobs.size());
    int parts = 0;
    // counted here, in the process that hands out the jobs, by the workers' own rule
    const evo::Evaluation counted = evo::count_parts(count, robot, parts);
    b.m_failure.push_back(counted.failure);
    if (!counted.failure.empty()) continue;
    for (int k = 0; k < parts; ++k) b.m_jobs.push_back(encode_job(static_cast<std::uint32_t>(b.m_jobs.size()), robot, k));
  }
  b.m_first.push_back(b.m_jobs.size());
  return b;
}

std::vector<evo::Evaluation> BatchJobs::fold(const std::vector<evo::Evaluation>& results) const {
  if (results.size() != m_jobs.size())
    throw std::logic_error(std::to_string(results.size()) + " results for " + std::to_string(m_jobs.size()) + " jobs");
  std::vector<evo::Evaluation> out;
  for (std::size_t i = 0; i + 1 < m_first.size(); ++i) {
    if (!m_failure[i].empty()) {
      out.push_back({0.0, m_failure[i]});
      continue;
    }
    const auto from = results.begin() + static_cast<std::ptrdiff_t>(m_first[i]);
    const auto to = results.begin() + static_cast<std::ptrdiff_t>(m_first[i + 1]);
    out.push_back(evo::least_of_parts({from, to}));
  }
  return out;
}

evo::Evaluation evaluate_job(const Job& job, const evo::EvaluateOne& fn, const evo::EvaluationParts& reference) {
  if (job.part < 0) return evo::evaluate_guarded(fn, job.robot);
  return evo::evaluate_guarded([&](const robot::Robot& r) { return reference.part(r, job.part); }, job.robot);
}

}  // namespace adam::farm
