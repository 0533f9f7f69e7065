// The runs a summary reads: from an experiment folder or from run folders, each checked to
// be finished and to differ from its variant's other runs in nothing but its seed; the
// tables it writes; and how it describes a winner's body.

#include "runs/summary_runs.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "evo/evo_test_util.h"
#include "runs/experiment_folder.h"
#include "runs/run_session.h"
#include "script/script.h"
#include "support/files.h"

namespace adam::runs {
namespace {

namespace fs = std::filesystem;

// a run by the evo tests' fitness (no physics), stopped after `steps` steps, or finished
void make_run(const std::string& dir, const RunConfig& config, const std::string& name, int steps = 1000,
              bool verified = false) {
  auto s = RunSession::start(dir, config, name);
  ASSERT_TRUE(s.ok()) << core::format_all(s.diagnostics());
  evo::FunctionEvaluator evaluator(evo::testing::analytic_fitness, evo::one_part(evo::testing::analytic_fitness));
  s->set_baselines({{"caterpillar", 0.5, ""}, {"quadruped", 0.25, ""}});
  for (int k = 0; k < steps && !s->evolution().finished(); ++k) ASSERT_TRUE(s->step(evaluator).ok());
  if (s->evolution().finished()) {
    // as adam evolve records it: the winner found fragile by one condition
    const evo::Individual& best = s->evolution().best();
    if (verified) s->set_hall_of_fame({{1, best.id, best.fitness, false, 0.42, "exact solver"}});
    ASSERT_TRUE(s->finish().ok());
  }
}

const char* const kExperiment = R"(name = "small"
seeds = [3, 1]
[base.evolution]
population = 6
iterations = 2
[[variant]]
name = "a"
[[variant]]
name = "b, with commas"
evolution.crossover_rate = 0.0
)";

class SummaryRuns : public ::testing::Test {
 protected:
  // the experiment's folder with every run made, but `skip` left out and `stop` stopped early
  std::string experiment(const std::string& skip = "", const std::string& stop = "") {
    const auto e = parse_experiment(kExperiment, "small.toml");
    EXPECT_TRUE(e.ok()) << core::format_all(e.diagnostics());
    const std::string dir = tmp / "small";
    EXPECT_TRUE(create_experiment_folder(dir, *e).ok());
    for (const auto seed : e->seeds)
      for (const auto& v : e->variants) {
        const std::string run = experiment_run_dir(dir, v, seed);
        if (run == dir + "/" + skip) continue;
        make_run(run, run_config(v, seed), v.name, run == dir + "/" + stop ? 1 : 1000);
      }
    return dir;
  }
  std::string problems(const std::vector<std::string>& dirs) {
    const auto r = read_summary_runs(dirs);
    EXPECT_FALSE(r.ok());
    return core::format_all(r.diagnostics());
  }
  testing::TempDir tmp;
};

TEST_F(SummaryRuns, TheWinnersVerdictComesFromTheRunsRecord) {
  const auto e = parse_experiment(kExperiment, "small.toml");
  ASSERT_TRUE(e.ok());
  const std::string dir = tmp / "verified";
  make_run(dir, run_config(e->variants[0], 1), "a", 1000, true);
  const auto r = read_summary_runs({dir});
  ASSERT_TRUE(r.ok()) << core::format_all(r.diagnostics());
  ASSERT_EQ(r->variants.size(), 1u);
  EXPECT_EQ(r->variants[0].runs[0].verdict, "fragile");
  EXPECT_NE(summary_csv(*r, tmp.path()).find(",fragile,verified\n"), std::string::npos) << summary_csv(*r, tmp.path());
}

TEST_F(SummaryRuns, AnExperimentFolderGivesItsVariantsAndTheirRunsBySeed) {
  const std::string dir = experiment();
  const auto r = read_summary_runs({dir});
  ASSERT_TRUE(r.ok()) << core::format_all(r.diagnostics());
  EXPECT_EQ(r->title, "small");
  ASSERT_EQ(r->variants.size(), 2u);
  EXPECT_EQ(r->variants[1].name, "b, with commas");
  EXPECT_EQ(r->variants[1].keys, std::vector<std::string>{"evolution.crossover_rate"});
  ASSERT_EQ(r->variants[0].runs.size(), 2u);
  EXPECT_EQ(r->variants[0].runs[0].seed, 1u) << "by seed";
  EXPECT_EQ(r->variants[0].runs[1].seed, 3u);
  const RunDigest& run = r->variants[0].runs[0];
  EXPECT_EQ(run.iterations, 2);
  EXPECT_EQ(run.evaluations, 18);
  EXPECT_EQ(run.log.size(), 3u);
  EXPECT_EQ(run.best, run.log.back().best);
  EXPECT_EQ(run.verdict, kNotVerified);
  EXPECT_EQ(run.body.modules, static_cast<int>(run.winner.modules.size()));

  const std::string csv = summary_csv(*r, dir + "/summary");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "variant,seed,best,evaluations,wall_seconds,iterations,modules,rigid,elastic,powered,limbs,body_length,"
            "speed_body_lengths_per_s,verdict,folder");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_NE(csv.find("\n\"b, with commas\",1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",not verified,../runs/b-with-commas/seed-3\n"), std::string::npos) << csv;
  const std::string curves = curves_csv(*r);
  EXPECT_EQ(curves.substr(0, curves.find('\n')), "variant,seed,iteration,evaluations,best,median,mean");
  EXPECT_EQ(std::count(curves.begin(), curves.end(), '\n'), 1 + 4 * 3);
  EXPECT_NE(curves.find("\na,3,2,18,"), std::string::npos) << curves;
}

TEST_F(SummaryRuns, AnUnfinishedOrMissingRunIsNamedWithHowToFinishIt) {
  const std::string stopped = experiment("runs/b-with-commas/seed-3", "runs/a/seed-1");
  const std::string text = problems({stopped});
  EXPECT_NE(text.find(stopped + "/runs/a/seed-1: error: is not a finished run: iteration 0 of 2; finish the experiment "
                                "with 'adam experiment --resume " + stopped + "'"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find(stopped + "/runs/b-with-commas/seed-3: error: is not a run folder (no such folder); finish the "
                                "experiment with"),
            std::string::npos)
      << text;
  // a run folder stopped early, and a folder that is neither kind
  make_run(tmp / "loose", RunConfig{}, "demo", 0);
  EXPECT_NE(problems({tmp / "loose"}).find(tmp / "loose: error: is not a finished run: it stopped before its first "
                                                  "checkpoint; finish it with 'adam evolve --resume " + tmp / "loose'"),
            std::string::npos);
  fs::create_directories(tmp / "empty");
  EXPECT_EQ(problems({tmp / "empty"}), tmp / "empty: error: is neither an experiment folder (no experiment.toml) nor a "
                                              "run folder (no config.toml)\n");
}

TEST_F(SummaryRuns, ARunWhoseConfigIsNotItsVariantsIsNamedWithTheKey) {
  const std::string dir = experiment();
  // someone ran seed 3 of variant a again with a larger population
  RunConfig other = run_config(parse_experiment(kExperiment, "x")->variants[0], 3);
  other.evolution.population = 8;
  fs::remove_all(dir + "/runs/a/seed-3");
  make_run(dir + "/runs/a/seed-3", other, "a");
  EXPECT_EQ(problems({dir}), dir + "/runs/a/seed-3/config.toml: error: evolution.population is 8, but variant 'a' of " +
                                 dir + "/experiment.toml runs with 6: a run of an experiment has its variant's config\n");
}

TEST_F(SummaryRuns, RunFoldersAreGroupedByTheirConfigsName) {
  RunConfig c;
  c.evolution = evo::testing::small_config(6, 2);
  c.seed = 1;
  make_run(tmp / "demo-1", c, "demo");
  c.seed = 2;
  c.evolution.workers = 3;  // changes no result: not a difference
  make_run(tmp / "demo-2", c, "demo");
  c.evolution.workers = 0;
  c.evolution.crossover_rate = 0.0;
  make_run(tmp / "mut-1", c, "mutation");
  const auto r = read_summary_runs({tmp / "demo-1", tmp / "demo-2", tmp / "mut-1"});
  ASSERT_TRUE(r.ok()) << core::format_all(r.diagnostics());
  EXPECT_EQ(r->title, "demo + mutation");
  ASSERT_EQ(r->variants.size(), 2u);
  EXPECT_EQ(r->variants[0].runs.size(), 2u);
  EXPECT_EQ(r->variants[0].keys, std::vector<std::string>{"evolution.crossover_rate"}) << "what tells them apart";

  // a run of the same name but another population is not the same variant
  c.seed = 3;
  c.evolution.crossover_rate = 0.5;
  c.evolution.population = 7;
  make_run(tmp / "demo-3", c, "demo");
  EXPECT_EQ(problems({tmp / "demo-1", tmp / "demo-3"}),
            tmp / "demo-3/config.toml: error: evolution.population is 7, but 6 in " + tmp /
                "demo-1: the runs of variant 'demo' may differ only in their seed\n");
  EXPECT_EQ(problems({tmp / "demo-1", tmp / "demo-1/"}), tmp / "demo-1/: error: is given twice (also as " + tmp / "demo-1)\n");
  fs::copy(tmp / "demo-1", tmp / "copy", fs::copy_options::recursive);
  EXPECT_EQ(problems({tmp / "demo-1", tmp / "copy"}),
            tmp / "copy: error: is seed 1 of variant 'demo' again (also " + tmp / "demo-1)\n");
}

TEST(Morphology, CountsModulesKindsLimbsAndLength) {
  const auto body = [](const char* file) {
    const auto text = testing::read_file(testing::source_path(file));
    const auto loaded = script::load(text, file);
    EXPECT_TRUE(loaded.ok()) << file;
    return morphology(loaded->robot, {});
  };
  const Morphology quadruped = body("examples/quadruped.adam");
  EXPECT_EQ(quadruped.modules, 11);
  EXPECT_EQ(quadruped.kinds[static_cast<int>(robot::Kind::powered)], 8);
  EXPECT_EQ(quadruped.kinds[static_cast<int>(robot::Kind::rigid)], 3);
  EXPECT_EQ(quadruped.limbs, 4) << "four feet";
  EXPECT_NEAR(quadruped.body_length, 0.550, 0.0005) << "as adam check prints its size";
  EXPECT_EQ(body("examples/caterpillar.adam").limbs, 2) << "a chain has two ends";
  EXPECT_EQ(body("examples/star.adam").limbs, 4) << "a hub with four arms";
  robot::Robot one;
  one.modules.push_back({});
  EXPECT_EQ(morphology(one, {}).limbs, 0);
}

TEST(Csv, FieldsAreQuotedWhenTheyMustBe) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a, b"), "\"a, b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
}

}  // namespace
}  // namespace adam::runs
