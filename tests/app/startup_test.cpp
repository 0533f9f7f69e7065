// Which shared libraries each command maps. glibc's loader lists every object it maps,
// those opened with dlopen included, when LD_DEBUG=files is set: so the test needs no hook
// in adam. The commands that read scripts map a handful of libraries; only a command that
// draws, films or writes a report maps OSMesa (and LLVM with it) and OpenCV, through
// libadam_media.so; only a run under MPI maps Open MPI, through libadam_mpi.so.
// (How fast they start is measured by tests/bench/startup.sh, not here.)

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_folder.h"

namespace adam::app {
namespace {

namespace fs = std::filesystem;
using namespace adam::testing;

// ODE (with libccd), toml++ and the C and C++ runtimes: 8 on Debian 12, sanitized or not
constexpr std::size_t kFewLibraries = 12;

struct Mapped {
  int code = -1;
  std::string log;                  ///< stdout and stderr of the command
  std::set<std::string> libraries;  ///< file names, of adam and of any process it started
};

// `adam ARGS`, with the loader writing what it maps into tmp/ld.<pid>
Mapped run_mapped(const TempDir& tmp, const std::vector<std::string>& args, std::vector<std::string> env = {},
                  const std::string& binary = ADAM_BINARY) {
  const fs::path dir = tmp / "ld";
  fs::remove_all(dir);
  fs::create_directories(dir);
  env.push_back("LD_DEBUG=files");
  env.push_back("LD_DEBUG_OUTPUT=" + (dir / "ld").string());
  Mapped m;
  m.code = run_adam(args, tmp / "log", env, binary);
  m.log = read_file(tmp / "log");
  // lines such as "  1234:	file=libode.so.8 [0];  generating link map"
  for (const auto& e : fs::directory_iterator(dir)) {
    std::istringstream in(read_file(e.path()));
    for (std::string line; std::getline(in, line);) {
      const auto at = line.find("file=");
      if (at == std::string::npos || line.find("generating link map") == std::string::npos) continue;
      const std::string file = line.substr(at + 5, line.find(' ', at) - at - 5);
      m.libraries.insert(fs::path(file).filename().string());
    }
  }
  return m;
}

bool maps(const Mapped& m, const std::string& prefix) {
  for (const auto& lib : m.libraries)
    if (lib.starts_with(prefix)) return true;
  return false;
}

std::string listed(const Mapped& m) {
  std::string out;
  for (const auto& lib : m.libraries) out += lib + " ";
  return out;
}

bool maps_opencv(const Mapped& m) { return maps(m, "libopencv_"); }
bool maps_osmesa(const Mapped& m) { return maps(m, "libOSMesa"); }
bool maps_llvm(const Mapped& m) { return maps(m, "libLLVM"); }
bool maps_mpi(const Mapped& m) { return maps(m, "libmpi") || maps(m, "libopen-pal") || maps(m, "libopen-rte"); }

// Open MPI as root, and its own leaks told apart under the sanitizers (as in mpi_test.cpp)
std::vector<std::string> mpi_env() {
  std::vector<std::string> env = {"OMPI_ALLOW_RUN_AS_ROOT=1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1",
                                  "OMPI_MCA_mca_base_component_disable_dlclose=1"};
  for (const char* var : {"ASAN_OPTIONS", "LSAN_OPTIONS"}) {
    const char* now = std::getenv(var);
    env.push_back(std::string(var) + "=" + (now ? std::string(now) + ":" : "") + "fast_unwind_on_malloc=0");
  }
  return env;
}

std::string example(const std::string& name) { return source_path("examples/" + name + ".adam"); }

class Startup : public ::testing::Test {
 protected:
  TempDir tmp;
};

TEST_F(Startup, ScriptCommandsMapOnlyAFewLibraries) {
  write_file(tmp / "messy.adam", read_file(example("snake")) + "\n\n\n");
  const std::vector<std::vector<std::string>> commands = {
      {"--version"}, {"check", example("quadruped")}, {"fmt", example("quadruped")}, {"fmt", "--check", tmp / "messy.adam"}};
  for (const auto& args : commands) {
    SCOPED_TRACE(args[0] + (args.size() > 1 ? " " + args[1] : ""));
    const Mapped m = run_mapped(tmp, args);
    const bool not_canonical = args.size() > 1 && args[1] == "--check";  // fmt --check of a messy file
    EXPECT_EQ(m.code, not_canonical ? 1 : 0) << m.log;
    EXPECT_FALSE(m.libraries.empty()) << "the loader wrote nothing: is LD_DEBUG ignored?";
    EXPECT_LE(m.libraries.size(), kFewLibraries) << listed(m);
    EXPECT_FALSE(maps_opencv(m) || maps_osmesa(m) || maps_llvm(m) || maps_mpi(m)) << listed(m);
    EXPECT_FALSE(maps(m, "libadam_")) << listed(m);
  }
}

TEST_F(Startup, SimulationWithoutAMovieMapsNoMediaAndNoMpi) {
  const Mapped m = run_mapped(tmp, {"simulate", example("quadruped"), "--seconds", "0.5", "--trajectory", tmp / "t.csv"});
  ASSERT_EQ(m.code, 0) << m.log;
  EXPECT_NE(m.log.find("quadruped: "), std::string::npos) << m.log;
  EXPECT_LE(m.libraries.size(), kFewLibraries) << listed(m);
  EXPECT_TRUE(maps(m, "libode")) << listed(m);
  EXPECT_FALSE(maps_opencv(m)) << listed(m);
  EXPECT_FALSE(maps_osmesa(m) || maps_llvm(m)) << listed(m);
  EXPECT_FALSE(maps_mpi(m)) << listed(m);
}

TEST_F(Startup, AMovieMapsTheMediaLibraryButNotMpi) {
  const Mapped m = run_mapped(tmp, {"simulate", example("quadruped"), "--seconds", "0.5", "--size", "64x48", "--video",
                                    tmp / "m.mp4", "--frames", tmp / "stills"});
  ASSERT_EQ(m.code, 0) << m.log;
  EXPECT_TRUE(fs::exists(tmp / "m.mp4"));
  EXPECT_TRUE(m.libraries.count("libadam_media.so")) << listed(m);
  EXPECT_TRUE(maps_opencv(m)) << listed(m);
  EXPECT_TRUE(maps_osmesa(m)) << listed(m);
  EXPECT_FALSE(maps_mpi(m)) << listed(m);
}

TEST_F(Startup, RenderMapsTheMediaLibraryButNotMpi) {
  const Mapped m = run_mapped(tmp, {"render", example("snake"), "--png", tmp / "s.png", "--size", "64x48"});
  ASSERT_EQ(m.code, 0) << m.log;
  EXPECT_TRUE(fs::exists(tmp / "s.png"));
  EXPECT_TRUE(m.libraries.count("libadam_media.so")) << listed(m);
  EXPECT_TRUE(maps_osmesa(m)) << listed(m);
  EXPECT_TRUE(maps_opencv(m)) << listed(m);  // the movies' library comes with it
  EXPECT_FALSE(maps_mpi(m)) << listed(m);
}

TEST_F(Startup, OnlyARunUnderMpiMapsMpi) {
  write_file(tmp / "tiny.toml", kTinyConfig);
  // the evolution and its worker processes, without the report at the end
  const Mapped plain = run_mapped(tmp, {"evolve", tmp / "tiny.toml", "--out", tmp / "plain", "--quiet", "--no-report"});
  ASSERT_EQ(plain.code, 0) << plain.log;
  EXPECT_FALSE(maps_mpi(plain) || maps_opencv(plain) || maps_osmesa(plain) || maps_llvm(plain)) << listed(plain);
  // --mpi without a launcher: a single rank (with the worker processes)
  const Mapped mpi = run_mapped(tmp, {"evolve", tmp / "tiny.toml", "--out", tmp / "mpi", "--quiet", "--no-report", "--mpi"},
                                mpi_env());
  ASSERT_EQ(mpi.code, 0) << mpi.log;
  EXPECT_TRUE(mpi.libraries.count("libadam_mpi.so")) << listed(mpi);
  EXPECT_TRUE(maps_mpi(mpi)) << listed(mpi);
  // (Open MPI's hwloc may open its OpenCL component, and an LLVM with it: not adam's)
  EXPECT_FALSE(maps_opencv(mpi) || maps_osmesa(mpi) || mpi.libraries.count("libadam_media.so")) << listed(mpi);
  EXPECT_EQ(differences(comparable_files(tmp / "mpi"), comparable_files(tmp / "plain")), "");
}

// adam without its plugins still does everything but draw, film, report and MPI, and
// says which file is missing where
class WithoutPlugins : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(tmp / "bin");
    fs::copy_file(ADAM_BINARY, adam);
  }
  TempDir tmp;
  const std::string adam = tmp / "bin/adam";
};

