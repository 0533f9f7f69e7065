// `adam experiment` as the user runs it: every run an ordinary run whatever ran beside it
// and however many workers or ranks evaluated it, kills at any moment resumed to the same
// files, an interrupt that saves, and clear errors.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <random>
#include <thread>

#include "support/mpirun.h"
#include "support/run_folder.h"

namespace adam::app {
namespace {

namespace fs = std::filesystem;
using namespace adam::testing;

// small runs: with 3 workers two of them go side by side (4 robots each); the second
// variant's other friction makes it a second set of settings, run after the first. The
// children that would rank among the two best also run the reference conditions, a
// second batch that the runs going side by side ask for at different times
const char* const kBase = R"(seed = 5
[evolution]
population = 4
iterations = 3
verify_top = 2
workers = 2
[simulation]
seconds = 1.0
settle = 0.5
)";

const char* const kExperiment = R"(name = "tiny"
seeds = 2
base = "base.toml"

[[variant]]
name = "crossover"

[[variant]]
name = "slippery, no crossover"
evolution.crossover_rate = 0.0
simulation.friction = 0.6
)";

const char* const kRuns[] = {"runs/crossover/seed-1", "runs/crossover/seed-2", "runs/slippery-no-crossover/seed-1",
                             "runs/slippery-no-crossover/seed-2"};

// summary.csv without its wall-time column (the fifth), the one thing in it that depends
// on time; a quoted field may hold commas
std::string summary_without_time(const std::string& csv) {
  std::string out;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    int field = 0;
    bool quoted = false;
    for (const char c : line) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) ++field;
      if (field != 4) out += c;
    }
    out += "\n";
  }
  return out;
}

// what an experiment folder holds that must not depend on timing
std::map<std::string, std::string> comparable_experiment(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const char* run : kRuns)
    for (const auto& [path, text] : comparable_files(dir + "/" + run)) files[std::string(run) + "/" + path] = text;
  files["experiment.toml"] = read_file(dir + "/experiment.toml");
  files["summary/summary.csv"] = summary_without_time(read_file(dir + "/summary/summary.csv"));
  files["summary/curves.csv"] = read_file(dir + "/summary/curves.csv");
  return files;
}

class Experiment : public ::testing::Test {
 protected:
  void SetUp() override {
    write_file(tmp / "base.toml", kBase);
    write_file(tmp / "tiny.toml", kExperiment);
  }
  int experiment(const std::string& out, std::vector<std::string> more = {}) {
    std::vector<std::string> args = {"experiment", tmp / "tiny.toml", "--out", out, "--quiet", "--no-report"};
    args.insert(args.end(), more.begin(), more.end());
    return run_adam(args, tmp / "experiment.log");
  }
  TempDir tmp;
};

