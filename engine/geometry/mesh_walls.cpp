#include "geometry/mesh_walls.hpp"

namespace scree {

FieldErrors validate_mesh(const TriangleMesh& mesh, const std::string& pointer) {
  FieldErrors errors;
  for (std::size_t v = 0; v < mesh.vertices_m.size(); ++v)
    if (!mesh.vertices_m[v].allFinite())
      errors.push_back({pointer + "/vertices_m/" + std::to_string(v), "must be three finite numbers (m)"});
  if (mesh.triangles.empty()) errors.push_back({pointer + "/triangles", "must hold at least one triangle"});
  if (!errors.empty()) return errors;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::string at = pointer + "/triangles/" + std::to_string(t);
    const auto& tri = mesh.triangles[t];
    bool in_range = true;
    for (const std::uint32_t v : tri) in_range = in_range && v < mesh.vertices_m.size();
    if (!in_range) {
      errors.push_back({at, "names a vertex that does not exist (" + std::to_string(mesh.vertices_m.size()) +
                                " vertices, indices from 0)"});
      continue;
    }
    const Wall w = Wall::triangle(mesh.vertices_m[tri[0]], mesh.vertices_m[tri[1]], mesh.vertices_m[tri[2]], 0);
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] || !w.validate(at).empty())
      errors.push_back({at, "is degenerate (two equal vertices or zero area)"});
  }
  return errors;
}

void append_mesh_walls(const TriangleMesh& mesh, std::uint16_t material, std::uint32_t surface_id,
                       const std::string& name, std::vector<Wall>& walls) {
  walls.reserve(walls.size() + mesh.triangles.size());
  for (const auto& tri : mesh.triangles) {
    Wall w = Wall::triangle(mesh.vertices_m[tri[0]], mesh.vertices_m[tri[1]], mesh.vertices_m[tri[2]], material);
    w.surface_id = surface_id;
    w.corner_id = {tri[0], tri[1], tri[2], tri[2]};
    w.name = name;
    walls.push_back(std::move(w));
  }
}

}  // namespace scree
