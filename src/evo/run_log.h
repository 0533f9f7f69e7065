#pragma once
// What a run reports per iteration and when it finds a better robot: plain data that the
// caller prints, writes to log.csv and turns into the report.

#include <cstdint>
#include <string>
#include <vector>

#include "evo/individual.h"

namespace adam::evo {

struct LogRow {
  int iteration = 0;              ///< 0 is the first population
  std::int64_t evaluations = 0;   ///< robots evaluated so far, this iteration's included
  double best = 0.0;              ///< fitness over the population after the iteration
  double median = 0.0;            ///< mean of the two middle values for an even population
  double mean = 0.0;
  double worst = 0.0;
  double mean_modules = 0.0;      ///< modules per robot, over the population
  int diversity = 0;              ///< distinct bodies in the population, in [1, population] (distinct_bodies)
  int invalid = 0;                ///< children of this iteration replaced by random robots
  int failed = 0;                 ///< evaluations of this iteration that failed (scored 0 with a reason)
  int verified = 0;               ///< robots of this iteration that also ran the reference conditions (verify_top): children, and members that climbed among the best
  double wall_seconds = 0.0;      ///< s; not computed here: the caller measures and sets it

  bool operator==(const LogRow&) const = default;
};

/// A robot better than every one before it, the moment it joined the population.
struct NewBest {
  int iteration = 0;
  std::uint64_t id = 0;
  double fitness = 0.0;
  robot::Robot robot;

  bool operator==(const NewBest&) const = default;
};

/// An evaluation that failed (it scored 0), and why: what the run's log shows of it.
struct Failure {
  int iteration = 0;
  std::uint64_t id = 0;
  std::string reason;
  bool operator==(const Failure&) const = default;
};

/// Robots that differ in tree shape, faces, orients or joint kinds, counting each body
/// once: angles and control values are ignored, so this counts body plans, not genomes.
int distinct_bodies(const std::vector<Individual>& population);

/// What a run's log adds up to.
struct LogTotals {
  int invalid = 0;  ///< children replaced by random robots
  int failed = 0;   ///< evaluations that failed
  int verified = 0;  ///< robots that also ran the reference conditions
};

LogTotals totals(const std::vector<LogRow>& log);

/// How many of `failures` are verified robots found fragile (is_fragile).
int count_fragile(const std::vector<Failure>& failures);

/// The statistics columns of `population`; iteration, evaluations, invalid, failed and
/// verified are left for the caller.
LogRow summarize(const std::vector<Individual>& population);

}  // namespace adam::evo
