#pragma once
// A triangle mesh as read from a file: each vertex position once, triangles as vertex indices.
// Read by geometry/mesh_io.hpp (STL, OBJ); welded there, so that neighbouring triangles share
// vertex indices and therefore edges.
#include <array>
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace scree {

struct TriangleMesh {
  // Positions (m), each once after welding.
  std::vector<Vec3> vertices_m;
  // Indices into vertices_m; order a,b,c as in the file (normal = (b-a)x(c-a)).
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

}  // namespace scree