TEST_F(Experiment, EveryRunIsTheOrdinaryRunOfItsConfig) {
  ASSERT_EQ(experiment(tmp / "exp", {"--workers", "3"}), 0) << read_file(tmp / "experiment.log");
  for (const char* run : kRuns) {
    SCOPED_TRACE(run);
    const std::string dir = tmp / "exp/" + run;
    // adam evolve of the run's own config, alone, with one worker
    const std::string alone = tmp / ("alone-" + std::to_string(std::hash<std::string>{}(run)));
    ASSERT_EQ(run_adam({"evolve", dir + "/config.toml", "--out", alone, "--quiet", "--no-report", "--workers", "1"},
                       tmp / "alone.log"),
              0)
        << read_file(tmp / "alone.log");
    EXPECT_EQ(differences(comparable_files(dir), comparable_files(alone)), "");
    const auto j = nlohmann::json::parse(read_file(dir + "/run.json"));
    // its hall of fame verified as adam evolve verifies it: the same robots, the same verdicts
    const auto alone_json = nlohmann::json::parse(read_file(alone + "/run.json"));
    ASSERT_TRUE(j.contains("hall_of_fame"));
    EXPECT_EQ(j["hall_of_fame"].size(), 4u) << "every robot of a population of 4";
    EXPECT_EQ(j["hall_of_fame"], alone_json["hall_of_fame"]);
    EXPECT_EQ(j["workers"].get<int>(), 3);
    EXPECT_TRUE(j["finished"].get<bool>());
    const bool slippery = std::string(run).find("slippery") != std::string::npos;
    EXPECT_EQ(j["config"].get<std::string>(), slippery ? "slippery, no crossover" : "crossover") << "the variant's name";
  }
  // the variants' configs differ in the keys they set, and each run's seed is its own
  const std::string a = read_file(tmp / "exp/runs/crossover/seed-2/config.toml");
  EXPECT_NE(a.find("seed = 2 "), std::string::npos);
  const std::string b = read_file(tmp / "exp/runs/slippery-no-crossover/seed-2/config.toml");
  EXPECT_NE(b.find("friction = 0.6 "), std::string::npos);
  EXPECT_NE(b.find("crossover_rate = 0.0 "), std::string::npos);
  const std::string csv = read_file(tmp / "exp/summary/summary.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << csv;
  EXPECT_TRUE(fs::exists(tmp / "exp/summary/index.html"));

  // under mpirun, the ranks evaluate whichever runs are going, to the same files
  ASSERT_EQ(run_mpirun(3, {"experiment", tmp / "tiny.toml", "--out", tmp / "mpi", "--quiet", "--no-report"}, tmp / "mpi.log"), 0)
      << read_file(tmp / "mpi.log");
  EXPECT_EQ(differences(comparable_experiment(tmp / "mpi"), comparable_experiment(tmp / "exp")), "");
  EXPECT_EQ(nlohmann::json::parse(read_file(tmp / "mpi/runs/crossover/seed-1/run.json"))["workers"].get<int>(), 2);
}

TEST_F(Experiment, KilledAtRandomMomentsAndResumedEndsWithTheSameFiles) {
  const auto started_at = std::chrono::steady_clock::now();
  ASSERT_EQ(experiment(tmp / "ref"), 0) << read_file(tmp / "experiment.log");
  double length = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_at).count();
  const auto reference = comparable_experiment(tmp / "ref");
  // one random moment in each eighth of the experiment's length; a kill must land while it
  // is going, so one that ends first shortens the length and tries again
  const int trials = 8;
  std::mt19937 random(14);
  std::uniform_real_distribution<double> within(0.0, 1.0);
  int retries = 0;
  for (int trial = 0; trial < trials; ++trial) {
    SCOPED_TRACE(trial);
    const std::string dir = tmp / ("kill" + std::to_string(trial));
    const double fraction = (trial + within(random)) / trials;
    for (;;) {
      const pid_t pid =
          start_adam({"experiment", tmp / "tiny.toml", "--out", dir, "--quiet", "--no-report"}, tmp / "kill.log");
      std::this_thread::sleep_for(std::chrono::duration<double>(length * fraction));
      kill(pid, SIGKILL);
      const int code = wait_adam(pid);
      if (code == 128 + SIGKILL) break;
      ASSERT_EQ(code, 0) << read_file(tmp / "kill.log");
      ASSERT_LT(++retries, 16) << "the experiments keep ending before their kills";
      length *= 0.8;
      fs::remove_all(dir);
    }
    // a kill before experiment.toml was written left no experiment: it starts again
    const int code = fs::exists(dir + "/experiment.toml")
                         ? run_adam({"experiment", "--resume", dir, "--quiet", "--no-report"}, tmp / "again.log")
                         : run_adam({"experiment", tmp / "tiny.toml", "--out", dir, "--quiet", "--no-report"}, tmp / "again.log");
    ASSERT_EQ(code, 0) << read_file(tmp / "again.log");
    EXPECT_EQ(differences(comparable_experiment(dir), reference), "");
  }
}

