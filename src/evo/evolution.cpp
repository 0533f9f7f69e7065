#include "evo/evolution.h"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "evo/detail/checkpoint.h"
#include "evo/detail/offspring.h"
#include "evo/detail/streams.h"
#include "evo/random_robot.h"

namespace adam::evo {

bool operator==(const GaState& a, const GaState& b) {
  return a.config == b.config && a.seed == b.seed && a.initialized == b.initialized && a.iteration == b.iteration &&
         a.next_id == b.next_id && a.evaluations == b.evaluations && a.population == b.population &&
         a.archive == b.archive && a.log == b.log && a.bests == b.bests && a.failures == b.failures && a.context == b.context;
}

namespace {

std::vector<Evaluation> evaluate_batch(Evaluator& evaluator, const std::vector<robot::Robot>& robots) {
  std::vector<Evaluation> out = evaluator.evaluate(robots);
  if (out.size() != robots.size())
    throw std::logic_error("the evaluator returned " + std::to_string(out.size()) + " results for " +
                           std::to_string(robots.size()) + " robots");
  for (auto& e : out) e = sanitized(std::move(e));
  return out;
}

// The children `which` (indices into the batch) also run the reference conditions; each
// keeps the least of its two fitnesses, a failure under them fails it, and so does a
// distance that `adam verify` would call fragile at `agreement` (judged_agreement).
void verify(Evaluator& evaluator, const std::vector<robot::Robot>& robots, const std::vector<std::size_t>& which,
            double agreement, std::vector<Evaluation>& results) {
  std::vector<robot::Robot> chosen;
  chosen.reserve(which.size());
  for (const std::size_t i : which) chosen.push_back(robots[i]);
  const std::vector<Evaluation> reference = evaluator.evaluate_reference(chosen);
  if (reference.size() != chosen.size())
    throw std::logic_error("the evaluator returned " + std::to_string(reference.size()) + " reference results for " +
                           std::to_string(chosen.size()) + " robots");
  for (std::size_t k = 0; k < which.size(); ++k)
    results[which[k]] = judged_agreement(least_of(results[which[k]], sanitized(reference[k])), agreement);
}

// Verifies the children of the batch that rank among the `top` best of the members and
// the batch together, by the fitness known so far, round after round (a verified child
// may fall back and let another in) until none of those is left unverified. Members rank
// ahead of children they tie with, children in batch order; one that went nowhere has
// nothing to verify. Returns which children it verified.
std::vector<bool> verify_best(Evaluator& evaluator, const std::vector<Individual>& members, const Config& config,
                              const std::vector<robot::Robot>& robots, std::vector<Evaluation>& results) {
  std::vector<bool> verified(results.size(), false);
  const int top = config.verify_top;
  if (top <= 0) return verified;
  for (;;) {
    std::vector<std::pair<double, std::ptrdiff_t>> ranked;  // fitness, child index or -1
    for (const auto& m : members) ranked.emplace_back(m.fitness, -1);
    for (std::size_t i = 0; i < results.size(); ++i)
      if (results[i].failure.empty()) ranked.emplace_back(results[i].fitness, static_cast<std::ptrdiff_t>(i));
    std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<std::size_t> which;
    for (std::size_t k = 0; k < ranked.size() && k < static_cast<std::size_t>(top); ++k) {
      const auto [fitness, child] = ranked[k];
      if (child >= 0 && !verified[static_cast<std::size_t>(child)] && fitness > 0)
        which.push_back(static_cast<std::size_t>(child));
    }
    if (which.empty()) return verified;
    std::sort(which.begin(), which.end());
    verify(evaluator, robots, which, config.verify_agreement, results);
    for (const std::size_t i : which) verified[i] = true;
  }
}

int count_of(const std::vector<bool>& flags) { return static_cast<int>(std::count(flags.begin(), flags.end(), true)); }

std::vector<double> fitness_of(const std::vector<Individual>& population) {
  std::vector<double> f;
  f.reserve(population.size());
  for (const auto& ind : population) f.push_back(ind.fitness);
  return f;
}

// Members that rank among the `top` best without having run the reference conditions
// (they climbed as the members above them were replaced) run them now and keep the least
// of their two fitnesses, round after round as children do, so that after every
// iteration the `top` best have all survived them. A failure under them fails the member
// and is recorded. Returns how many members it verified.
int verify_members(Evaluator& evaluator, GaState& state, int iteration) {
  std::vector<Individual>& population = state.population;
  int count = 0;
  for (;;) {
    const Ranking ranking = rank_by_fitness(fitness_of(population));
    std::vector<std::size_t> which;
    for (std::size_t k = 0; k < ranking.order.size() && k < static_cast<std::size_t>(state.config.verify_top); ++k) {
      const auto i = static_cast<std::size_t>(ranking.order[k]);
      if (!population[i].verified && population[i].fitness > 0) which.push_back(i);
    }
    if (which.empty()) return count;
    std::sort(which.begin(), which.end());
    std::vector<robot::Robot> robots;
    std::vector<Evaluation> results;
    std::vector<std::size_t> all;
    for (const std::size_t i : which) {
      all.push_back(robots.size());
      robots.push_back(population[i].robot);
      results.push_back({population[i].fitness, population[i].failure, population[i].farthest, population[i].nominal});
    }
    verify(evaluator, robots, all, state.config.verify_agreement, results);
    for (std::size_t k = 0; k < which.size(); ++k) {
      Individual& member = population[which[k]];
      member.fitness = results[k].fitness;
      member.failure = results[k].failure;
      member.farthest = farthest_of(results[k]);
      member.nominal = nominal_of(results[k]);
      member.verified = true;
      if (!member.failure.empty()) state.failures.push_back({iteration, member.id, member.failure});
      // the lineage shows the fitness the member has now
      const auto record = std::lower_bound(state.archive.begin(), state.archive.end(), member.id,
                                           [](const Record& r, std::uint64_t id) { return r.id < id; });
      if (record != state.archive.end() && record->id == member.id) record->fitness = member.fitness;
    }
    count += static_cast<int>(which.size());
  }
}

// the records of `wanted` and of all their ancestors, ascending id; `archive` ascends too,
// and parents are born before their children, so one pass from the end finds them all
std::vector<Record> ancestors_of(const std::vector<Record>& archive, std::set<std::uint64_t> wanted) {
  std::vector<Record> kept;
  for (auto it = archive.rbegin(); it != archive.rend() && !wanted.empty(); ++it) {
    if (wanted.erase(it->id) == 0) continue;
    kept.push_back(*it);
    wanted.insert(it->parents.begin(), it->parents.end());
  }
  return {kept.rbegin(), kept.rend()};
}

// the ranking that parents and replaced members are drawn by
Ranking breeding_ranking(const std::vector<Individual>& population, const Config& config, int iteration) {
  if (!config.protect_new_bodies) return rank_by_fitness(fitness_of(population));
  std::vector<int> age;
  age.reserve(population.size());
  for (const auto& ind : population) age.push_back(iteration - ind.body_born);
  return rank_by_fitness_and_age(fitness_of(population), age);
}

}  // namespace

core::Result<Evolution> Evolution::create(const Config& config, std::uint64_t seed) {
  core::Diagnostics problems = validate(config);
  if (!problems.empty()) return problems;
  GaState state;
  state.config = config;
  state.seed = seed;
  return Evolution(std::move(state));
}

core::Result<Evolution> Evolution::restore(std::string_view checkpoint, const std::string& file) {
  core::Result<GaState> state = decode_checkpoint(checkpoint, file);
  if (!state) return state.diagnostics();
  return Evolution(std::move(state).value());
}

std::string Evolution::checkpoint() const { return encode_checkpoint(m_state); }

const LogRow& Evolution::initialize(Evaluator& evaluator) {
  if (m_state.initialized) throw std::logic_error("the run is already initialized");
  const Config& c = m_state.config;
  std::vector<robot::Robot> robots;
  for (int i = 0; i < c.population; ++i) {
    core::Rng rng = stream(m_state.seed, 0, i, Purpose::initial_robot);
    robots.push_back(random_robot(rng, c));
  }
  std::vector<Evaluation> results = evaluate_batch(evaluator, robots);
  LogRow counts;
  const std::vector<bool> verified = verify_best(evaluator, {}, c, robots, results);
  counts.verified = count_of(verified);

  for (std::size_t i = 0; i < robots.size(); ++i) {
    Individual ind{m_state.next_id++, {}, Operator::random, 0, std::move(robots[i]), results[i].fitness,
                   results[i].failure};
    ind.verified = verified[i];
    ind.farthest = farthest_of(results[i]);
    ind.nominal = nominal_of(results[i]);
    if (!ind.failure.empty()) {
      ++counts.failed;
      m_state.failures.push_back({0, ind.id, ind.failure});
    }
    m_state.archive.push_back(record_of(ind));
    m_state.population.push_back(std::move(ind));
  }
  const Individual& best = this->best();
  m_state.bests.push_back({0, best.id, best.fitness, best.robot});
  m_state.evaluations += c.population;
  m_state.initialized = true;
  m_state.iteration = 0;

  LogRow row = summarize(m_state.population);
  row.iteration = 0;
  row.evaluations = m_state.evaluations;
  row.failed = counts.failed;
  row.verified = counts.verified;
  m_state.log.push_back(row);
  return m_state.log.back();
}

const LogRow& Evolution::step(Evaluator& evaluator) {
  if (!m_state.initialized) throw std::logic_error("step() before initialize()");
  if (finished()) throw std::logic_error("the run has finished");
  const Config& c = m_state.config;
  const int iteration = m_state.iteration + 1;

  // 1. all children from the population as it is now
  const Ranking ranking = breeding_ranking(m_state.population, c, iteration);
  std::vector<Child> children;
  std::vector<robot::Robot> robots;
  for (int k = 0; k < c.population; ++k) {
    children.push_back(make_child(m_state.population, ranking, c, m_state.seed, iteration, k));
    robots.push_back(children.back().robot);
  }

  // 2. one batch; nothing has changed yet if it throws. The children that would rank
  //    among the verify_top best also run the reference conditions
  std::vector<Evaluation> results = evaluate_batch(evaluator, robots);
  const std::vector<bool> verified = verify_best(evaluator, m_state.population, c, robots, results);

  // 3. insert in child order, each replacing a member drawn by rank from the population
  //    as the previous insertions left it; into a copy, as step 4 evaluates again and
  //    the run must not change if that throws
  GaState next = m_state;
  int invalid = 0, failed = 0;
  double best = this->best().fitness;
  for (std::size_t k = 0; k < children.size(); ++k) {
    Child& child = children[k];
    Individual ind{next.next_id++, std::move(child.parents), child.op, iteration, std::move(child.robot),
                   results[k].fitness, results[k].failure, child.body_born, verified[k],
                   farthest_of(results[k]), nominal_of(results[k])};
    if (child.replaced_invalid) ++invalid;
    if (!ind.failure.empty()) {
      ++failed;
      next.failures.push_back({iteration, ind.id, ind.failure});
    }
    next.archive.push_back(record_of(ind));
    core::Rng rng = stream(next.seed, iteration, static_cast<int>(k), Purpose::replacement);
    const int victim = select_replaced(breeding_ranking(next.population, c, iteration), rng);
    if (ind.fitness > best) {
      best = ind.fitness;
      next.bests.push_back({iteration, ind.id, ind.fitness, ind.robot});
    }
    next.population[static_cast<std::size_t>(victim)] = std::move(ind);
  }

  // 4. members that climbed among the verify_top best unverified run the reference
  //    conditions now, so that the best the run reports have all survived them
  const std::size_t failures_before = next.failures.size();
  const int promoted = c.verify_top > 0 ? verify_members(evaluator, next, iteration) : 0;
  failed += static_cast<int>(next.failures.size() - failures_before);

  // 5. forget who no member descends from
  std::set<std::uint64_t> living;
  for (const auto& ind : next.population) living.insert(ind.id);
  next.archive = ancestors_of(next.archive, std::move(living));

  next.evaluations += c.population;
  next.iteration = iteration;
  LogRow row = summarize(next.population);
  row.iteration = iteration;
  row.evaluations = next.evaluations;
  row.invalid = invalid;
  row.failed = failed;
  row.verified = count_of(verified) + promoted;
  next.log.push_back(row);
  m_state = std::move(next);
  return m_state.log.back();
}

Ranking Evolution::ranking() const { return rank_by_fitness(fitness_of(m_state.population)); }

const Individual& Evolution::best() const {
  if (m_state.population.empty()) throw std::logic_error("best() of an empty population");
  return m_state.population[static_cast<std::size_t>(ranking().order.front())];
}

std::vector<const Individual*> Evolution::top(int n) const {
  const Ranking r = ranking();
  std::vector<const Individual*> out;
  for (std::size_t i = 0; i < r.order.size() && static_cast<int>(i) < n; ++i)
    out.push_back(&m_state.population[static_cast<std::size_t>(r.order[i])]);
  return out;
}

std::vector<Record> Evolution::ancestry(std::uint64_t id) const { return ancestors_of(m_state.archive, {id}); }

void Evolution::set_wall_seconds(double seconds) {
  if (!m_state.log.empty()) m_state.log.back().wall_seconds = seconds;
}

}  // namespace adam::evo
