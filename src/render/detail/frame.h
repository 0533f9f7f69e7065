#pragma once
// The CPU half of drawing a frame, free of GL: per-instance data of the boxes and rods,
// the light's view for the shadow map and the patch of ground it covers, and the part
// of the picture the robot covers.

#include <array>
#include <vector>

#include "core/math.h"
#include "render/scene.h"

namespace adam::render::detail {

/// One box or rod: model matrix (column-major) and sRGB colour; a says how its edges are
/// drawn: 1 with a seam, 0.5 with soft long sides (blended), 0 plain.
struct Instance {
  float model[16];
  float colour[4];
};

struct Instances {
  std::vector<Instance> cubes;  ///< the robot's cubes, drawn slightly inset
  std::vector<Instance> trail;  ///< flat boxes along the centre-of-mass trail
  std::vector<Instance> rods;   ///< hinge marks, for the cylinder mesh
};

/// The trail is made wide enough to span `trail_width_per_metre` x its distance from
/// the eye as seen from there (it lies flat, so seen from low it looks thinner), so
/// that far away it stays a continuous line of a pixel or two.
Instances make_instances(const Scene& scene, double trail_width_per_metre = 0.0);

struct LightView {
  Eigen::Matrix4d view_projection = Eigen::Matrix4d::Identity();  ///< world to shadow-map clip space
  core::Vec3 to_sun = core::Vec3::UnitZ();                        ///< unit vector toward the light
  double texel = 0.0;                                              ///< m, world size of a shadow-map texel
  std::array<Eigen::Vector2d, 4> patch;  ///< ground corners the map covers, in triangle-strip order
  bool casts = false;                    ///< whether there is anything to cast a shadow
};

/// An orthographic view along the light that holds every cube and the ground their
/// shadows fall on.
LightView light_view(const Scene& scene, int shadow_map_size);

/// Pixels in GL window coordinates (origin bottom-left), x in [x0, x1), y in [y0, y1).
struct PixelRect {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

/// The part of a width x height picture the cubes and rods may cover, with a margin;
/// the whole picture when some of them lie behind the camera.
PixelRect robot_pixels(const Scene& scene, const Eigen::Matrix4d& view_projection, int width, int height);

}  // namespace adam::render::detail
