#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <sys/wait.h>

#include "app/commands.h"
#include "support/cli_run.h"
#include "support/files.h"

namespace adam::app {
namespace {

using adam::testing::CliRun;
CliRun cli(std::vector<std::string> args) { return adam::testing::run_cli(std::move(args)); }

// the real binary, for exit codes as the shell sees them
int shell(const std::string& args) {
  const int status = std::system((std::string(ADAM_BINARY) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class Cli : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = tmp / name;
    adam::testing::write_file(path, text);
    return path;
  }
  static std::string read(const std::string& path) { return adam::testing::read_file(path); }
  adam::testing::TempDir tmp;
  const std::string& dir = tmp.path();
};

TEST_F(Cli, CheckPrintsASummary) {
  const auto path = write("r.adam", "robot worm body { module a powered { P5 -> P0 : module b rigid } }");
  const CliRun r = cli({"check", path});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, path + ": robot 'worm'\n"
                          "  modules  2 (1 rigid, 0 elastic, 1 powered)\n"
                          "  mass     0.600 kg\n"
                          "  size     0.240 x 0.060 x 0.060 m\n");
}

TEST_F(Cli, CheckListsTheModules) {
  const auto path = write("r.adam",
                          "robot worm body { module a powered { P5 -> P0 : module b rigid { P7 -> P2 orient 3 : "
                          "module c elastic } } }");
  const CliRun r = cli({"check", "--modules", path});
  EXPECT_EQ(r.code, 0) << r.err;
  const auto table = r.out.substr(r.out.find("  size "));
  EXPECT_EQ(table, "  size     0.240 x 0.120 x 0.120 m\n"
                   "     index  path  kind     parent  attach\n"
                   "         0  a     powered  -       -\n"
                   "         1  b     rigid    a       P5 -> P0 orient 0\n"
                   "         2  c     elastic  b       P7 -> P2 orient 3\n");
}

TEST_F(Cli, CheckReportsErrorsWithPositionAndExitsOne) {
  const auto good = write("good.adam", "robot a body { module a rigid }");
  const auto bad = write("bad.adam", "robot b\nbody { module a rigid angle 100 }\n");
  const CliRun r = cli({"check", good, bad});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, bad + ":2:29: error: angle 100 outside [-90, 90]\n");
  EXPECT_NE(r.out.find("robot 'a'"), std::string::npos);  // the good file is still summarised
}

TEST_F(Cli, MissingFileIsInvalidInput) {
  const CliRun r = cli({"check", dir + "/nope.adam"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, dir + "/nope.adam: error: cannot read file: No such file or directory\n");
  EXPECT_EQ(cli({"check", dir}).code, 1);
}

TEST_F(Cli, FmtPrintsAndRewritesInPlace) {
  const auto path = write("r.adam", "robot r body{module a rigid}");
  const std::string canonical = "robot r\n\nbody {\n  module a rigid\n}\n";
  const CliRun r = cli({"fmt", path});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, canonical);
  EXPECT_EQ(cli({"fmt", "--check", path}).code, 1);
  EXPECT_EQ(cli({"fmt", "-i", path}).code, 0);
  EXPECT_EQ(read(path), canonical);
  EXPECT_EQ(cli({"fmt", "--check", path}).code, 0);
}

TEST_F(Cli, FmtRefusesInvalidRobotsAndLeavesThemAlone) {
  const std::string text = "robot r body{module a rigid angle 100}";
  const auto path = write("r.adam", text);
  const CliRun r = cli({"fmt", "-i", path});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(":1:35: error: angle 100"), std::string::npos) << r.err;
  EXPECT_EQ(read(path), text);
}

TEST_F(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(cli({}).code, 2);
  EXPECT_EQ(cli({"frobnicate"}).code, 2);
  EXPECT_EQ(cli({"check"}).code, 2);
  EXPECT_EQ(cli({"fmt", "a", "b"}).code, 2);
  EXPECT_EQ(cli({"fmt", "-i", "--check", "a"}).code, 2);
  EXPECT_EQ(shell(""), 2);
  EXPECT_EQ(shell("check --no-such-flag x"), 2);
}

TEST_F(Cli, HelpAndVersion) {
  const CliRun top = cli({"--help"});
  EXPECT_EQ(top.code, 0);
  EXPECT_NE(top.out.find("check"), std::string::npos);
  EXPECT_NE(top.out.find("fmt"), std::string::npos);
  for (const char* cmd : {"check", "fmt"}) {
    const CliRun r = cli({cmd, "--help"});
    EXPECT_EQ(r.code, 0) << cmd;
    EXPECT_NE(r.out.find(std::string("adam ") + cmd), std::string::npos) << r.out;
  }
  const CliRun v = cli({"--version"});
  EXPECT_EQ(v.code, 0);
  EXPECT_EQ(v.out.rfind("adam ", 0), 0u) << v.out;
  EXPECT_EQ(shell("--version"), 0);
}

}  // namespace
}  // namespace adam::app
