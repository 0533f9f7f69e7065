// `adam evolve` end to end: the run folder, determinism over worker counts, resuming after
// a kill, refusing to overwrite, and saved robots that reproduce their fitness.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstring>
#include <thread>

#include "core/numbers.h"
#include "evo/evolution.h"
#include "runs/config.h"
#include "runs/sim_evaluator.h"
#include "script/script.h"
#include "support/run_folder.h"

namespace adam::app {
namespace {

namespace fs = std::filesystem;
using namespace adam::testing;

class Evolve : public ::testing::Test {
 protected:
  void SetUp() override { write_file(tmp / "tiny.toml", kTinyConfig); }
  std::string config() const { return tmp / "tiny.toml"; }
  // a finished tiny run in `name`
  std::string run(const std::string& name, std::vector<std::string> extra = {}) {
    const std::string dir = tmp / name;
    std::vector<std::string> args = {"evolve", config(), "--out", dir, "--quiet", "--no-report"};
    args.insert(args.end(), extra.begin(), extra.end());
    EXPECT_EQ(run_adam(args, tmp / (name + ".log")), 0) << read_file(tmp / (name + ".log"));
    return dir;
  }
  TempDir tmp;
};

TEST_F(Evolve, WritesACompleteRunFolder) {
  const std::string dir = run("a");
  for (const char* f : {"config.toml", "run.json", "log.csv", "failures.csv", "checkpoint.bin"})
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  // one row per iteration, the first population included
  const std::string log = read_file(dir + "/log.csv");
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 8);
  EXPECT_EQ(log.substr(0, log.find('\n')),
            "iteration,evaluations,best,median,mean,worst,mean_modules,diversity,invalid,failed,verified,wall_seconds");
  int bests = 0, fame = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir + "/best")) ++bests;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir + "/hall_of_fame")) ++fame;
  EXPECT_GE(bests, 1);
  EXPECT_EQ(fame, 10);
  const auto j = nlohmann::json::parse(read_file(dir + "/run.json"));
  EXPECT_EQ(j["seed"], 11);
  EXPECT_EQ(j["evaluations"], 70);
  EXPECT_EQ(j["iterations"], 6);
  EXPECT_TRUE(j["finished"].get<bool>());
  EXPECT_GT(j["evaluations_per_second"].get<double>(), 0);
  EXPECT_TRUE(j["baselines"].contains("caterpillar"));
  EXPECT_TRUE(j["baselines"].contains("quadruped"));
  EXPECT_GT(j["baselines"]["quadruped"]["fitness"].get<double>(), 0);
  EXPECT_FALSE(j["ended"].is_null());
  EXPECT_EQ(j["machine"]["cpus"].get<int>() > 0, true);
  EXPECT_EQ(j["robust_evaluations"], 3);  // the default
  EXPECT_EQ(j["verify_top"], 2);          // the tiny config's
  EXPECT_GE(j["verified_robots"].get<int>(), 2);  // at least the first population's two best
  EXPECT_EQ(j["fragile_robots"], 0);  // verify_agreement is off by default (counted: Evolution, Page tests)
  // the hall of fame verified: one verdict per robot, in the shape the report reads
  ASSERT_EQ(j["hall_of_fame"].size(), 10u);
  for (std::size_t i = 0; i < 10; ++i) {
    const auto& f = j["hall_of_fame"][i];
    EXPECT_EQ(f["rank"], i + 1);
    EXPECT_TRUE(fs::exists(dir + "/" + f["file"].get<std::string>())) << f["file"];
    const auto& v = f["verify"];
    ASSERT_EQ(v.size(), 3u) << v.dump();
    EXPECT_TRUE(v["verdict"] == "robust" || v["verdict"] == "fragile") << v.dump();
    EXPECT_GE(v["worst_ratio"].get<double>(), 0);
    EXPECT_LE(v["worst_ratio"].get<double>(), 1);
    EXPECT_FALSE(v["worst_condition"].get<std::string>().empty());
  }
  // the config as run: every key written out, reading back the same
  const std::string written = read_file(dir + "/config.toml");
  EXPECT_NE(written.find("population = 10"), std::string::npos);
  EXPECT_NE(written.find("solver_iterations = 20"), std::string::npos);
}

