#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace adam::render {

namespace {

// the side camera looks level from -y, whatever the def's angles say
constexpr double kSideAzimuth = -90.0;  // deg

bool level(const CameraDef& def) { return def.mode == CameraMode::top || def.mode == CameraMode::side; }
double tilt_of(const CameraDef& def) { return level(def) ? 0.0 : core::deg_to_rad(def.tilt); }

// the angle from the subject's centre to the nearest edge of the picture, so that a
// sphere there fits both ways
double half_fov(const CameraDef& def) {
  const double half_y = core::deg_to_rad(def.fov_y) / 2.0;
  const double half_x = std::atan(std::tan(half_y) * def.aspect);
  return std::min(half_y - tilt_of(def), half_x);
}

// critically damped spring toward `goal` (Game Programming Gems 4, 1.10): smooth in
// position and velocity, never overshoots, stable for any dt
double smooth_damp(double current, double goal, double& velocity, double smooth_time, double dt) {
  const double omega = 2.0 / std::max(smooth_time, 1e-6);
  const double x = omega * dt;
  const double decay = 1.0 / (1.0 + x + 0.48 * x * x + 0.235 * x * x * x);
  const double change = current - goal;
  const double temp = (velocity + omega * change) * dt;
  velocity = (velocity - omega * temp) * decay;
  return goal + (change + temp) * decay;
}

}  // namespace

Sphere bounding_sphere(const std::vector<Cube>& cubes) {
  if (cubes.empty()) return {};
  core::Vec3 lo = core::Vec3::Constant(std::numeric_limits<double>::infinity());
  core::Vec3 hi = -lo;
  for (const auto& c : cubes) {
    lo = lo.cwiseMin(c.pose.position);
    hi = hi.cwiseMax(c.pose.position);
  }
  Sphere s{(lo + hi) / 2.0, 0.0};
  for (const auto& c : cubes)
    s.radius = std::max(s.radius, (c.pose.position - s.center).norm() + c.edge * std::sqrt(3.0) / 2.0);
  return s;
}

std::string_view camera_mode_name(CameraMode mode) {
  switch (mode) {
    case CameraMode::chase: return "chase";
    case CameraMode::side: return "side";
    case CameraMode::top: return "top";
    case CameraMode::fixed: return "fixed";
  }
  return "chase";
}

std::optional<CameraMode> camera_mode_from_name(std::string_view name) {
  for (CameraMode m : kCameraModes)
    if (camera_mode_name(m) == name) return m;
  return std::nullopt;
}

CameraRig::CameraRig(const CameraDef& def) : m_def(def) {}

Camera CameraRig::place(const core::Vec3& target, double distance) const {
  Camera camera;
  camera.fov_y = m_def.fov_y;
  camera.target = target;
  if (m_def.mode == CameraMode::top) {
    camera.eye = target + core::Vec3(0.0, 0.0, distance);
    camera.up = core::Vec3::UnitY();
  } else {
    const bool side = m_def.mode == CameraMode::side;
    const double az = core::deg_to_rad(side ? kSideAzimuth : m_def.azimuth);
    const double el = side ? 0.0 : core::deg_to_rad(m_def.elevation);
    const core::Vec3 flat(std::cos(az), std::sin(az), 0.0);
    camera.eye = target + (flat * std::cos(el) + core::Vec3::UnitZ() * std::sin(el)) * distance;
    // looking a little above the subject, which then sits `tilt` below the centre
    const double pitch = el - tilt_of(m_def);
    camera.target = camera.eye - (flat * std::cos(pitch) + core::Vec3::UnitZ() * std::sin(pitch)) * distance;
    camera.up = core::Vec3::UnitZ();
  }
  camera.near = std::clamp(distance * 0.02, 0.005, 0.05);
  camera.far = std::max(200.0, distance * 50.0);
  return camera;
}

Camera CameraRig::update(const Sphere& subject, double dt) {
  const double sin_half = std::sin(half_fov(m_def));
  const double radius = std::max(subject.radius, m_def.min_radius);
  if (!m_started) {
    m_started = true;
    m_target = subject.center;
    m_radius = radius;
    m_fixed = place(m_target, m_def.margin * radius / sin_half);
    return m_fixed;
  }
  if (m_def.mode == CameraMode::fixed) return m_fixed;

  // both the followed point and the framed radius are critically damped springs, so
  // limbs that swing or a centre that twitches do not shake the picture
  for (int i = 0; i < 3; ++i)
    m_target[i] = smooth_damp(m_target[i], subject.center[i], m_target_velocity[i], m_def.follow_time, dt);
  m_radius = smooth_damp(m_radius, radius, m_radius_velocity, m_def.zoom_time, dt);
  // a spring lags a steadily moving subject by velocity x smoothing time; leading by as
  // much keeps a fast robot in the middle of the picture
  const core::Vec3 look = m_target + m_target_velocity * m_def.follow_time;
  double distance = m_def.margin * std::max(m_radius, m_def.min_radius) / sin_half;
  // whatever the springs did, back off until the whole subject is inside: its centre is
  // `off` from the point looked at, and may be that much nearer the camera
  const double off = (look - subject.center).norm();
  distance = std::max(distance, off + (off + radius) / (0.95 * sin_half));
  return place(look, distance);
}

Eigen::Matrix4d view_matrix(const Camera& camera) {
  const core::Vec3 f = (camera.target - camera.eye).normalized();
  const core::Vec3 s = f.cross(camera.up).normalized();
  const core::Vec3 u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(camera.eye);
  m(1, 3) = -u.dot(camera.eye);
  m(2, 3) = f.dot(camera.eye);
  return m;
}

Eigen::Matrix4d projection_matrix(const Camera& camera, double aspect) {
  const double t = 1.0 / std::tan(core::deg_to_rad(camera.fov_y) / 2.0);
  const double n = camera.near;
  const double f = camera.far;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2.0 * f * n / (n - f);
  m(3, 2) = -1.0;
  return m;
}

std::optional<Eigen::Vector2d> project(const Camera& camera, int width, int height, const core::Vec3& point) {
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  const Eigen::Vector4d clip =
      projection_matrix(camera, aspect) * view_matrix(camera) * Eigen::Vector4d(point.x(), point.y(), point.z(), 1.0);
  if (clip.w() <= 0.0) return std::nullopt;
  const double x = clip.x() / clip.w();
  const double y = clip.y() / clip.w();
  return Eigen::Vector2d((x + 1.0) / 2.0 * width, (1.0 - y) / 2.0 * height);
}

}  // namespace adam::render