TEST_F(WithoutPlugins, TheScriptCommandsAndTheSimulationWork) {
  EXPECT_EQ(run_adam({"check", example("quadruped")}, tmp / "log", {}, adam), 0) << read_file(tmp / "log");
  EXPECT_EQ(run_adam({"simulate", example("snake"), "--seconds", "0.5"}, tmp / "log", {}, adam), 0)
      << read_file(tmp / "log");
}

TEST_F(WithoutPlugins, DrawingNamesTheMissingLibrary) {
  const std::string media = tmp / "bin/libadam_media.so";
  const std::vector<std::vector<std::string>> commands = {
      {"render", example("snake"), "--png", tmp / "s.png"},
      {"simulate", example("snake"), "--seconds", "0.5", "--video", tmp / "s.mp4"}};
  for (const auto& args : commands) {
    SCOPED_TRACE(args[0]);
    EXPECT_EQ(run_adam(args, tmp / "log", {}, adam), 1);
    const std::string log = read_file(tmp / "log");
    EXPECT_NE(log.find(media + ": error: cannot load the library: "), std::string::npos) << log;
    EXPECT_NE(log.find("adam needs libadam_media.so beside it to draw, film and write reports"), std::string::npos) << log;
  }
  EXPECT_FALSE(fs::exists(tmp / "s.png"));
  EXPECT_FALSE(fs::exists(tmp / "s.mp4"));
}

