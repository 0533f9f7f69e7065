#include "robot/module.h"

#include <array>

namespace adam::robot {

using core::Mat3;
using core::Pose;
using core::Vec3;

std::string_view kind_name(Kind kind) {
  switch (kind) {
    case Kind::rigid: return "rigid";
    case Kind::elastic: return "elastic";
    case Kind::powered: return "powered";
  }
  return "rigid";
}

std::optional<Kind> kind_from_name(std::string_view name) {
  if (name == "rigid") return Kind::rigid;
  if (name == "elastic") return Kind::elastic;
  if (name == "powered") return Kind::powered;
  return std::nullopt;
}

const FaceInfo& face_info(int face) {
  static const std::array<FaceInfo, kFaceCount> kFaces = {{
      {Cube::a, {-1, 0, 0}, {0, 0, 1}},  // P0
      {Cube::a, {0, 1, 0}, {0, 0, 1}},   // P1
      {Cube::a, {0, -1, 0}, {0, 0, 1}},  // P2
      {Cube::a, {0, 0, 1}, {1, 0, 0}},   // P3
      {Cube::a, {0, 0, -1}, {1, 0, 0}},  // P4
      {Cube::b, {1, 0, 0}, {0, 0, 1}},   // P5
      {Cube::b, {0, 1, 0}, {0, 0, 1}},   // P6
      {Cube::b, {0, -1, 0}, {0, 0, 1}},  // P7
      {Cube::b, {0, 0, 1}, {1, 0, 0}},   // P8
      {Cube::b, {0, 0, -1}, {1, 0, 0}},  // P9
  }};
  return kFaces.at(static_cast<std::size_t>(face));
}

Mat3 hinge_rotation(double angle_deg) { return core::rotation_about(Vec3::UnitY(), angle_deg); }

Pose cube_pose(Cube cube, double angle_deg, double edge) {
  if (cube == Cube::a) return {Mat3::Identity(), Vec3(-edge / 2, 0, 0)};
  const Mat3 r = hinge_rotation(angle_deg);
  return {r, r * Vec3(edge / 2, 0, 0)};
}

FaceFrame face_frame(int face, double angle_deg, double edge) {
  const FaceInfo& info = face_info(face);
  const Pose cube = cube_pose(info.cube, angle_deg, edge);
  return {cube.apply(info.normal * (edge / 2)), cube.apply_direction(info.normal),
          cube.apply_direction(info.up)};
}

Pose attach_pose(const Pose& parent_pose, double parent_angle, int parent_face,
                 int child_face, int orient, double child_angle, double edge) {
  // the parent's face in the world
  const FaceFrame pf = face_frame(parent_face, parent_angle, edge);
  const Vec3 p_center = parent_pose.apply(pf.center);
  const Vec3 p_normal = parent_pose.apply_direction(pf.normal);
  const Vec3 p_up = parent_pose.apply_direction(pf.up);

  // where the child's face must end up: opposite normal, u turned k quarter turns
  const Vec3 want_normal = -p_normal;
  const Vec3 want_up = core::rotation_about(p_normal, 90.0 * orient) * p_up;

  // the child's face in its own module frame
  const FaceFrame cf = face_frame(child_face, child_angle, edge);

  // rotation taking the child's face frame (n, u, n x u) onto the wanted one
  Mat3 local, world;
  local << cf.normal, cf.up, cf.normal.cross(cf.up);
  world << want_normal, want_up, want_normal.cross(want_up);
  const Mat3 rotation = world * local.transpose();
  return {rotation, p_center - rotation * cf.center};
}

}  // namespace adam::robot
