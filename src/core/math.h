#pragma once
// Small geometry vocabulary shared by every subsystem: Eigen vectors and rotation
// matrices, poses, and trigonometry that is exact at multiples of 90 degrees so that
// right-angle attachments give exactly axis-aligned frames.

#include <Eigen/Dense>

namespace adam::core {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

inline constexpr double kPi = 3.14159265358979323846;

constexpr double deg_to_rad(double deg) { return deg * (kPi / 180.0); }
constexpr double rad_to_deg(double rad) { return rad * (180.0 / kPi); }

/// cos and sin of an angle in degrees; exact (0, ±1) at multiples of 90.
double cos_deg(double deg);
double sin_deg(double deg);

/// Rotation by `deg` degrees about the unit vector `axis` (right-hand rule).
Mat3 rotation_about(const Vec3& axis, double deg);

/// A rigid transform: x_world = rotation * x_local + position.
struct Pose {
  Mat3 rotation = Mat3::Identity();
  Vec3 position = Vec3::Zero();

  Vec3 apply(const Vec3& local) const { return rotation * local + position; }
  Vec3 apply_direction(const Vec3& local) const { return rotation * local; }
  Pose operator*(const Pose& inner) const {
    return {rotation * inner.rotation, rotation * inner.position + position};
  }
};

}  // namespace adam::core
