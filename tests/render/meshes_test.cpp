// The instanced shapes are closed and wound counter-clockwise seen from outside, which
// back-face culling relies on.

#include <gtest/gtest.h>

#include "core/math.h"
#include "render/detail/meshes.h"

namespace adam::render::detail {
namespace {

core::Vec3 position(const Mesh& m, std::size_t v) { return {m.vertices[6 * v], m.vertices[6 * v + 1], m.vertices[6 * v + 2]}; }
core::Vec3 normal(const Mesh& m, std::size_t v) { return {m.vertices[6 * v + 3], m.vertices[6 * v + 4], m.vertices[6 * v + 5]}; }

void expect_outward(const Mesh& m) {
  ASSERT_EQ(m.indices.size() % 3, 0u);
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const core::Vec3 a = position(m, m.indices[t]);
    const core::Vec3 b = position(m, m.indices[t + 1]);
    const core::Vec3 c = position(m, m.indices[t + 2]);
    const core::Vec3 face = (b - a).cross(c - a);
    ASSERT_GT(face.norm(), 1e-9) << "degenerate triangle " << t / 3;
    // counter-clockwise from outside: the winding normal points away from the centre
    EXPECT_GT(face.dot(a + b + c), 0.0) << "triangle " << t / 3;
    EXPECT_GT(face.dot(normal(m, m.indices[t])), 0.0) << "triangle " << t / 3;
  }
}

TEST(Meshes, UnitCube) {
  const Mesh m = unit_cube();
  EXPECT_EQ(m.vertices.size(), 24u * 6);
  EXPECT_EQ(m.indices.size(), 36u);
  for (std::size_t v = 0; v < 24; ++v) {
    EXPECT_NEAR(position(m, v).cwiseAbs().maxCoeff(), 0.5, 1e-7);
    EXPECT_NEAR(position(m, v).dot(normal(m, v)), 0.5, 1e-7) << "the normal is the face's";
  }
  expect_outward(m);
}

TEST(Meshes, UnitCylinder) {
  const Mesh m = unit_cylinder(12);
  for (std::size_t v = 0; v < m.vertices.size() / 6; ++v) {
    const core::Vec3 p = position(m, v);
    EXPECT_LE(std::hypot(p.x(), p.z()), 0.5 + 1e-6);
    EXPECT_LE(std::abs(p.y()), 0.5 + 1e-6);
  }
  expect_outward(m);
}

}  // namespace
}  // namespace adam::render::detail
