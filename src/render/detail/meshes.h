#pragma once
// Triangle meshes of the shapes the renderer instances, in their own unit frame.

#include <cstdint>
#include <vector>

namespace adam::render::detail {

struct Mesh {
  std::vector<float> vertices;         ///< (nvertex x 6) position xyz, outward normal xyz
  std::vector<std::uint16_t> indices;  ///< (ntriangle x 3) counter-clockwise seen from outside
};

/// The cube [-0.5, 0.5]^3, four vertices per face so that each face has its own normal.
Mesh unit_cube();

/// A closed cylinder of radius 0.5 along y, from y = -0.5 to 0.5, with `segments` sides.
Mesh unit_cylinder(int segments);

}  // namespace adam::render::detail