TEST_F(Evolve, SameSeedSameFilesForAnyNumberOfWorkers) {
  const auto one = comparable_files(run("w1", {"--workers", "1"}));
  const auto two = comparable_files(run("w2", {"--workers", "2"}));
  const auto three = comparable_files(run("w3", {"--workers", "3"}));
  EXPECT_GT(one.size(), 12u);
  EXPECT_EQ(differences(one, two), "");
  EXPECT_EQ(differences(one, three), "");
  // the full states agree too, but for the measured times
  const auto state = [&](const std::string& name) {
    auto s = evo::Evolution::restore(read_file(tmp / (name + "/checkpoint.bin")))->state();
    for (auto& row : s.log) row.wall_seconds = 0;
    return s;
  };
  EXPECT_TRUE(state("w1") == state("w3"));
}

TEST_F(Evolve, RefusesToOverwriteARun) {
  const std::string dir = run("a");
  const std::string before = read_file(dir + "/log.csv");
  const int code = run_adam({"evolve", config(), "--out", dir, "--quiet", "--no-report"}, tmp / "again.log");
  EXPECT_EQ(code, 1);
  EXPECT_NE(read_file(tmp / "again.log").find("holds a run already: continue it with 'adam evolve --resume"),
            std::string::npos)
      << read_file(tmp / "again.log");
  EXPECT_EQ(read_file(dir + "/log.csv"), before);
}

TEST_F(Evolve, AFolderWithSomeoneElsesFilesIsRefusedAndLeftAlone) {
  const std::string dir = tmp / "mine";
  fs::create_directory(dir);
  write_file(dir + "/notes.tmp.txt", "keep me");
  write_file(dir + "/config.toml.tmp.99", "");
  EXPECT_EQ(run_adam({"evolve", config(), "--out", dir, "--quiet", "--no-report"}, tmp / "mine.log"), 1);
  EXPECT_EQ(read_file(dir + "/notes.tmp.txt"), "keep me");
  EXPECT_TRUE(fs::exists(dir + "/config.toml.tmp.99"));
}

TEST_F(Evolve, AFolderWithOnlyLeftoverTempFilesStartsTheRun) {
  // what a run killed before writing its config leaves behind
  const std::string dir = tmp / "leftovers";
  fs::create_directory(dir);
  write_file(dir + "/config.toml.tmp.99", "half");
  ASSERT_EQ(run_adam({"evolve", config(), "--out", dir, "--quiet", "--no-report"}, tmp / "leftovers.log"), 0)
      << read_file(tmp / "leftovers.log");
  EXPECT_FALSE(fs::exists(dir + "/config.toml.tmp.99"));
  EXPECT_TRUE(fs::exists(dir + "/checkpoint.bin"));
}

TEST_F(Evolve, SavedBestReSimulatesToItsLoggedFitness) {
  const std::string dir = run("a");
  const auto j = nlohmann::json::parse(read_file(dir + "/run.json"));
  const std::string best = dir + "/" + j["best"]["file"].get<std::string>();
  // the header comment holds the exact fitness
  const std::string text = read_file(best);
  const auto at = text.find("# fitness ") + 10;
  const double logged = *core::parse_double(text.substr(at, text.find(' ', at) - at));
  EXPECT_EQ(logged, j["best"]["fitness"].get<double>());
  // the fitness is the least of robust_evaluations episodes, the nominal one among them,
  // and of the reference conditions (the best ranked among the verify_top best at birth)
  const auto config = runs::load_config(dir + "/config.toml");
  ASSERT_TRUE(config.ok());
  ASSERT_EQ(config->evolution.robust_evaluations, 3);
  ASSERT_GT(config->evolution.verify_top, 0);
  ASSERT_EQ(run_adam({"simulate", best, "--config", dir + "/config.toml", "--json"}, tmp / "sim.log"), 0);
  const auto sim = nlohmann::json::parse(read_file(tmp / "sim.log"));
  EXPECT_GE(sim["fitness"].get<double>(), logged);
  const auto robot = script::load(text, best, {config->simulation.cube_size, config->simulation.cube_mass});
  ASSERT_TRUE(robot.ok());
  const double again =
      evo::least_of(runs::sim_evaluator(config->simulation, config->evolution.robust_evaluations)(robot->robot),
                    evo::evaluate_parts(runs::reference_evaluator(config->simulation), robot->robot))
          .fitness;
  EXPECT_EQ(std::memcmp(&again, &logged, sizeof(double)), 0) << again << " vs " << logged;
}

