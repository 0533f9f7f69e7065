#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include "app/commands.h"
#include "support/files.h"

namespace adam::app {
namespace {

std::string example(const std::string& name) { return adam::testing::source_path("examples/" + name + ".adam"); }

struct Ran {
  int code;
  std::string out;
  std::string err;
};

Ran simulate(SimulateOptions o) {
  std::ostringstream out, err;
  const int code = run_simulate(o, out, err);
  return {code, out.str(), err.str()};
}

namespace fs = std::filesystem;
using adam::testing::read_file;

class Simulate : public ::testing::Test {
 protected:
  adam::testing::TempDir tmp;
  const std::string& dir = tmp.path();
};

TEST_F(Simulate, JsonHasTheResult) {
  SimulateOptions o;
  o.robot = example("quadruped");
  o.json = true;
  const Ran r = simulate(o);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GE(j["distance"].get<double>(), 0.2);
  EXPECT_EQ(j["seconds"].get<double>(), 10.0);
  EXPECT_EQ(j["final_com"].size(), 3u);
  EXPECT_EQ(j["stopped_reason"], "completed");
  EXPECT_EQ(j["robot"], "quadruped");
}

TEST_F(Simulate, PlainSummaryAndSecondsOverride) {
  SimulateOptions o;
  o.robot = example("caterpillar");
  o.seconds = 2.0;
  const Ran r = simulate(o);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("caterpillar: "), std::string::npos);
  EXPECT_NE(r.out.find(" m in 2.0 s"), std::string::npos) << r.out;
}

TEST_F(Simulate, ConfigSetsThePhysics) {
  std::ofstream(dir + "/c.toml") << "[simulation]\nseconds = 1.5\nsettle = 0.5\n";
  SimulateOptions o;
  o.robot = example("caterpillar");
  o.config = dir + "/c.toml";
  o.json = true;
  const Ran r = simulate(o);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["seconds"].get<double>(), 1.5);
  EXPECT_EQ(j["settle"].get<double>(), 0.5);
}

TEST_F(Simulate, BadInputExitsOneWithAClearMessage) {
  std::ofstream(dir + "/bad.toml") << "[simulation]\ndt = 1\n";
  std::ofstream(dir + "/bad.adam") << "robot r body { module a rigid angle 95 }";
  SimulateOptions o;
  o.robot = example("caterpillar");
  o.config = dir + "/bad.toml";
  Ran r = simulate(o);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, dir + "/bad.toml:2:6: error: simulation.dt: value 1 outside [0.0005, 0.02]\n");
  o.config = dir + "/missing.toml";
  r = simulate(o);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("missing.toml: error: cannot read file"), std::string::npos);
  o.config = "";
  o.robot = dir + "/bad.adam";
  r = simulate(o);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("bad.adam:1:37: error: angle 95 outside [-90, 90]"), std::string::npos) << r.err;
  o.robot = example("caterpillar");
  o.seconds = -1.0;
  r = simulate(o);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("simulation.seconds: value -1 outside"), std::string::npos) << r.err;
}

TEST_F(Simulate, TwoProcessesGiveByteIdenticalTrajectories) {
  const auto run = [&](const std::string& out) {
    const std::string cmd = std::string(ADAM_BINARY) + " simulate " + example("quadruped") + " --seconds 3 --trajectory " +
                            out + " >/dev/null";
    return std::system(cmd.c_str());
  };
  ASSERT_EQ(run(dir + "/a.csv"), 0);
  ASSERT_EQ(run(dir + "/b.csv"), 0);
  const std::string a = read_file(dir + "/a.csv");
  EXPECT_GT(a.size(), 10000u);
  EXPECT_EQ(a, read_file(dir + "/b.csv"));
  // and the same as in this process
  SimulateOptions o;
  o.robot = example("quadruped");
  o.seconds = 3.0;
  o.trajectory = dir + "/c.csv";
  ASSERT_EQ(simulate(o).code, 0);
  EXPECT_EQ(a, read_file(dir + "/c.csv"));
  // 4 s (800 steps) at a frame every 7 steps plus the first frame, three comment lines and a header
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 800 / 7 + 1 + 4);
}