TEST_F(WithoutPlugins, MpiNamesTheMissingLibrary) {
  write_file(tmp / "tiny.toml", kTinyConfig);
  EXPECT_EQ(run_adam({"evolve", tmp / "tiny.toml", "--out", tmp / "run", "--mpi", "--quiet"}, tmp / "log", {}, adam), 1);
  const std::string log = read_file(tmp / "log");
  EXPECT_NE(log.find(tmp / "bin/libadam_mpi.so: error: cannot load the library: "), std::string::npos) << log;
  EXPECT_NE(log.find("to run under MPI"), std::string::npos) << log;
}

TEST_F(WithoutPlugins, ALibraryThatIsNotTheOneExpectedIsRefused) {
  // the MPI library where the media library should be: it lacks the media entry point
  fs::copy_file(fs::path(ADAM_BINARY).parent_path() / "libadam_mpi.so", tmp / "bin/libadam_media.so");
  EXPECT_EQ(run_adam({"render", example("snake"), "--png", tmp / "s.png"}, tmp / "log", {}, adam), 1);
  const std::string log = read_file(tmp / "log");
  EXPECT_NE(log.find("libadam_media.so: error: not a library of adam: it has no function adam_media_plugin"),
            std::string::npos)
      << log;
}

}  // namespace
}  // namespace adam::app
