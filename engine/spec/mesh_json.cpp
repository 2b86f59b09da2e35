// The "flume.meshes" list: triangle-mesh walls with their vertices and faces inline, a role and
// optional contact parameters (docs/job-spec.md, "flume.meshes").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <unordered_map>

#include "spec/job_spec_sections.hpp"
#include "spec/json_fields.hpp"

namespace scree::spec_json {
namespace {

constexpr std::size_t kMaxMeshes = 64;
// Fixed spheres a mesh's rough base may hold (the paper flume's base has 28 000).
constexpr std::size_t kMaxMeshBaseSpheres = 2'000'000;

constexpr std::size_t kMaxTriangles = 2'000'000;  // a 10^6-face terrain, twice over

// |(b - a) x (c - a)| below round-off of the longest edge squared.
bool zero_area(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double w[3] = {c[0] - b[0], c[1] - b[1], c[2] - b[2]};
  const double longest2 = std::max({u[0] * u[0] + u[1] * u[1] + u[2] * u[2], v[0] * v[0] + v[1] * v[1] + v[2] * v[2],
                                    w[0] * w[0] + w[1] * w[1] + w[2] * w[2]});
  return std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) <= 1e-12 * longest2;
}

void parse_vertices(const nlohmann::json& list, const std::string& pointer, MeshSpec& mesh, FieldErrors& errors) {
  for (std::size_t v = 0; v < list.size() && errors.size() <= 20; ++v) {
    const nlohmann::json& p = list[v];
    const std::string at = child_pointer(pointer, v);
    if (!p.is_array() || p.size() != 3) {
      errors.push_back({at, "must be [x, y, z]: three finite numbers (m)"});
      continue;
    }
    std::array<double, 3> xyz{};
    bool ok = true;
    for (std::size_t d = 0; d < 3; ++d) {
      if (p[d].is_number() && std::isfinite(p[d].get<double>())) {
        xyz[d] = p[d].get<double>();
      } else {
        errors.push_back({child_pointer(at, d), "must be a finite number (m)"});
        ok = false;
      }
    }
    if (ok) mesh.vertices_m.push_back(xyz);
  }
}

void parse_triangles(const nlohmann::json& list, const std::string& pointer, std::size_t vertex_count, MeshSpec& mesh,
                     FieldErrors& errors) {
  if (list.empty() || list.size() > kMaxTriangles) {
    errors.push_back({pointer, "must hold 1 to " + std::to_string(kMaxTriangles) + " triangles"});
    return;
  }
  const std::string range = "a vertex index from 0 to " + std::to_string(vertex_count - 1);
  for (std::size_t t = 0; t < list.size() && errors.size() <= 20; ++t) {
    const nlohmann::json& f = list[t];
    const std::string at = child_pointer(pointer, t);
    if (!f.is_array() || f.size() != 3) {
      errors.push_back({at, "must be [a, b, c]: three different vertex indices"});
      continue;
    }
    std::array<std::uint32_t, 3> abc{};
    bool ok = true;
    for (std::size_t k = 0; k < 3; ++k) {
      if (f[k].is_number_integer() && f[k].get<std::int64_t>() >= 0 &&
          static_cast<std::uint64_t>(f[k].get<std::int64_t>()) < vertex_count) {
        abc[k] = static_cast<std::uint32_t>(f[k].get<std::int64_t>());
      } else {
        errors.push_back({child_pointer(at, k), "must be " + range});
        ok = false;
      }
    }
    if (!ok) continue;
    if (abc[0] == abc[1] || abc[1] == abc[2] || abc[0] == abc[2]) {
      errors.push_back({at, "must be three different vertex indices"});
    } else if (zero_area(mesh.vertices_m[abc[0]], mesh.vertices_m[abc[1]], mesh.vertices_m[abc[2]])) {
      errors.push_back({at, "is degenerate: its three vertices lie on one line"});
    } else {
      mesh.triangles.push_back(abc);
    }
  }
}

// Each edge of a surface mesh belongs to at most two triangles (a 2-manifold with boundary): a third
// one on an edge is a non-manifold mesh (a fin, two bodies glued along a line), whose contact the
// one-contact-per-surface rule (simulation/wall_contact_features.hpp) cannot resolve.
void check_manifold(const MeshSpec& mesh, const std::string& pointer, FieldErrors& errors) {
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> edges;  // -> (count, first triangle)
  edges.reserve(3 * mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& f = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = std::min(f[k], f[(k + 1) % 3]), b = std::max(f[k], f[(k + 1) % 3]);
      auto& [count, first] =
          edges.try_emplace((std::uint64_t{a} << 32) | b, 0u, static_cast<std::uint32_t>(t)).first->second;
      if (++count == 3) {
        errors.push_back({child_pointer(pointer, t),
                          "shares the edge from vertex " + std::to_string(a) + " to " + std::to_string(b) +
                              " with two other triangles (the first: triangle " + std::to_string(first) +
                              "): the mesh is not manifold there (each edge in at most two triangles)"});
        return;
      }
    }
  }
}