TEST_F(Simulate, ATrajectoryRateThatIsNotThePhysicsOnesIsNoted) {
  SimulateOptions o;
  o.robot = example("caterpillar");
  o.seconds = 0.5;
  o.trajectory = dir + "/t.csv";
  o.fps = 240;  // more than the 200 steps per second
  Ran r = simulate(o);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, o.trajectory + ": note: frames every 1 physics step of 0.005 s: 200.000 fps, not the 240 fps asked for\n");
  EXPECT_NE(read_file(o.trajectory).find("# adam trajectory (docs/trajectory.md): 200 frames per second"), std::string::npos);
  o.fps = 30;
  r = simulate(o);
  EXPECT_EQ(r.err, o.trajectory + ": note: frames every 7 physics steps of 0.005 s: 28.571 fps, not the 30 fps asked for\n");
  o.fps = 40;  // a divisor of the physics rate is kept as it is
  r = simulate(o);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::string csv = read_file(o.trajectory);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 60 + 1 + 4);  // 1.5 s at 40 fps
  // the hinge columns are named by the module paths
  EXPECT_NE(csv.find(",head_angle,head_target,head_rate,head_torque,head_work,s1_angle,"), std::string::npos);
  EXPECT_NE(csv.find(",cube9_contact,penetration\n"), std::string::npos);
}

TEST_F(Simulate, StopReasonsNameModulesByTheirPaths) {
  std::ofstream(dir + "/wild.toml") << "[simulation]\nmotor_stiffness = 100\nmotor_damping = 0.001\n"
                                       "torque_limit = 100\nspeed_limit = 1000\ndt = 0.02\n";
  std::ofstream(dir + "/s9.adam") << "robot r body { module base powered { P5 -> P0 : module s9 powered {\n"
                                     "  P5 -> P0 : module tip powered } } }\n"
                                     "control { default amplitude 60 frequency 3 }\n";
  SimulateOptions o;
  o.robot = dir + "/s9.adam";
  o.config = dir + "/wild.toml";
  const Ran r = simulate(o);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("stopped: the hinge of module s9 went to "), std::string::npos) << r.out;
}

TEST_F(Simulate, UnwritableTrajectoryIsAnError) {
  SimulateOptions o;
  o.robot = example("caterpillar");
  o.seconds = 1.0;
  o.trajectory = dir + "/no/such/dir/t.csv";
  const Ran r = simulate(o);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no/such/dir"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace adam::app

namespace adam::app {
namespace {

std::string ffprobe(const std::string& path) {
  const std::string cmd = "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                          "stream=codec_name,width,height,nb_read_frames -of csv=p=0 " + path;
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[256];
    while (fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  return out;
}

TEST_F(Simulate, VideoOfTheWholeEpisode) {
  SimulateOptions o;
  o.robot = example("quadruped");
  o.seconds = 2.0;
  o.video = dir + "/q.mp4";
  o.frames = dir + "/frames";
  o.size = "320x240";
  const Ran r = simulate(o);
  ASSERT_EQ(r.code, 0) << r.err;
  // settle 1 s + 2 s at 30 fps: the trajectory's 86 frames, a frame every 7 steps, last 3.01 s
  EXPECT_EQ(ffprobe(o.video), "h264,320,240,90\n");
  EXPECT_NE(r.out.find("90 frames, 3.00 s, 3 stills"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir + "/frames/frame_0002.png"));
}

TEST_F(Simulate, BadMovieRequestsFailBeforeAnythingIsWritten) {
  SimulateOptions o;
  o.robot = example("caterpillar");
  o.seconds = 1.0;
  o.video = dir + "/odd.mp4";
  o.size = "321x240";
  Ran r = simulate(o);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("even"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(o.video));
  o.size = "320x240";
  o.shaders = dir + "/no_shaders";
  r = simulate(o);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no_shaders"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(o.video));
  // stills need a movie
  const std::string cmd = std::string(ADAM_BINARY) + " simulate " + example("caterpillar") + " --frames " + dir +
                          "/f >/dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
}

}  // namespace
}  // namespace adam::app
