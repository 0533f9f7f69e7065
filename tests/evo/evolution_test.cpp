#include "evo/evolution.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "evo_test_util.h"

namespace adam::evo {
namespace {

using testing::analytic_fitness;
using testing::small_config;
using testing::valid_under;

Evolution run_to_end(const Config& c, std::uint64_t seed, Evaluator& evaluator) {
  auto run = Evolution::create(c, seed);
  EXPECT_TRUE(run.ok());
  run->initialize(evaluator);
  while (!run->finished()) run->step(evaluator);
  return std::move(run).value();
}

TEST(Evolution, ImprovesAnAnalyticFitness) {
  FunctionEvaluator eval(analytic_fitness);
  const Config c = small_config(30, 40);
  const Evolution run = run_to_end(c, 1, eval);
  const auto& log = run.log();
  ASSERT_EQ(log.size(), 41u);
  EXPECT_GT(log.back().best, log.front().best + 5.0) << log.front().best << " -> " << log.back().best;
  EXPECT_GT(log.back().mean, log.front().mean + 2.0) << log.front().mean << " -> " << log.back().mean;
  EXPECT_GT(log.back().mean_modules, log.front().mean_modules);
  for (std::size_t i = 1; i < log.size(); ++i) EXPECT_GE(log[i].best, log[i - 1].best);  // the best is kept
}

TEST(Evolution, ProtectingNewBodiesRanksByBodyAgeAndKeepsTheBest) {
  FunctionEvaluator eval(analytic_fitness);
  Config c = small_config(30, 15);
  c.protect_new_bodies = 1;
  auto protecting = Evolution::create(c, 2);
  protecting->initialize(eval);
  int inherited = 0;  // members, over the iterations, whose body is older than they are
  while (!protecting->finished()) {
    protecting->step(eval);
    for (const auto& ind : protecting->population()) {
      EXPECT_LE(ind.body_born, ind.born);
      EXPECT_GE(ind.body_born, 0);
      inherited += ind.body_born < ind.born;
    }
  }
  c.protect_new_bodies = 0;
  const Evolution plain = run_to_end(c, 2, eval);
  EXPECT_NE(protecting->population(), plain.population());  // the setting is read
  const auto& log = protecting->log();
  for (std::size_t i = 1; i < log.size(); ++i) EXPECT_GE(log[i].best, log[i - 1].best);  // the best is kept
  EXPECT_GT(log.back().best, log.front().best + 2.0);
  // bodies older than their members are what the ranking reads
  EXPECT_GT(inherited, 10);
}

TEST(Evolution, LogRowsCountWhatHappened) {
  FunctionEvaluator eval(analytic_fitness);
  Config c = small_config(16, 8);
  c.max_modules = 9;
  c.mutation.grow_rate = 0.6;
  const Evolution run = run_to_end(c, 2, eval);
  int invalid = 0;
  for (std::size_t i = 0; i < run.log().size(); ++i) {
    const LogRow& row = run.log()[i];
    EXPECT_EQ(row.iteration, static_cast<int>(i));
    EXPECT_EQ(row.evaluations, static_cast<std::int64_t>(16 * (i + 1)));
    EXPECT_LE(row.worst, row.median);
    EXPECT_LE(row.median, row.best);
    EXPECT_GE(row.diversity, 1);
    EXPECT_LE(row.diversity, 16);
    EXPECT_EQ(row.failed, 0);
    invalid += row.invalid;
  }
  EXPECT_EQ(run.log()[0].invalid, 0);
  EXPECT_GT(invalid, 0);
  // replaced children appear in the population records as such
  int replaced_members = 0;
  for (const auto& r : run.state().archive) replaced_members += r.op == Operator::replaced_invalid;
  EXPECT_LE(replaced_members, invalid);
  for (const auto& ind : run.population()) EXPECT_TRUE(valid_under(ind.robot, c));
}

TEST(Evolution, SameSeedSameRunOtherSeedOtherRun) {
  FunctionEvaluator eval(analytic_fitness);
  const Config c = small_config(12, 6);
  const Evolution a = run_to_end(c, 7, eval);
  const Evolution b = run_to_end(c, 7, eval);
  const Evolution other = run_to_end(c, 8, eval);
  EXPECT_EQ(a.log(), b.log());
  EXPECT_TRUE(robot::identical(a.best().robot, b.best().robot));
  EXPECT_EQ(a.checkpoint(), b.checkpoint());
  EXPECT_FALSE(robot::identical(a.best().robot, other.best().robot));
  EXPECT_NE(a.log(), other.log());
}

TEST(Evolution, IdsParentsAndBirths) {
  FunctionEvaluator eval(analytic_fitness);
  const Config c = small_config(10, 5);
  const Evolution run = run_to_end(c, 3, eval);
  const GaState& s = run.state();
  EXPECT_EQ(s.next_id, 60u);  // 10 random + 5 iterations of 10 children
  EXPECT_EQ(s.evaluations, 60);
  std::set<std::uint64_t> ids;
  for (const auto& ind : s.population) {
    EXPECT_TRUE(ids.insert(ind.id).second);
    EXPECT_EQ(static_cast<int>(ind.id / 10), ind.born);  // ids run in order of birth
    for (auto p : ind.parents) EXPECT_LT(p, ind.id);
  }
  // the archive holds every member and every ancestor of one
  std::set<std::uint64_t> archived;
  for (const auto& r : s.archive) archived.insert(r.id);
  for (const auto& r : s.archive)
    for (auto p : r.parents) EXPECT_TRUE(archived.count(p)) << p;
  for (auto id : ids) EXPECT_TRUE(archived.count(id));
  EXPECT_LT(s.archive.size(), 60u);  // forgotten: those with no living descendant
}

TEST(Evolution, TheLineageOfTheBestReachesTheFirstPopulation) {
  FunctionEvaluator eval(analytic_fitness);
  const Evolution run = run_to_end(small_config(12, 10), 4, eval);
  const Individual& best = run.best();
  const std::vector<Record> line = run.ancestry(best.id);
  ASSERT_FALSE(line.empty());
  EXPECT_EQ(line.back().id, best.id);
  EXPECT_EQ(line.back().fitness, best.fitness);
  std::set<std::uint64_t> in_line;
  for (const auto& r : line) in_line.insert(r.id);
  bool reaches_start = false;
  for (const auto& r : line) {
    for (auto p : r.parents) EXPECT_TRUE(in_line.count(p)) << "parent " << p << " of " << r.id;
    if (r.parents.empty()) {
      EXPECT_TRUE(r.op == Operator::random || r.op == Operator::replaced_invalid);
      reaches_start |= r.born == 0;
    }
  }
  EXPECT_EQ(line.back().parents, best.parents);
  // for this seed the best descends from the first population
  EXPECT_TRUE(reaches_start);
  EXPECT_TRUE(run.ancestry(999999).empty());
}

TEST(Evolution, NewBestsAreStrictImprovementsAndEndAtTheBest) {
  FunctionEvaluator eval(analytic_fitness);
  const Evolution run = run_to_end(small_config(12, 10), 5, eval);
  const auto& bests = run.bests();
  ASSERT_GE(bests.size(), 2u);
  EXPECT_EQ(bests.front().iteration, 0);
  for (std::size_t i = 1; i < bests.size(); ++i) {
    EXPECT_GT(bests[i].fitness, bests[i - 1].fitness);
    EXPECT_GE(bests[i].iteration, bests[i - 1].iteration);
    EXPECT_EQ(analytic_fitness(bests[i].robot).fitness, bests[i].fitness);
  }
  EXPECT_EQ(bests.back().fitness, run.best().fitness);
  EXPECT_EQ(bests.back().id, run.best().id);
}

TEST(Evolution, MisuseIsAnError) {
  FunctionEvaluator eval(analytic_fitness);
  auto run = Evolution::create(small_config(4, 1), 1);
  ASSERT_TRUE(run.ok());
  EXPECT_THROW(run->step(eval), std::logic_error);
  run->initialize(eval);
  EXPECT_THROW(run->initialize(eval), std::logic_error);
  run->step(eval);
  EXPECT_TRUE(run->finished());
  EXPECT_THROW(run->step(eval), std::logic_error);

  Config bad;
  bad.population = 0;
  const auto refused = Evolution::create(bad, 1);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.diagnostics()[0].message, "population 0 outside [2, 10000]");
}

// an evaluator that returns what it is told, to check the rules on results
class Scripted final : public Evaluator {
 public:
  std::vector<Evaluation> evaluate(const std::vector<robot::Robot>& robots) override {
    if (wrong_count) return {};
    if (fail) throw std::runtime_error("out of cheese");
    std::vector<Evaluation> out;
    for (std::size_t i = 0; i < robots.size(); ++i)
      out.push_back(i == 0 ? Evaluation{std::nan(""), ""} : i == 1 ? Evaluation{5.0, "fell over"} : Evaluation{1.0, ""});
    return out;
  }
  bool wrong_count = false;
  bool fail = false;
};

TEST(Evolution, FailuresScoreZeroAndAThrowingEvaluatorChangesNothing) {
  Scripted eval;
  auto run = Evolution::create(small_config(6, 3), 1);
  ASSERT_TRUE(run.ok());
  const LogRow& row = run->initialize(eval);
  EXPECT_EQ(row.failed, 2);
  EXPECT_EQ(run->population()[0].fitness, 0.0);
  EXPECT_EQ(run->population()[0].failure, "fitness nan is not finite");
  EXPECT_EQ(run->population()[1].fitness, 0.0);
  EXPECT_EQ(run->population()[1].failure, "fell over");
  EXPECT_EQ(row.best, 1.0);
  // the run keeps every failure and its reason, checkpoint included
  const std::vector<Failure> want = {{0, 0, "fitness nan is not finite"}, {0, 1, "fell over"}};
  EXPECT_EQ(run->failures(), want);
  EXPECT_EQ(Evolution::restore(run->checkpoint())->failures(), want);

  const std::string before = run->checkpoint();
  eval.fail = true;
  EXPECT_THROW(run->step(eval), std::runtime_error);
  EXPECT_EQ(run->checkpoint(), before);
  eval.fail = false;
  eval.wrong_count = true;
  EXPECT_THROW(run->step(eval), std::logic_error);
  EXPECT_EQ(run->checkpoint(), before);
}

// the analytic fitness, and under the reference conditions a share of it that depends on
// the robot (a robot that is fragile there goes less far); it keeps every batch it is given
class Recording final : public Evaluator {
 public:
  // by module count: 3 and 9 go a little less far, 6 a quarter as far, 1, 4 and 7 blow up
  static Evaluation reference_of(const robot::Robot& r) {
    Evaluation e = analytic_fitness(r);
    if (r.modules.size() % 3 == 0) e.fitness *= r.modules.size() % 2 == 0 ? 0.25 : 0.8;
    if (r.modules.size() % 3 == 1) e = {0.0, "blew up (under dt/4)"};
    return e;
  }
  std::vector<Evaluation> evaluate(const std::vector<robot::Robot>& robots) override {
    own.push_back(robots);
    std::vector<Evaluation> out;
    for (const auto& r : robots) out.push_back(analytic_fitness(r));
    return out;
  }
  std::vector<Evaluation> evaluate_reference(const std::vector<robot::Robot>& robots) override {
    reference.push_back(robots);
    std::vector<Evaluation> out;
    for (const auto& r : robots) out.push_back(reference_of(r));
    return out;
  }
  std::vector<std::vector<robot::Robot>> own, reference;
};

// the children's final fitnesses, ranked with the members as the evolution ranks them
// (members first among equals, then children in batch order): the N-th best fitness, and
// the children among the N best
std::pair<double, std::set<std::size_t>> top_of(const std::vector<Individual>& members,
                                                 const std::vector<Evaluation>& children, std::size_t n) {
  std::vector<std::pair<double, std::ptrdiff_t>> ranked;
  for (const auto& m : members) ranked.emplace_back(m.fitness, -1);
  for (std::size_t i = 0; i < children.size(); ++i)
    if (children[i].failure.empty()) ranked.emplace_back(children[i].fitness, static_cast<std::ptrdiff_t>(i));
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::set<std::size_t> in;
  for (std::size_t k = 0; k < n && k < ranked.size(); ++k)
    if (ranked[k].second >= 0) in.insert(static_cast<std::size_t>(ranked[k].second));
  return {ranked[std::min(n, ranked.size()) - 1].first, in};
}

TEST(Evolution, ChildrenThatWouldRankAmongTheBestAlsoRunTheReferenceConditions) {
  Config c = small_config(12, 8);
  c.verify_top = 3;
  c.max_random_modules = 9;
  c.verify_agreement = 0.75;  // adam verify's robust ratio
  Recording eval;
  auto run = Evolution::create(c, 3);
  ASSERT_TRUE(run.ok());
  const auto own_of = [](const robot::Robot& r) { return analytic_fitness(r).fitness; };
  // a robot's fitness once verified: the least of both, or the failure, or fragile when
  // the reference distance is under verify_agreement (0.75) times its own, the nominal
  // one, and 2 cm or more short of it (it is never farther here)
  const auto least = [&](const robot::Robot& r) {
    const Evaluation ref = Recording::reference_of(r);
    if (!ref.failure.empty()) return ref;
    const double own = own_of(r), lo = std::min(own, ref.fitness);
    return lo < 0.75 * own && own - lo >= 0.02 ? Evaluation{0.0, "fragile"} : Evaluation{lo, ""};
  };
  // the reason without its figures
  const auto kind_of = [](const std::string& failure) { return failure.substr(0, failure.find(':')); };

  int lowered = 0, failed = 0, fragile = 0, passed_over = 0, climbed = 0;
  std::vector<Individual> before;
  for (int it = 0; it <= c.iterations; ++it) {
    const std::uint64_t first_id = run->state().next_id;
    const std::size_t reference_batches = eval.reference.size();
    if (it == 0) run->initialize(eval);
    else run->step(eval);
    const auto& children = eval.own.back();
    std::vector<robot::Robot> checked;  // every robot that ran the reference conditions in this iteration
    for (std::size_t b = reference_batches; b < eval.reference.size(); ++b)
      checked.insert(checked.end(), eval.reference[b].begin(), eval.reference[b].end());
    const auto was_checked = [&](const robot::Robot& r) {
      return std::find(checked.begin(), checked.end(), r) != checked.end();
    };
    EXPECT_EQ(run->log().back().verified, static_cast<int>(checked.size())) << "iteration " << it;
    for (const auto& r : checked) {
      const Evaluation ref = Recording::reference_of(r);
      if (!ref.failure.empty()) ++failed;
      else if (!least(r).failure.empty()) ++fragile;
      else if (ref.fitness < own_of(r)) ++lowered;
    }
    // the children's fitness at their birth, where the ones among the three best of the
    // members and the batch together ran the reference conditions
    std::vector<Evaluation> final;
    for (const auto& r : children) final.push_back(was_checked(r) ? least(r) : analytic_fitness(r));
    const auto [third, best] = top_of(before, final, 3);
    const double members_third = before.empty() ? 0.0 : top_of(before, {}, 3).first;
    for (std::size_t k = 0; k < children.size(); ++k) {
      if (best.count(k) && own_of(children[k]) > 0) {
        EXPECT_TRUE(was_checked(children[k])) << "iteration " << it << ", child " << k;
      }
      if (!before.empty() && !best.count(k) && own_of(children[k]) > members_third) ++passed_over;
    }
    // every member's fitness is its own, or the least of both once verified; after each
    // iteration the three best are verified, members that climbed there included
    const auto& members = run->population();
    for (const auto& ind : members) {
      const Evaluation want = ind.verified ? least(ind.robot) : analytic_fitness(ind.robot);
      EXPECT_EQ(ind.fitness, want.fitness) << "iteration " << it << ", member " << ind.id;
      EXPECT_EQ(kind_of(ind.failure), want.failure);
      if (ind.verified && ind.id < first_id && was_checked(ind.robot)) ++climbed;
    }
    for (const Individual* ind : run->top(3))
      EXPECT_TRUE(ind->verified || ind->fitness == 0) << "iteration " << it << ", member " << ind->id;
    // and nothing else ran them: each robot checked was a child among the best at its
    // birth, or is a member now
    for (const auto& r : checked) {
      const bool child_among_best = std::find(children.begin(), children.end(), r) != children.end() && own_of(r) >= third;
      const bool member = std::any_of(members.begin(), members.end(), [&](const Individual& m) { return m.robot == r; });
      EXPECT_TRUE(child_among_best || member) << "iteration " << it;
    }
    before = members;
  }
  EXPECT_GT(lowered, 0);  // or the test would show nothing
  EXPECT_GT(failed, 0);
  EXPECT_GT(fragile, 0);
  EXPECT_GT(passed_over, 0);  // above the third best member, but not among the three best with its batch
  EXPECT_GT(climbed, 0);      // a member born earlier verified as it climbed among the three best
  for (const auto& x : run->failures())
    if (kind_of(x.reason) == "fragile")
      EXPECT_EQ(x.reason.find("fragile: its episodes went "), 0u) << x.reason;
    else
      EXPECT_EQ(x.reason, "blew up (under dt/4)");
  EXPECT_EQ(static_cast<int>(run->failures().size()), failed + fragile);

  // without verify_agreement no robot is fragile: the quarter distances are kept
  Recording lenient;
  c.verify_agreement = 0;
  auto kept = Evolution::create(c, 3);
  kept->initialize(lenient);
  int quartered = 0;  // verified members of 6 modules that kept a distance
  for (;;) {
    for (const auto& ind : kept->population())
      if (ind.verified && ind.robot.modules.size() == 6 && ind.fitness > 0) ++quartered;
    if (kept->finished()) break;
    kept->step(lenient);
  }
  for (const auto& x : kept->failures()) EXPECT_EQ(x.reason, "blew up (under dt/4)");
  EXPECT_GT(quartered, 0);

  // and none of it without verify_top
  Recording plain;
  c.verify_top = 0;
  auto off = Evolution::create(c, 7);
  off->initialize(plain);
  while (!off->finished()) off->step(plain);
  EXPECT_TRUE(plain.reference.empty());
  for (const auto& row : off->log()) EXPECT_EQ(row.verified, 0);
}

TEST(Evolution, AnIterationThatFailsWhileVerifyingMembersChangesNothing) {
  // the reference conditions fail for any robot born before this iteration's children
  class FailsOnMembers final : public Evaluator {
   public:
    std::vector<Evaluation> evaluate(const std::vector<robot::Robot>& robots) override {
      latest = robots;
      return inner.evaluate(robots);
    }
    std::vector<Evaluation> evaluate_reference(const std::vector<robot::Robot>& robots) override {
      for (const auto& r : robots)
        if (std::find(latest.begin(), latest.end(), r) == latest.end()) throw std::runtime_error("worker lost");
      return inner.evaluate_reference(robots);
    }
    Recording inner;
    std::vector<robot::Robot> latest;
  };
  Config c = small_config(12, 40);
  c.verify_top = 3;
  c.max_random_modules = 9;
  FailsOnMembers eval;
  auto run = Evolution::create(c, 7);
  run->initialize(eval);
  bool threw = false;
  while (!run->finished() && !threw) {
    const std::string before = run->checkpoint();
    try {
      run->step(eval);
    } catch (const std::runtime_error& e) {
      threw = true;
      EXPECT_STREQ(e.what(), "worker lost");
      EXPECT_EQ(run->checkpoint(), before);
    }
  }
  EXPECT_TRUE(threw);  // a member climbed among the three best in some iteration
}

TEST(Evolution, WithoutReferenceConditionsVerifyTopIsALogicError) {
  FunctionEvaluator eval(analytic_fitness);
  Config c = small_config(4, 2);
  c.verify_top = 2;
  auto run = Evolution::create(c, 1);
  EXPECT_THROW(run->initialize(eval), std::logic_error);
  EXPECT_FALSE(run->initialized());
}

TEST(Evolution, WallSecondsAreTheCallers) {
  FunctionEvaluator eval(analytic_fitness);
  auto run = Evolution::create(small_config(4, 2), 1);
  run->initialize(eval);
  EXPECT_EQ(run->log().back().wall_seconds, 0.0);
  run->set_wall_seconds(1.25);
  EXPECT_EQ(run->log().back().wall_seconds, 1.25);
}

TEST(Individual, OperatorNamesRoundTrip) {
  EXPECT_EQ(operator_name(Operator::crossover_mutation), "crossover+mutation");
  EXPECT_EQ(operator_name(Operator::replaced_invalid), "replaced-invalid");
  for (int i = 0; i < kOperatorCount; ++i) {
    const auto op = static_cast<Operator>(i);
    EXPECT_EQ(operator_from_name(operator_name(op)), op);
  }
  EXPECT_FALSE(operator_from_name("cloning").has_value());
}

TEST(Evaluator, ExceptionsBecomeFailures) {
  FunctionEvaluator eval([](const robot::Robot&) -> Evaluation { throw std::runtime_error("no physics"); });
  const auto out = eval.evaluate({robot::Robot{}});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].fitness, 0.0);
  EXPECT_EQ(out[0].failure, "evaluation failed: no physics");
}

}  // namespace
}  // namespace adam::evo
