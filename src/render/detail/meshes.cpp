#include "render/detail/meshes.h"

#include <cmath>

#include "core/math.h"

namespace adam::render::detail {

namespace {
void add_vertex(Mesh& mesh, const core::Vec3& p, const core::Vec3& n) {
  for (int i = 0; i < 3; ++i) mesh.vertices.push_back(static_cast<float>(p[i]));
  for (int i = 0; i < 3; ++i) mesh.vertices.push_back(static_cast<float>(n[i]));
}

std::uint16_t vertex_count(const Mesh& mesh) { return static_cast<std::uint16_t>(mesh.vertices.size() / 6); }

void add_triangle(Mesh& mesh, std::uint16_t a, std::uint16_t b, std::uint16_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}
}  // namespace

Mesh unit_cube() {
  Mesh mesh;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {-1.0, 1.0}) {
      core::Vec3 n = core::Vec3::Zero();
      n[axis] = sign;
      // two tangents with u x v = n, so the corners below run counter-clockwise
      core::Vec3 u = core::Vec3::Zero();
      u[(axis + 1) % 3] = 1.0;
      const core::Vec3 v = n.cross(u);
      const auto first = vertex_count(mesh);
      for (const auto& [a, b] : {std::pair{-1, -1}, std::pair{1, -1}, std::pair{1, 1}, std::pair{-1, 1}})
        add_vertex(mesh, 0.5 * (n + a * u + b * v), n);
      add_triangle(mesh, first, static_cast<std::uint16_t>(first + 1), static_cast<std::uint16_t>(first + 2));
      add_triangle(mesh, first, static_cast<std::uint16_t>(first + 2), static_cast<std::uint16_t>(first + 3));
    }
  }
  return mesh;
}

Mesh unit_cylinder(int segments) {
  Mesh mesh;
  const auto corner = [&](int i) {
    const double a = 2.0 * core::kPi * i / segments;
    return core::Vec3(0.5 * std::cos(a), 0.0, -0.5 * std::sin(a));
  };
  // the side: a quad per segment, normals pointing away from the axis
  for (int i = 0; i < segments; ++i) {
    const core::Vec3 p = corner(i);
    const core::Vec3 q = corner(i + 1);
    const auto first = vertex_count(mesh);
    add_vertex(mesh, p + core::Vec3(0, -0.5, 0), p * 2.0);
    add_vertex(mesh, q + core::Vec3(0, -0.5, 0), q * 2.0);
    add_vertex(mesh, q + core::Vec3(0, 0.5, 0), q * 2.0);
    add_vertex(mesh, p + core::Vec3(0, 0.5, 0), p * 2.0);
    add_triangle(mesh, first, static_cast<std::uint16_t>(first + 1), static_cast<std::uint16_t>(first + 2));
    add_triangle(mesh, first, static_cast<std::uint16_t>(first + 2), static_cast<std::uint16_t>(first + 3));
  }
  // the caps: fans around their centres
  for (const double side : {-0.5, 0.5}) {
    const core::Vec3 n(0.0, side * 2.0, 0.0);
    const auto center = vertex_count(mesh);
    add_vertex(mesh, core::Vec3(0.0, side, 0.0), n);
    for (int i = 0; i <= segments; ++i) add_vertex(mesh, corner(i) + core::Vec3(0.0, side, 0.0), n);
    for (int i = 0; i < segments; ++i) {
      const auto a = static_cast<std::uint16_t>(center + 1 + i);
      const auto b = static_cast<std::uint16_t>(center + 2 + i);
      if (side > 0)
        add_triangle(mesh, center, a, b);
      else
        add_triangle(mesh, center, b, a);
    }
  }
  return mesh;
}

}  // namespace adam::render::detail