TEST_F(Evolve, OneRobustEvaluationIsTheNominalEpisode) {
  std::string one = kTinyConfig;
  one.replace(one.find("workers = 2\n"), 12, "workers = 2\nrobust_evaluations = 1\n");
  one.replace(one.find("verify_top = 2"), 14, "verify_top = 0");  // no reference episodes either
  write_file(tmp / "one.toml", one);
  const std::string dir = tmp / "one";
  ASSERT_EQ(run_adam({"evolve", tmp / "one.toml", "--out", dir, "--quiet", "--no-report"}, tmp / "one.log"), 0)
      << read_file(tmp / "one.log");
  const auto j = nlohmann::json::parse(read_file(dir + "/run.json"));
  EXPECT_EQ(j["robust_evaluations"], 1);
  const std::string best = dir + "/" + j["best"]["file"].get<std::string>();
  const std::string text = read_file(best);
  const auto at = text.find("# fitness ") + 10;
  const double logged = *core::parse_double(text.substr(at, text.find(' ', at) - at));
  ASSERT_EQ(run_adam({"simulate", best, "--config", dir + "/config.toml", "--json"}, tmp / "sim.log"), 0);
  const double again = nlohmann::json::parse(read_file(tmp / "sim.log"))["fitness"].get<double>();
  EXPECT_EQ(std::memcmp(&again, &logged, sizeof(double)), 0) << again << " vs " << logged;
}

