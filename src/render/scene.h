#pragma once
// What the renderer draws: plain data with no simulation or robot types in it. Lengths
// in metres, world z up, the ground is the plane z = 0.

#include <vector>

#include "core/math.h"

namespace adam::render {

/// A colour in sRGB, each channel in [0, 1].
struct Rgb {
  float r = 0.0f;
  float g = 0.0f;
  float b = 0.0f;
};

// module colours as in the paper, plus the marks drawn on top of them
inline constexpr Rgb kRigidColour{0.09f, 0.09f, 0.10f};
inline constexpr Rgb kPoweredColour{0.52f, 0.53f, 0.55f};
inline constexpr Rgb kElasticColour{0.95f, 0.95f, 0.93f};
inline constexpr Rgb kHingeColour{0.96f, 0.62f, 0.10f};
inline constexpr Rgb kPathColour{0.80f, 0.12f, 0.22f};

/// One cube of a module. It is drawn slightly inset with darkened edges, so that the
/// seam between the two cubes of a module, and between modules, stays visible.
struct Cube {
  core::Pose pose;     ///< centre and orientation
  double edge = 0.06;  ///< m, > 0
  Rgb colour = kPoweredColour;
};

/// A short rod along a hinge axis, poking out of the module's sides at the seam.
struct HingeMark {
  core::Vec3 center = core::Vec3::Zero();
  core::Vec3 axis = core::Vec3::UnitY();  ///< unit direction of the hinge axis
  double length = 0.07;                   ///< m, a little longer than the cube edge
  double radius = 0.008;                  ///< m
  Rgb colour = kHingeColour;
};

struct Camera {
  core::Vec3 eye{1.0, -1.0, 0.6};
  core::Vec3 target = core::Vec3::Zero();
  core::Vec3 up = core::Vec3::UnitZ();  ///< any vector not parallel to the view direction
  double fov_y = 40.0;                  ///< deg, vertical field of view, in (0, 180)
  double near = 0.02;                   ///< m, > 0
  double far = 200.0;                   ///< m, > near
};

struct Scene {
  std::vector<Cube> cubes;
  std::vector<HingeMark> hinges;
  std::vector<core::Vec3> path;  ///< centre-of-mass trail, drawn on the ground (z ignored)
  double path_width = 0.02;      ///< m
  Camera camera;
  /// Direction the sunlight travels (pointing down), need not be unit length.
  core::Vec3 light_direction{0.27, 0.58, -0.77};
};

}  // namespace adam::render
