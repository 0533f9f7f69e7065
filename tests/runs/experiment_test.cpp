// The experiment file: what it reads, what it refuses (at the file, line and column), and
// the file an experiment folder keeps, which reads back as the same experiment.

#include "runs/experiment.h"

#include <gtest/gtest.h>

#include "runs/experiment_folder.h"
#include "support/files.h"

namespace adam::runs {
namespace {

const char* const kExample = R"(name = "crossover"
seeds = 4

[base.evolution]
population = 12
iterations = 3

[base.simulation]
seconds = 2

[[variant]]
name = "with crossover"
evolution.crossover_rate = 0.7

[[variant]]
name = "Mutation only!"
[variant.evolution]
crossover_rate = 0.0
mutation.kind_rate = 0.1
[variant.simulation]
friction = 0.5
)";

std::string errors(const std::string& text) {
  const auto e = parse_experiment(text, "e.toml");
  EXPECT_FALSE(e.ok()) << text;
  return core::format_all(e.diagnostics());
}

TEST(Experiment, ReadsTheBaseTheVariantsAndTheSeeds) {
  const auto e = parse_experiment(kExample, "e.toml");
  ASSERT_TRUE(e.ok()) << core::format_all(e.diagnostics());
  EXPECT_EQ(e->name, "crossover");
  EXPECT_EQ(e->seeds, (std::vector<std::uint64_t>{1, 2, 3, 4}));
  EXPECT_EQ(e->base.evolution.population, 12);
  EXPECT_EQ(e->base.simulation.seconds, 2.0);
  ASSERT_EQ(e->variants.size(), 2u);
  const Variant& a = e->variants[0];
  const Variant& b = e->variants[1];
  EXPECT_EQ(a.folder, "with-crossover");
  EXPECT_EQ(a.keys, std::vector<std::string>{"evolution.crossover_rate"});
  EXPECT_EQ(a.config.evolution.crossover_rate, 0.7);
  EXPECT_EQ(a.config.evolution.population, 12) << "the base's keys";
  EXPECT_EQ(b.name, "Mutation only!");
  EXPECT_EQ(b.folder, "mutation-only");
  EXPECT_EQ(b.keys, (std::vector<std::string>{"evolution.crossover_rate", "evolution.mutation.kind_rate",
                                              "simulation.friction"}));
  EXPECT_EQ(b.config.simulation.friction, 0.5);
  EXPECT_EQ(a.config.simulation.friction, 1.0);
  // only the keys a variant sets tell its runs from the other variant's
  EXPECT_EQ(differing_keys(a.config, b.config), b.keys);
  EXPECT_EQ(run_config(b, 3).seed, 3u);
}

TEST(Experiment, SeedsAsAListAndTheNameFromTheFile) {
  const auto e = parse_experiment("seeds = [5, 9, 2]\n[[variant]]\nname = \"a\"\n", "dir/mutation-rates.toml");
  ASSERT_TRUE(e.ok()) << core::format_all(e.diagnostics());
  EXPECT_EQ(e->seeds, (std::vector<std::uint64_t>{5, 9, 2}));
  EXPECT_EQ(e->name, "mutation-rates");
  EXPECT_TRUE(e->variants[0].keys.empty()) << "a variant may run the base as it is";
}

TEST(Experiment, TheBaseMayBeAConfigFileBesideIt) {
  testing::TempDir tmp;
  testing::write_file(tmp / "base.toml", "seed = 99\n[evolution]\npopulation = 7\n");
  testing::write_file(tmp / "e.toml", "seeds = 2\nbase = \"base.toml\"\n[[variant]]\nname = \"x\"\nevolution.iterations = 4\n");
  const auto e = load_experiment(tmp / "e.toml");
  ASSERT_TRUE(e.ok()) << core::format_all(e.diagnostics());
  EXPECT_EQ(e->variants[0].config.evolution.population, 7);
  EXPECT_EQ(e->variants[0].config.evolution.iterations, 4);
  EXPECT_EQ(run_config(e->variants[0], 2).seed, 2u) << "the base's own seed is not used";

  testing::write_file(tmp / "bad.toml", "seeds = 2\nbase = \"missing.toml\"\n[[variant]]\nname = \"x\"\n");
  const auto bad = load_experiment(tmp / "bad.toml");
  ASSERT_FALSE(bad.ok());
  const std::string text = core::format_all(bad.diagnostics());
  EXPECT_NE(text.find("missing.toml: error: cannot read file"), std::string::npos) << text;
  EXPECT_NE(text.find("bad.toml:2:8: error: base: the config file 'missing.toml' cannot be used"), std::string::npos)
      << text;
}

TEST(Experiment, TheFolderKeepsAFileThatReadsBackTheSame) {
  const auto e = parse_experiment(kExample, "e.toml");
  ASSERT_TRUE(e.ok());
  const std::string written = write_experiment(*e);
  const auto back = parse_experiment(written, "experiment.toml");
  ASSERT_TRUE(back.ok()) << core::format_all(back.diagnostics()) << written;
  EXPECT_EQ(back->name, e->name);
  EXPECT_EQ(back->seeds, e->seeds);
  EXPECT_EQ(write_config(back->base), write_config(e->base));
  ASSERT_EQ(back->variants.size(), e->variants.size());
  for (std::size_t i = 0; i < e->variants.size(); ++i) {
    EXPECT_EQ(back->variants[i].name, e->variants[i].name);
    EXPECT_EQ(back->variants[i].keys, e->variants[i].keys);
    EXPECT_EQ(write_config(back->variants[i].config), write_config(e->variants[i].config));
  }
  EXPECT_EQ(write_experiment(*back), written);

  testing::TempDir tmp;
  ASSERT_TRUE(create_experiment_folder(tmp / "x", *e).ok());
  EXPECT_TRUE(is_experiment_folder(tmp / "x"));
  const auto read = read_experiment_folder(tmp / "x");
  ASSERT_TRUE(read.ok()) << core::format_all(read.diagnostics());
  EXPECT_EQ(write_experiment(*read), written);
  EXPECT_EQ(experiment_run_dir(tmp / "x", read->variants[1], 3), tmp / "x/runs/mutation-only/seed-3");
  const auto again = create_experiment_folder(tmp / "x", *e);
  ASSERT_FALSE(again.ok());
  EXPECT_NE(core::format_all(again.diagnostics()).find("is not empty: continue that experiment with 'adam experiment --resume"),
            std::string::npos);
}

TEST(Experiment, ProblemsAreReportedWhereTheyStand) {
  const std::string v = "\n[[variant]]\nname = \"a\"\n";
  EXPECT_EQ(errors("seeds = 2\ncolour = 1\n" + v),
            "e.toml:2:10: error: unknown key 'colour' (known: name, seeds, base, [[variant]])\n");
  EXPECT_EQ(errors("seeds = 0\n" + v), "e.toml:1:9: error: seeds: value 0 outside [1, 1000]\n");
  EXPECT_EQ(errors("seeds = [1, 2, 1]\n" + v), "e.toml:1:16: error: seeds: seed 1 is listed twice\n");
  EXPECT_EQ(errors("seeds = [1, 2.5]\n" + v),
            "e.toml:1:13: error: seeds: expected a whole number in [0, 9.2e+18], found number 2.5\n");
  EXPECT_EQ(errors(v), "e.toml: error: no 'seeds': give a count (seeds = 10) or a list\n");
  EXPECT_EQ(errors("seeds = 3\n"),
            "e.toml: error: no [[variant]]: an experiment has at least one, each a name and the keys it sets\n");
  EXPECT_EQ(errors("seeds = 3\nname = \"a/b\"\n" + v),
            "e.toml:2:8: error: name: expected a folder name of letters, digits, '-', '_' and '.' (at most 80, not "
            "starting with '.'), found 'a/b'\n");
  // the variants' keys are checked as a config file's are, and say which variant
  EXPECT_EQ(errors("seeds = 3\n" + v + "evolution.crossover = 0.5\n"),
            "e.toml:5:23: error: variant 'a': unknown key 'evolution.crossover' (known: population, iterations, "
            "crossover_rate, max_modules, max_random_modules, min_random_modules, protect_new_bodies, "
            "robust_evaluations, verify_agreement, verify_top, workers, worker_time_limit, [evolution.mutation], [evolution.genes])\n");
  EXPECT_EQ(errors("seeds = 3\n" + v + "simulation.dt = 0.5\n"),
            "e.toml:5:17: error: variant 'a': simulation.dt: value 0.5 outside [0.0005, 0.02]\n");
  EXPECT_EQ(errors("seeds = 3\n" + v + "evolution.population = 1\n"),
            "e.toml:5:24: error: variant 'a': evolution.population: value 1 outside [2, 10000]\n");
  EXPECT_EQ(errors("seeds = 3\n" + v + "seed = 4\n"),
            "e.toml:5:8: error: variant 'a': seed: each run's seed comes from the experiment's 'seeds'\n");
  EXPECT_EQ(errors("seeds = 3\n" + v + "evolution.workers = 4\n"),
            "e.toml:5:21: error: variant 'a': evolution.workers: the runs of an experiment share their workers; set "
            "them in the base or with --workers\n");
  EXPECT_EQ(errors("seeds = 3\n" + v + v), "e.toml:7:8: error: variant 'a' is named twice\n");
  EXPECT_EQ(errors("seeds = 3\n" + v + "\n[[variant]]\nname = \"A!\"\n"),
            "e.toml:7:8: error: variants 'a' and 'A!' would share the folder 'a': name them apart by a letter or digit\n");
  EXPECT_EQ(errors("seeds = 3\n[[variant]]\nname = \"%%\"\n"),
            "e.toml:3:8: error: variant name '%%' has no letter or digit to name its folder\n");
  EXPECT_EQ(errors("seeds = 3\n[[variant]]\nevolution.iterations = 2\n"), "e.toml:2:1: error: a [[variant]] without a name\n");
  EXPECT_EQ(errors("seeds = 3\n[base]\nseed = 4\n" + v),
            "e.toml:3:8: error: seed: each run's seed comes from the experiment's 'seeds'\n");
  EXPECT_EQ(errors("seeds = [1\n"), errors("seeds = [1\n")) << "a syntax error";
  EXPECT_EQ(errors("seeds = [1\n").rfind("e.toml:", 0), 0u);
}

TEST(Experiment, FolderNames) {
  EXPECT_EQ(folder_name("Mutation only!"), "mutation-only");
  EXPECT_EQ(folder_name("  rate = 0.05 "), "rate-0-05");
  EXPECT_EQ(folder_name("élastic"), "lastic");
  EXPECT_EQ(folder_name("--"), "");
}

}  // namespace
}  // namespace adam::runs
