#pragma once
// A real recorded episode for the replay tests: the quadruped example (11 modules) over
// 1 s of settling and 10 s timed, at 40 frames per second, with its module paths.

#include <gtest/gtest.h>

#include "script/script.h"
#include "sim/episode.h"
#include "support/files.h"

namespace adam::testing {

struct RecordedEpisode {
  robot::Robot robot;
  sim::Trajectory trajectory;
};

inline RecordedEpisode quadruped_episode() {
  RecordedEpisode out;
  auto loaded = script::load(read_file(source_path("examples/quadruped.adam")), "quadruped.adam");
  EXPECT_TRUE(loaded.ok());
  if (!loaded) return out;
  out.robot = loaded->robot;
  sim::Settings settings;
  settings.seconds = 10.0;
  settings.settle = 1.0;
  // 40 fps divides the physics rate (200 Hz): 441 frames on an even grid
  const sim::Recording recording{40.0};
  sim::simulate(out.robot, settings, &recording, &out.trajectory, &loaded->paths);
  return out;
}

}  // namespace adam::testing