TEST_F(Experiment, AnInterruptSavesEveryRunAndSaysHowToResume) {
  const std::string dir = tmp / "stopped";
  const pid_t pid = start_adam({"experiment", tmp / "tiny.toml", "--out", dir, "--no-report"}, tmp / "stop.log");
  // the first progress line: the runs are going
  for (int i = 0; i < 3000 && read_file(tmp / "stop.log").find("evaluations") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(pid, SIGINT);
  const int code = wait_adam(pid);
  const std::string log = read_file(tmp / "stop.log");
  if (code == 0) GTEST_SKIP() << "the experiment ended before the interrupt";
  EXPECT_EQ(code, 128 + SIGINT) << log;
  EXPECT_NE(log.find("adam: interrupted; every run's checkpoint is saved. Resume with:\n  adam experiment --resume " + dir),
            std::string::npos)
      << log;
  // the summary of what is not finished says which run and how to finish it
  EXPECT_EQ(run_adam({"summary", dir}, tmp / "summary.log"), 1);
  EXPECT_NE(read_file(tmp / "summary.log").find("finish the experiment with 'adam experiment --resume " + dir + "'"),
            std::string::npos)
      << read_file(tmp / "summary.log");
  ASSERT_EQ(run_adam({"experiment", "--resume", dir, "--quiet", "--no-report"}, tmp / "resume.log"), 0)
      << read_file(tmp / "resume.log");
  EXPECT_TRUE(fs::exists(dir + "/summary/index.html"));
  EXPECT_GE(nlohmann::json::parse(read_file(dir + "/runs/slippery-no-crossover/seed-2/run.json"))["sessions"].get<int>(), 1);

  // a run folder whose config was edited after its checkpoint is refused by the checkpoint,
  // and one without a checkpoint is not taken for the experiment's run
  const std::string config = dir + "/runs/crossover/seed-2/config.toml";
  std::string text = read_file(config);
  text.replace(text.find("population = 4"), 14, "population = 5");
  write_file(config, text);
  EXPECT_EQ(run_adam({"experiment", "--resume", dir, "--quiet", "--no-report"}, tmp / "resume.log"), 1);
  EXPECT_NE(read_file(tmp / "resume.log").find(config + ": error: differs from the config"), std::string::npos)
      << read_file(tmp / "resume.log");
  EXPECT_NE(read_file(tmp / "resume.log").find("(evolution.population 4 -> 5)"), std::string::npos)
      << read_file(tmp / "resume.log");
  fs::remove(dir + "/runs/crossover/seed-2/checkpoint.bin");
  EXPECT_EQ(run_adam({"experiment", "--resume", dir, "--quiet", "--no-report"}, tmp / "resume.log"), 1);
  EXPECT_NE(read_file(tmp / "resume.log")
                .find(config + ": error: evolution.population is 5, but variant 'crossover' of " + dir +
                      "/experiment.toml gives this run another: it is not this experiment's run"),
            std::string::npos)
      << read_file(tmp / "resume.log");
}

// a run's report in an experiment: its best robot's movie, no films of its hall of fame
TEST_F(Experiment, EachRunGetsAReportWithoutTheHallOfFamesFilms) {
  write_file(tmp / "one.toml", "name = \"one\"\nseeds = 1\nbase = \"base.toml\"\n[[variant]]\nname = \"only\"\n");
  ASSERT_EQ(run_adam({"experiment", tmp / "one.toml", "--out", tmp / "one", "--quiet"}, tmp / "one.log"), 0)
      << read_file(tmp / "one.log");
  const std::string report = tmp / "one/runs/only/seed-1/report";
  EXPECT_TRUE(fs::exists(report + "/index.html"));
  EXPECT_TRUE(fs::exists(report + "/best.mp4"));
  EXPECT_FALSE(fs::exists(report + "/dossiers"));
  EXPECT_FALSE(fs::exists(report + "/race.mp4"));
  EXPECT_FALSE(fs::exists(report + "/timelapse.mp4"));
  // the summary shows the winner's verdict from its run's record
  const std::string csv = read_file(tmp / "one/summary/summary.csv");
  EXPECT_TRUE(csv.find("robust") != std::string::npos || csv.find("fragile") != std::string::npos) << csv;
}

}  // namespace
}  // namespace adam::app
