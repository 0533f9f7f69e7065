#include "media/race.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/interrupt.h"
#include "core/numbers.h"
#include "media/detail/frames.h"
#include "media/detail/movie_run.h"
#include "video/caption.h"

namespace adam::media {

namespace {

constexpr double kLaneGap = 2.0;  // cube edges between the reaches of neighbouring robots
// the camera: from the near side of the lanes (-y), looking across them from this high, so
// that the lanes lie one above the other in the picture and the robots run left to right
constexpr double kAcrossAzimuth = -90.0;  // deg
constexpr double kAcrossElevation = 60.0;  // deg
constexpr double kAcrossMargin = 1.1;      // the pack is framed this much wider than its bounding sphere

// the least and greatest y any cube of the episode reaches
std::pair<double, double> sideways_reach(const sim::Trajectory& trajectory) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  const double r = trajectory.edge * std::sqrt(3.0) / 2.0;  // a cube's half diagonal
  for (const auto& f : trajectory.frames)
    for (const auto& c : f.cubes) {
      lo = std::min(lo, c.position.y() - r);
      hi = std::max(hi, c.position.y() + r);
    }
  return {lo, hi};
}

core::Vec3 lane_offset(const std::vector<double>& lanes, std::size_t i) { return {0.0, lanes[i], 0.0}; }

// merges the robot of `more` into `into`; the renderer draws one trail a scene, and a
// race shows none rather than one robot's
void add_scene(render::Scene& into, const render::Scene& more) {
  into.cubes.insert(into.cubes.end(), more.cubes.begin(), more.cubes.end());
  into.hinges.insert(into.hinges.end(), more.hinges.begin(), more.hinges.end());
}

std::vector<std::string> race_caption(double t, double settle) {
  std::vector<std::string> lines = {"t " + core::format_fixed(t, 2) + " s"};
  lines.push_back(t < settle ? "settling" : "race");
  return lines;
}

}  // namespace

RaceEntry heading_along_x(RaceEntry entry) {
  auto& frames = entry.trajectory.frames;
  if (frames.empty()) return entry;
  const auto start = std::find_if(frames.begin(), frames.end(),
                                  [&](const sim::TrajectoryFrame& f) { return f.time >= entry.trajectory.settle; });
  const core::Vec3 from = start == frames.end() ? frames.front().com : start->com;
  const core::Vec3 way = frames.back().com - from;
  if (std::hypot(way.x(), way.y()) < 1e-9) return entry;  // it went nowhere: any heading is as good
  const core::Mat3 turn = Eigen::AngleAxisd(-std::atan2(way.y(), way.x()), core::Vec3::UnitZ()).toRotationMatrix();
  const core::Vec3 pivot(from.x(), from.y(), 0.0);
  const auto turned = [&](const core::Vec3& p) -> core::Vec3 { return turn * (p - pivot) + pivot; };
  for (auto& f : frames) {
    for (auto& c : f.cubes) {
      c.position = turned(c.position);
      c.rotation = turn * c.rotation;
    }
    f.com = turned(f.com);
  }
  return entry;
}

std::vector<double> race_lanes(const std::vector<RaceEntry>& entries) {
  std::vector<std::pair<double, double>> reach;
  double widest = 0.0;
  double edge = 0.0;
  for (const auto& e : entries) {
    reach.push_back(e.trajectory.frames.empty() ? std::pair{0.0, 0.0} : sideways_reach(e.trajectory));
    widest = std::max(widest, reach.back().second - reach.back().first);
    edge = std::max(edge, e.trajectory.edge);
  }
  const double lane = widest + kLaneGap * edge;
  std::vector<double> offsets;
  for (std::size_t i = 0; i < entries.size(); ++i)
    offsets.push_back(static_cast<double>(i) * lane - (reach[i].first + reach[i].second) / 2.0);
  return offsets;
}

std::vector<int> race_ranks(const std::vector<double>& distances) {
  std::vector<std::size_t> order(distances.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return distances[a] > distances[b]; });
  std::vector<int> ranks(distances.size());
  for (std::size_t place = 0; place < order.size(); ++place) ranks[order[place]] = static_cast<int>(place) + 1;
  return ranks;
}

render::Scene race_scene(const std::vector<RaceEntry>& entries, const std::vector<double>& lanes, double t) {
  render::Scene scene;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    detail::EpisodeScenes scenes(entries[i].robot, entries[i].trajectory, lane_offset(lanes, i));
    add_scene(scene, scenes.at(t).scene);
  }
  return scene;
}

core::Result<Movie> write_race(const std::vector<RaceEntry>& entries, const std::string& path,
                               const MovieOptions& options) {
  // 1. everything that can be checked before any work
  if (entries.empty()) return detail::fail(path, "a race needs at least one robot");
  double duration = 0.0;
  for (const auto& e : entries) {
    if (auto ok = detail::check_trajectory(e.robot, e.trajectory, path); !ok) return ok.diagnostics();
    duration = std::max(duration, detail::duration_of(e.trajectory));
  }
  auto run = detail::MovieRun::open(path, options);
  if (!run) return run.diagnostics();

  // 2. every robot at every moment, running along +x in its lane; the camera frames them all
  std::vector<RaceEntry> racers;
  for (const auto& e : entries) racers.push_back(heading_along_x(e));
  const std::vector<double> lanes = race_lanes(racers);
  std::vector<detail::EpisodeScenes> episodes;
  for (std::size_t i = 0; i < racers.size(); ++i)
    episodes.emplace_back(racers[i].robot, racers[i].trajectory, lane_offset(lanes, i));
  render::CameraDef across;
  across.aspect = static_cast<double>(options.width) / options.height;
  across.azimuth = kAcrossAzimuth;
  across.elevation = kAcrossElevation;
  across.margin = kAcrossMargin;
  detail::ViewCamera camera(across, options.fps);
  const double start = entries.front().trajectory.frames.front().time;
  const double settle = entries.front().trajectory.settle;
  const int count = detail::frame_count(duration, options.fps);
  for (int k = 0; k < count; ++k) {
    if (core::interrupted()) return detail::fail(path, "interrupted: the unfinished movie was removed");
    const double t = start + k / options.fps;
    render::Scene scene;
    std::vector<double> distances;
    std::vector<core::Vec3> tops;  // where each robot's label goes
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const auto moment = episodes[i].at(t);
      add_scene(scene, moment.scene);
      distances.push_back(moment.distance);
      double top = 0.0;
      for (const auto& c : moment.frame.cubes) top = std::max(top, c.position.z());
      tops.push_back({moment.frame.com.x(), moment.frame.com.y(), top + entries[i].trajectory.edge});
    }
    scene.camera = camera.next(render::bounding_sphere(scene.cubes));
    auto image = (*run)->renderer().render(scene);
    if (!image) return image.diagnostics();
    const std::vector<int> ranks = race_ranks(distances);
    std::vector<video::Label> labels;
    for (std::size_t i = 0; i < entries.size(); ++i)
      if (const auto at = render::project(scene.camera, options.width, options.height, tops[i]))
        labels.push_back({at->x(), at->y(),
                          std::to_string(ranks[i]) + ". " + entries[i].label + " " +
                              core::format_fixed(distances[i], 2) + " m"});
    video::draw_labels(*image, labels);
    video::draw_caption(*image, race_caption(t, settle));
    if (auto ok = (*run)->add(std::move(image).value(), t - start, t); !ok) return ok.diagnostics();
  }

  // 3. the movie under its final name
  return (*run)->finish();
}

}  // namespace adam::media
