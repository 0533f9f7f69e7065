#pragma once
// The hinge module of docs/script.md: two cubes A and B of edge L along the module's
// local x axis (A centred at (-L/2,0,0), B at (+L/2,0,0)), hinged about the local y axis
// through the origin. The hinge angle turns B about +y relative to A. The module frame is
// cube A's frame. Ten free faces P0-P9 (P0-P4 on A, P5-P9 on B, in B's frame).

#include <optional>
#include <string_view>

#include "core/math.h"

namespace adam::robot {

enum class Kind { rigid, elastic, powered };

inline constexpr int kKindCount = 3;
inline constexpr int kFaceCount = 10;
inline constexpr int kOrientCount = 4;
inline constexpr double kMaxAngle = 90.0;  ///< deg, the hinge's range is [-90, 90]

std::string_view kind_name(Kind kind);
std::optional<Kind> kind_from_name(std::string_view name);

enum class Cube { a, b };

/// Face table entry: which cube, outward normal n and reference direction u, both in that
/// cube's frame (cube B's frame is the module frame turned by the hinge angle).
struct FaceInfo {
  Cube cube;
  core::Vec3 normal;
  core::Vec3 up;
};

/// Face p in [0, 10).
const FaceInfo& face_info(int face);

/// A face in the module frame at a given hinge angle: its centre, normal and u.
struct FaceFrame {
  core::Vec3 center;
  core::Vec3 normal;
  core::Vec3 up;
};

/// Rotation of cube B relative to the module frame at hinge angle `angle_deg`.
core::Mat3 hinge_rotation(double angle_deg);

/// Pose of a cube's centre in the module frame.
core::Pose cube_pose(Cube cube, double angle_deg, double edge);

/// Face `face` in the module frame at hinge angle `angle_deg`, for cubes of edge `edge`.
FaceFrame face_frame(int face, double angle_deg, double edge);

/// World pose of a child module attached `parent_face -> child_face orient k` to a
/// parent module at `parent_pose` (both at their initial angles).
core::Pose attach_pose(const core::Pose& parent_pose, double parent_angle, int parent_face,
                       int child_face, int orient, double child_angle, double edge);

}  // namespace adam::robot
