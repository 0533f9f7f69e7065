#pragma once
// Cameras that keep a robot in frame. A camera frames a bounding sphere; the chase, side
// and top cameras follow it with critically damped smoothing (no overshoot, no jitter from
// limbs moving), the fixed camera never moves after its first frame.

#include <optional>
#include <string_view>
#include <vector>

#include "core/math.h"
#include "render/scene.h"

namespace adam::render {

struct Sphere {
  core::Vec3 center = core::Vec3::Zero();
  double radius = 0.0;  ///< m, >= 0
};

/// A sphere that holds every cube whole.
Sphere bounding_sphere(const std::vector<Cube>& cubes);

/// chase: from the side and above; side: level with the subject, from its right (-y), so
/// that a robot walking along +x crosses the picture left to right; top: straight down;
/// fixed: as chase, but it stays where the first frame put it.
enum class CameraMode { chase, side, top, fixed };

/// Every mode, in the order of the enum.
inline constexpr CameraMode kCameraModes[] = {CameraMode::chase, CameraMode::side, CameraMode::top, CameraMode::fixed};

std::string_view camera_mode_name(CameraMode mode);
std::optional<CameraMode> camera_mode_from_name(std::string_view name);

/// Settings of a CameraRig; the defaults give the look of Adam's movies.
struct CameraDef {
  CameraMode mode = CameraMode::chase;
  double aspect = 4.0 / 3.0;     ///< width / height, > 0
  double fov_y = 45.0;           ///< deg, vertical field of view
  double azimuth = -62.0;        ///< deg, chase and fixed: direction from the subject to the eye, about z from +x
  double elevation = 22.0;       ///< deg, chase and fixed: height of the eye above the subject, seen from it
  double tilt = 7.0;             ///< deg, chase and fixed: the subject sits this far below the view's centre, so the horizon shows
  double margin = 1.35;          ///< framing distance as a multiple of the tightest fit, > 1
  double min_radius = 0.12;      ///< m, small robots are framed as if this big
  double follow_time = 0.35;     ///< s, smoothing time of the followed point
  double zoom_time = 0.8;        ///< s, smoothing time of the framed radius
};

/// A camera that follows a subject over frames.
class CameraRig {
 public:
  explicit CameraRig(const CameraDef& def = {});

  /// The camera for a frame `dt` seconds after the previous one. The first call frames
  /// `subject` at once; a fixed camera keeps that first framing.
  Camera update(const Sphere& subject, double dt);

  const CameraDef& def() const { return m_def; }

 private:
  Camera place(const core::Vec3& target, double distance) const;

  CameraDef m_def;
  bool m_started = false;
  core::Vec3 m_target = core::Vec3::Zero();
  core::Vec3 m_target_velocity = core::Vec3::Zero();
  double m_radius = 0.0;
  double m_radius_velocity = 0.0;
  Camera m_fixed;
};

/// World to camera (right-handed, looking down -z).
Eigen::Matrix4d view_matrix(const Camera& camera);

/// Camera to clip space, OpenGL conventions (depth in [-1, 1]).
Eigen::Matrix4d projection_matrix(const Camera& camera, double aspect);

/// Pixel position (x right, y down, origin at the top-left corner of the image) of a
/// world point, or nullopt when it lies behind the camera.
std::optional<Eigen::Vector2d> project(const Camera& camera, int width, int height, const core::Vec3& point);

}  // namespace adam::render
