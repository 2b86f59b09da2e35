#pragma once
// A triangle mesh as walls: one triangular Wall per face, all on one connected surface (the
// surface id and the mesh's vertex indices as corner ids), so that a grain crossing a shared edge
// or corner feels one contact (simulation/wall_contact_features.cpp).
#include <cstdint>
#include <string>
#include <vector>

#include "core/field_error.hpp"
#include "geometry/triangle_mesh.hpp"
#include "geometry/wall.hpp"

namespace scree {

// Problems at `pointer` ("/triangles/k": an index out of range or a degenerate face,
// "/vertices_m/k": not finite); empty when the mesh can become walls.
FieldErrors validate_mesh(const TriangleMesh& mesh, const std::string& pointer);

// Appends the faces of `mesh` to `walls` (validate_mesh first); each face's normal is
// (b - a) x (c - a), its corners ids a, b, c.
void append_mesh_walls(const TriangleMesh& mesh, std::uint16_t material, std::uint32_t surface_id,
                       const std::string& name, std::vector<Wall>& walls);

}  // namespace scree
