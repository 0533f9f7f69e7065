#include "sim/gait.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace adam::sim {

namespace {

// s: frames this close before the settle time still belong to the timed phase (their
// times are step counts times dt, the settle time is not)
constexpr double kTimeSlack = 1e-9;

bool touches(const TrajectoryFrame& f, int cube) {
  return std::binary_search(f.ground_contacts.begin(), f.ground_contacts.end(), cube);
}

double body_length(const TrajectoryFrame& f, double edge) {
  double longest = 0;
  for (std::size_t a = 0; a < f.cubes.size(); ++a)
    for (std::size_t b = a + 1; b < f.cubes.size(); ++b) {
      const core::Vec3 d = f.cubes[b].position - f.cubes[a].position;
      longest = std::max(longest, std::hypot(d.x(), d.y()));
    }
  return f.cubes.empty() ? 0.0 : longest + edge;
}

CubeGait cube_gait(const std::vector<const TrajectoryFrame*>& frames, int cube, double seconds, int& touchdowns) {
  CubeGait out;
  double down = 0;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    if (!touches(*frames[i], cube)) continue;
    const double start = frames[i - 1]->time, end = frames[i]->time;
    down += end - start;
    if (!out.contacts.empty() && out.contacts.back().end == start) out.contacts.back().end = end;
    else out.contacts.push_back({start, end});
    if (!touches(*frames[i - 1], cube)) ++touchdowns;
  }
  out.duty_factor = seconds > 0 ? std::clamp(down / seconds, 0.0, 1.0) : 0.0;
  return out;
}

// J, hinge j's positive work over the frames
double hinge_work(const Trajectory& t, const std::vector<const TrajectoryFrame*>& frames, std::size_t j) {
  const bool exact = std::any_of(t.frames.begin(), t.frames.end(), [&](const TrajectoryFrame& f) {
    return j < f.hinges.size() && f.hinges[j].positive_work != 0;
  });
  if (exact) return frames.back()->hinges[j].positive_work - frames.front()->hinges[j].positive_work;
  double work = 0;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    const HingeSample& h = frames[i]->hinges[j];
    work += std::max(0.0, h.torque * core::deg_to_rad(h.rate)) * (frames[i]->time - frames[i - 1]->time);
  }
  return work;
}

}  // namespace

GaitStats gait_stats(const Trajectory& trajectory) {
  GaitStats out;
  std::vector<const TrajectoryFrame*> timed;
  for (const auto& f : trajectory.frames)
    if (f.time >= trajectory.settle - kTimeSlack) timed.push_back(&f);
  const std::size_t ncube = trajectory.frames.empty() ? 0 : trajectory.frames.front().cubes.size();
  out.cubes.resize(ncube);
  if (timed.size() < 2) return out;
  const TrajectoryFrame& first = *timed.front();
  const TrajectoryFrame& last = *timed.back();
  out.seconds = last.time - first.time;
  out.distance = std::hypot(last.com.x() - first.com.x(), last.com.y() - first.com.y());
  out.mean_speed = out.seconds > 0 ? out.distance / out.seconds : 0.0;
  out.body_length = body_length(first, trajectory.edge);
  out.body_lengths_per_second = out.body_length > 0 ? out.mean_speed / out.body_length : 0.0;

  int touchdowns = 0;
  for (std::size_t c = 0; c < ncube; ++c) out.cubes[c] = cube_gait(timed, static_cast<int>(c), out.seconds, touchdowns);
  out.contacts_per_second = out.seconds > 0 ? touchdowns / out.seconds : 0.0;

  const std::size_t nhinge = first.hinges.size();
  const bool sampled = std::all_of(timed.begin(), timed.end(), [&](const TrajectoryFrame* f) {
    return f->hinges.size() == nhinge;
  });
  if (sampled)
    for (std::size_t j = 0; j < nhinge; ++j) out.positive_work += hinge_work(trajectory, timed, j);
  out.mean_power = out.seconds > 0 ? out.positive_work / out.seconds : 0.0;
  const double weight_distance = trajectory.total_mass * trajectory.gravity * out.distance;
  out.cost_of_transport = weight_distance > 0 ? out.positive_work / weight_distance : 0.0;

  for (const TrajectoryFrame* f : timed) out.max_penetration = std::max(out.max_penetration, f->penetration);
  return out;
}

}  // namespace adam::sim