void parse_mesh_contact(const nlohmann::json* value, const std::string& pointer, MeshContactSpec& contact,
                        FieldErrors& errors) {
  ObjectReader r(value, pointer, errors);
  if (!r.usable() || value == nullptr) return;
  const Bounds restitution{Bounds::Edge::exclusive, 0.0, Bounds::Edge::inclusive, 1.0};  // (0, 1]
  auto read = [&](const char* key, std::optional<double>& out, Bounds bounds) {
    if (!r.has(key)) return;
    double v = 0.0;
    if (r.number(key, v, bounds)) out = v;
  };
  read("friction", contact.friction, Bounds::non_negative());
  read("rolling_friction", contact.rolling_friction, Bounds::non_negative());
  read("restitution", contact.restitution, restitution);
  read("cohesion_energy_density_j_m3", contact.cohesion_energy_density_j_m3, Bounds::non_negative());
  r.finish();
}

// velocity_m_s, motion_start_s, motion_end_s (> motion_start_s), removal_time_s.
void parse_mesh_schedule(ObjectReader& r, MeshSpec& mesh) {
  r.finite_triple("velocity_m_s", mesh.velocity_m_s, "m/s");
  r.number("motion_start_s", mesh.motion_start_s, Bounds::non_negative());
  if (r.has("motion_end_s")) {
    double end_s = 0.0;
    if (r.number("motion_end_s", end_s, Bounds::non_negative())) {
      if (end_s <= mesh.motion_start_s)
        r.error("motion_start_s", "must be earlier than motion_end_s (" + format_number(end_s) + " s)");
      else
        mesh.motion_end_s = end_s;
    }
  }
  if (r.has("removal_time_s")) {
    double removal_s = 0.0;
    if (r.number("removal_time_s", removal_s, Bounds::non_negative())) mesh.removal_time_s = removal_s;
  }
}

// base: {diameter_m}, on a mesh that neither moves nor is removed (the base spheres are fixed), at
// most kMaxMeshBaseSpheres of them.
void parse_mesh_base(const nlohmann::json* value, const std::string& pointer, MeshSpec& mesh, FieldErrors& errors) {
  if (value == nullptr) return;
  ObjectReader r(value, pointer, errors);
  if (!r.usable()) return;
  double d = 0.0;
  if (r.number("diameter_m", d, Bounds::positive(), Need::required)) {
    if (mesh.velocity_m_s != std::array<double, 3>{0.0, 0.0, 0.0} || mesh.removal_time_s) {
      r.error("diameter_m", "a rough base needs a static mesh: its spheres are fixed (this mesh moves or is removed)");
    } else if (!mesh.vertices_m.empty() && !mesh.triangles.empty()) {
      const double area_m2 = mesh_area_m2(mesh);
      const double spheres = 2.0 * area_m2 / (std::sqrt(3.0) * d * d);
      if (spheres > static_cast<double>(kMaxMeshBaseSpheres))
        r.error("diameter_m", "would lay about " + format_number(spheres) + " spheres on this mesh's " +
                                  format_number(area_m2) + " m²; at most " + std::to_string(kMaxMeshBaseSpheres));
      else
        mesh.base_diameter_m = d;
    } else {
      mesh.base_diameter_m = d;
    }
  }
  r.finish();
}

MeshSpec parse_mesh(const nlohmann::json& value, const std::string& pointer, std::size_t index, FieldErrors& errors) {
  ObjectReader r(&value, pointer, errors);
  MeshSpec mesh;
  mesh.name = "mesh " + std::to_string(index);
  if (!r.usable()) return mesh;
  if (r.string("name", mesh.name) && mesh.name.empty()) r.error("name", "must be a non-empty string");
  r.choice("role", mesh.role, {"terrain", "obstacle", "barrier", "plate"});
  if (r.has("file"))
    r.error("file",
            "a mesh file is read into vertices_m and triangles before the spec is parsed: scree-sim does this "
            "for a spec file (a relative path from the spec's folder); a spec sent to the server must carry the mesh "
            "inline");
  r.child("file");
  const nlohmann::json* vertices = r.array("vertices_m", Need::required);
  const nlohmann::json* triangles = r.array("triangles", Need::required);
  if (vertices) parse_vertices(*vertices, r.pointer_to("vertices_m"), mesh, errors);
  if (vertices && triangles && mesh.vertices_m.size() == vertices->size()) {
    const std::size_t before = errors.size();
    parse_triangles(*triangles, r.pointer_to("triangles"), mesh.vertices_m.size(), mesh, errors);
    if (errors.size() == before) check_manifold(mesh, r.pointer_to("triangles"), errors);
  }
  parse_mesh_contact(r.child("contact"), r.pointer_to("contact"), mesh.contact, errors);
  parse_mesh_schedule(r, mesh);
  parse_mesh_base(r.child("base"), r.pointer_to("base"), mesh, errors);
  r.finish();
  return mesh;
}

}  // namespace

