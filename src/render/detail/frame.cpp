#include "render/detail/frame.h"

#include <algorithm>
#include <cmath>

#include "render/camera.h"

namespace adam::render::detail {

namespace {

// the look, in metres
constexpr double kCubeInset = 0.965;  // cubes are drawn this much smaller, so seams show as gaps
constexpr double kTrailHeight = 0.002;

Eigen::Matrix4d transform(const core::Mat3& rotation, const core::Vec3& position, const core::Vec3& scale) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = rotation * scale.asDiagonal();
  m.block<3, 1>(0, 3) = position;
  return m;
}

enum class Edges { plain, seam, soft };

Instance make_instance(const Eigen::Matrix4d& model, const Rgb& colour, Edges edges) {
  Instance inst{};
  const Eigen::Matrix4f m = model.cast<float>();
  std::copy(m.data(), m.data() + 16, inst.model);
  inst.colour[0] = colour.r;
  inst.colour[1] = colour.g;
  inst.colour[2] = colour.b;
  inst.colour[3] = edges == Edges::seam ? 1.0f : edges == Edges::soft ? 0.5f : 0.0f;
  return inst;
}

// a rotation whose y column is `axis`
core::Mat3 frame_with_y(const core::Vec3& axis) {
  const core::Vec3 y = axis.normalized();
  const core::Vec3 helper = std::abs(y.z()) < 0.9 ? core::Vec3::UnitZ() : core::Vec3::UnitX();
  const core::Vec3 x = y.cross(helper).normalized();
  core::Mat3 r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = x.cross(y);
  return r;
}

Eigen::Matrix4d orthographic(double half_width, double near, double far) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 1.0 / half_width;
  m(1, 1) = 1.0 / half_width;
  m(2, 2) = -2.0 / (far - near);
  m(2, 3) = -(far + near) / (far - near);
  return m;
}

}  // namespace

Instances make_instances(const Scene& scene, double trail_width_per_metre) {
  Instances out;
  out.cubes.reserve(scene.cubes.size());
  for (const auto& c : scene.cubes)
    out.cubes.push_back(make_instance(
        transform(c.pose.rotation, c.pose.position, core::Vec3::Constant(c.edge * kCubeInset)), c.colour, Edges::seam));
  for (std::size_t i = 1; i < scene.path.size(); ++i) {
    const Eigen::Vector2d a = scene.path[i - 1].head<2>();
    const Eigen::Vector2d b = scene.path[i].head<2>();
    const double length = (b - a).norm();
    if (!(length > 1e-6)) continue;
    const Eigen::Vector2d along = (b - a) / length;
    core::Mat3 rotation;
    rotation << along.x(), -along.y(), 0, along.y(), along.x(), 0, 0, 0, 1;
    const Eigen::Vector2d mid = (a + b) / 2.0;
    const core::Vec3 centre(mid.x(), mid.y(), kTrailHeight / 2.0);
    const core::Vec3 to_eye = scene.camera.eye - centre;
    const core::Vec3 across(-along.y(), along.x(), 0.0);
    const double seen = std::max(across.cross(to_eye.normalized()).norm(), 0.1);
    const double width = std::max(scene.path_width, trail_width_per_metre * to_eye.norm() / seen);
    // the pieces meet end to end: overlapping, their soft sides would blend twice
    out.trail.push_back(make_instance(transform(rotation, centre, core::Vec3(length, width, kTrailHeight)),
                                      kPathColour, Edges::soft));
  }
  for (const auto& m : scene.hinges)
    out.rods.push_back(make_instance(
        transform(frame_with_y(m.axis), m.center, core::Vec3(2.0 * m.radius, m.length, 2.0 * m.radius)), m.colour,
        Edges::plain));
  return out;
}

LightView light_view(const Scene& scene, int shadow_map_size) {
  LightView view;
  core::Vec3 travel = scene.light_direction;
  if (!travel.allFinite() || travel.norm() < 1e-9) travel = Scene{}.light_direction;
  travel.normalize();
  view.to_sun = -travel;
  view.casts = !scene.cubes.empty();

  const Sphere casters = bounding_sphere(scene.cubes);
  const double radius = std::max(casters.radius, 0.05) * 1.05;
  Camera light;
  light.eye = casters.center - travel * (2.0 * radius);
  light.target = casters.center;
  light.up = std::abs(travel.z()) > 0.99 ? core::Vec3::UnitX() : core::Vec3::UnitZ();
  // deep enough to reach the ground behind the casters, however low the sun
  const double down = std::min(travel.z(), -0.1);
  const double to_ground = (casters.center.z() + radius) / -down;
  view.view_projection = orthographic(radius, 0.5 * radius, 3.0 * radius + to_ground + 0.05) * view_matrix(light);
  view.texel = 2.0 * radius / shadow_map_size;

  // where the four long edges of the light's box meet the plane z = 0
  const core::Vec3 right = travel.cross(light.up).normalized();
  const core::Vec3 up = right.cross(travel);
  int corner = 0;
  for (const double b : {-1.0, 1.0})
    for (const double a : {-1.0, 1.0}) {
      const core::Vec3 edge = casters.center + radius * (a * right + b * up);
      view.patch[static_cast<std::size_t>(corner++)] = (edge + travel * (-edge.z() / down)).head<2>();
    }
  return view;
}

PixelRect robot_pixels(const Scene& scene, const Eigen::Matrix4d& view_projection, int width, int height) {
  const PixelRect all{0, 0, width, height};
  double lo_x = width, lo_y = height, hi_x = 0.0, hi_y = 0.0;
  bool any = false;
  const auto add = [&](const core::Vec3& p) {
    const Eigen::Vector4d clip = view_projection * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
    if (clip.w() <= 1e-6) return false;
    const double x = (clip.x() / clip.w() + 1.0) / 2.0 * width;
    const double y = (clip.y() / clip.w() + 1.0) / 2.0 * height;
    lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x);
    lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
    any = true;
    return true;
  };
  for (const auto& c : scene.cubes) {
    // the cube's bounding sphere, as the corners of the box around it
    const double r = c.edge * 0.87;
    for (int i = 0; i < 8; ++i)
      if (!add(c.pose.position + core::Vec3(i & 1 ? r : -r, i & 2 ? r : -r, i & 4 ? r : -r))) return all;
  }
  for (const auto& m : scene.hinges)
    for (const double end : {-0.5, 0.5})
      if (!add(m.center + m.axis.normalized() * (m.length * end))) return all;
  if (!any) return {};
  // a margin for the edge pixels multisampling smooths
  PixelRect rect{static_cast<int>(std::floor(lo_x)) - 2, static_cast<int>(std::floor(lo_y)) - 2,
                 static_cast<int>(std::ceil(hi_x)) + 2, static_cast<int>(std::ceil(hi_y)) + 2};
  rect.x0 = std::clamp(rect.x0, 0, width);
  rect.x1 = std::clamp(rect.x1, 0, width);
  rect.y0 = std::clamp(rect.y0, 0, height);
  rect.y1 = std::clamp(rect.y1, 0, height);
  return rect;
}

}  // namespace adam::render::detail