// the folder of `dir` once it has a checkpoint with at least `rows` log rows
bool wait_for_rows(const std::string& dir, int rows, pid_t pid) {
  for (int i = 0; i < 2000; ++i) {
    const std::string log = read_file(dir + "/log.csv");
    if (std::count(log.begin(), log.end(), '\n') >= rows + 1) return true;
    if (waitpid(pid, nullptr, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

TEST_F(Evolve, KilledAndResumedEndsWithTheSameFiles) {
  const auto reference = comparable_files(run("ref"));
  const std::string dir = tmp / "killed";
  const pid_t pid = start_adam({"evolve", config(), "--out", dir, "--quiet", "--no-report"}, tmp / "killed.log");
  ASSERT_TRUE(wait_for_rows(dir, 3, pid));
  kill(pid, SIGKILL);
  EXPECT_EQ(wait_adam(pid), 128 + SIGKILL);
  ASSERT_EQ(run_adam({"evolve", "--resume", dir, "--quiet", "--no-report"}, tmp / "resumed.log"), 0) << read_file(tmp / "resumed.log");
  EXPECT_EQ(differences(comparable_files(dir), reference), "");
  const auto j = nlohmann::json::parse(read_file(dir + "/run.json"));
  EXPECT_EQ(j["sessions"], 2);
}

TEST_F(Evolve, InterruptSavesAndSaysHowToResume) {
  const std::string dir = tmp / "int";
  const pid_t pid = start_adam({"evolve", config(), "--out", dir}, tmp / "int.log");
  ASSERT_TRUE(wait_for_rows(dir, 2, pid));
  kill(pid, SIGINT);
  EXPECT_EQ(wait_adam(pid), 128 + SIGINT);
  const std::string log = read_file(tmp / "int.log");
  EXPECT_NE(log.find("adam evolve --resume " + dir), std::string::npos) << log;
  ASSERT_TRUE(evo::Evolution::restore(read_file(dir + "/checkpoint.bin")).ok());
  ASSERT_EQ(run_adam({"evolve", "--resume", dir, "--quiet", "--no-report"}, tmp / "resumed.log"), 0);
  EXPECT_EQ(differences(comparable_files(dir), comparable_files(run("ref"))), "");
}

TEST_F(Evolve, AStopSentToTheWholeProcessGroupLosesNoEvaluation) {
  // as a batch system stops a job: SIGTERM to the caller and its workers at once
  const std::string dir = tmp / "group";
  const pid_t pid = start_adam({"evolve", config(), "--out", dir, "--quiet", "--no-report"}, tmp / "group.log", {},
                               ADAM_BINARY, true);
  ASSERT_TRUE(wait_for_rows(dir, 2, pid));
  kill(-pid, SIGTERM);
  EXPECT_EQ(wait_adam(pid), 128 + SIGTERM);
  EXPECT_EQ(read_file(dir + "/failures.csv").find("worker crashed"), std::string::npos) << read_file(dir + "/failures.csv");
  ASSERT_EQ(run_adam({"evolve", "--resume", dir, "--quiet", "--no-report"}, tmp / "resumed.log"), 0) << read_file(tmp / "resumed.log");
  EXPECT_EQ(differences(comparable_files(dir), comparable_files(run("ref"))), "");
}

TEST_F(Evolve, CorruptCheckpointIsRefused) {
  const std::string dir = run("a");
  std::string bytes = read_file(dir + "/checkpoint.bin");
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x10);
  write_file(dir + "/checkpoint.bin", bytes);
  EXPECT_EQ(run_adam({"evolve", "--resume", dir}, tmp / "bad.log"), 1);
  EXPECT_NE(read_file(tmp / "bad.log").find("checkpoint.bin: error: cannot resume from this checkpoint: its checksum"),
            std::string::npos)
      << read_file(tmp / "bad.log");
  write_file(dir + "/checkpoint.bin", bytes.substr(0, 100));
  EXPECT_EQ(run_adam({"evolve", "--resume", dir}, tmp / "short.log"), 1);
  EXPECT_NE(read_file(tmp / "short.log").find("truncated"), std::string::npos) << read_file(tmp / "short.log");
}

TEST_F(Evolve, CrashingAndHangingWorkersAreScoredZeroAndTheRunGoesOn) {
  for (const char* fault : {"crash:3", "hang:4"}) {
    SCOPED_TRACE(fault);
    // the limit is far above an evaluation, even sanitized on a busy machine: the hang is forever
    std::string cfg = kTinyConfig;
    cfg.replace(cfg.find("workers = 2"), 11, "workers = 2\nworker_time_limit = 3");
    write_file(tmp / "fault.toml", cfg);
    const std::string dir = tmp / (std::string("fault_") + fault[0]);
    const int code = run_adam({"evolve", tmp / "fault.toml", "--out", dir, "--quiet", "--no-report"}, tmp / "fault.log",
                              {std::string("ADAM_TEST_FAULT=") + fault}, ADAM_FAULTY_BINARY);
    ASSERT_EQ(code, 0) << read_file(tmp / "fault.log");
    const std::string failures = read_file(dir + "/failures.csv");
    const std::string want = fault[0] == 'c' ? "worker crashed (signal 11)" : "worker timed out after 3 s";
    EXPECT_NE(failures.find(want), std::string::npos) << failures;
    const auto j = nlohmann::json::parse(read_file(dir + "/run.json"));
    EXPECT_TRUE(j["finished"].get<bool>());
    EXPECT_GT(j["failed_evaluations"].get<int>(), 0);
  }
}

TEST_F(Evolve, BadConfigsAreClearErrors) {
  write_file(tmp / "bad.toml", "[evolution]\npopulation = 1\n[evolution.mutation]\nangle_sigma = 3\n");
  EXPECT_EQ(run_adam({"evolve", tmp / "bad.toml", "--out", tmp / "x"}, tmp / "bad.log"), 1);
  const std::string log = read_file(tmp / "bad.log");
  EXPECT_NE(log.find("bad.toml:2:14: error: evolution.population: value 1 outside [2, 10000]"), std::string::npos) << log;
  EXPECT_NE(log.find("bad.toml:4:15: error: evolution.mutation.angle_sigma: value 3 outside [0, 1]"), std::string::npos)
      << log;
  EXPECT_FALSE(fs::exists(tmp / "x"));
  write_file(tmp / "typo.toml", "[evolution]\npopulaton = 10\n");
  EXPECT_EQ(run_adam({"evolve", tmp / "typo.toml", "--out", tmp / "y"}, tmp / "typo.log"), 1);
  EXPECT_NE(read_file(tmp / "typo.log").find("typo.toml:2:13: error: unknown key 'evolution.populaton'"),
            std::string::npos)
      << read_file(tmp / "typo.log");
}

}  // namespace
}  // namespace adam::app