void parse_meshes(const nlohmann::json* list, const std::string& pointer, std::vector<MeshSpec>& meshes,
                  FieldErrors& errors) {
  meshes.clear();
  if (list == nullptr) return;
  if (list->size() > kMaxMeshes) {
    errors.push_back({pointer, "must hold at most " + std::to_string(kMaxMeshes) + " meshes"});
    return;
  }
  std::set<std::string> names;
  for (std::size_t k = 0; k < list->size(); ++k) {
    const std::string at = child_pointer(pointer, k);
    MeshSpec mesh = parse_mesh((*list)[k], at, k, errors);
    if (!names.insert(mesh.name).second) errors.push_back({at + "/name", "'" + mesh.name + "' names an earlier mesh"});
    meshes.push_back(std::move(mesh));
  }
}

void check_mesh_extents(const FlumeSpec& flume, FieldErrors& errors) {
  double flume_m = flume.tank.length_m;
  for (const SegmentSpec& seg : flume.segments) flume_m += seg.length_m;
  if (!(flume_m > 0.0) || !std::isfinite(flume_m)) return;
  const double reach_m = flume_m + 1.0;  // the flume lies within this of the origin
  for (std::size_t k = 0; k < flume.meshes.size(); ++k) {
    const MeshSpec& m = flume.meshes[k];
    if (m.vertices_m.empty()) continue;
    std::array<double, 3> lo = m.vertices_m[0], hi = m.vertices_m[0];
    for (const auto& v : m.vertices_m)
      for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], v[d]), hi[d] = std::max(hi[d], v[d]);
    double gap2 = 0.0, diag2 = 0.0, gap_mm2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double g = std::max({lo[d] - reach_m, -reach_m - hi[d], 0.0});
      const double g_mm = std::max({1e-3 * lo[d] - reach_m, -reach_m - 1e-3 * hi[d], 0.0});
      gap2 += g * g;
      gap_mm2 += g_mm * g_mm;
      diag2 += (hi[d] - lo[d]) * (hi[d] - lo[d]);
    }
    const double gap_m = std::sqrt(gap2), diag_m = std::sqrt(diag2);
    const bool far = gap_m > 10.0 * reach_m + 100.0, huge = diag_m > 1000.0 * reach_m;
    if (!far && !huge) continue;
    const std::string at = "/flume/meshes/" + std::to_string(k) + "/vertices_m";
    char text[240];
    if (gap_mm2 == 0.0 && diag_m * 1e-3 <= 2.0 * reach_m)
      std::snprintf(text, sizeof text,
                    "the mesh is %.4g m across and lies %.4g m from the flume (%.4g m of bed), but read in "
                    "millimetres it would lie by the flume: are its units millimetres (\"scale\": 0.001)?",
                    diag_m, gap_m, flume_m);
    else if (far)
      std::snprintf(text, sizeof text,
                    "the mesh lies %.4g m from the flume (its box from (%.6g, %.6g, %.6g)): map coordinates without "
                    "\"offset_m\"?",
                    gap_m, lo[0], lo[1], lo[2]);
    else
      std::snprintf(text, sizeof text,
                    "the mesh is %.4g m across, over 1000 times the flume (%.4g m of bed): wrong units?", diag_m,
                    flume_m);
    errors.push_back({at, text});
  }
}

nlohmann::json meshes_json(const std::vector<MeshSpec>& meshes) {
  nlohmann::json out = nlohmann::json::array();
  for (const MeshSpec& m : meshes) {
    nlohmann::json contact = nlohmann::json::object();
    if (m.contact.friction) contact["friction"] = *m.contact.friction;
    if (m.contact.rolling_friction) contact["rolling_friction"] = *m.contact.rolling_friction;
    if (m.contact.restitution) contact["restitution"] = *m.contact.restitution;
    if (m.contact.cohesion_energy_density_j_m3)
      contact["cohesion_energy_density_j_m3"] = *m.contact.cohesion_energy_density_j_m3;
    nlohmann::json mesh = {{"name", m.name},
                           {"role", m.role},
                           {"vertices_m", m.vertices_m},
                           {"triangles", m.triangles},
                           {"contact", std::move(contact)},
                           {"velocity_m_s", m.velocity_m_s},
                           {"motion_start_s", m.motion_start_s}};
    if (m.motion_end_s) mesh["motion_end_s"] = *m.motion_end_s;
    if (m.removal_time_s) mesh["removal_time_s"] = *m.removal_time_s;
    if (m.base_diameter_m) mesh["base"] = {{"diameter_m", *m.base_diameter_m}};
    out.push_back(std::move(mesh));
  }
  return out;
}

}  // namespace scree::spec_json

namespace scree {

double mesh_area_m2(const MeshSpec& mesh) {
  double area_m2 = 0.0;
  for (const auto& t : mesh.triangles) {
    const auto &a = mesh.vertices_m[t[0]], &b = mesh.vertices_m[t[1]], &c = mesh.vertices_m[t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2], z = u[0] * v[1] - u[1] * v[0];
    area_m2 += 0.5 * std::sqrt(x * x + y * y + z * z);
  }
  return area_m2;
}

}  // namespace scree
