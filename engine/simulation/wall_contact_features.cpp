// One contact per touching region of a connected surface (a triangle mesh). Each polygon of a
// surface gives its own closest point, so a sphere over an edge shared by two triangles, or a
// corner shared by six, would feel the same contact two or six times, and a sphere resting on one
// face near an edge would also feel the neighbour's edge. The rule (in the spirit of Kremmer &
// Favier 2001 and Hu et al. 2013 for DEM meshes: a feature contact counts only when no
// neighbouring face or feature is the closer one): on one surface a contact on an edge or a
// corner does not count when the sphere touches a polygon that shares a corner with it at a
// smaller distance, or at the same distance (within round-off) on a face, on an edge where it is
// a corner, or on the same kind of feature through a polygon of lower index. Faces always count, so the two faces of a
// concave crease both push. The decisions use the touching flags as found, before any is cleared, so they do not depend
// on the order.
#include <algorithm>
#include <cmath>

#include "simulation/simulation.hpp"

namespace scree {

namespace {

bool share_a_corner(const Wall& a, const Wall& b) {
  for (std::size_t i = 0; i < a.vertex_count(); ++i)
    for (std::size_t j = 0; j < b.vertex_count(); ++j)
      if (a.corner_id[i] == b.corner_id[j]) return true;
  return false;
}

}  // namespace

void Simulation::resolve_surface_contacts(std::uint32_t first, std::uint32_t end) {
  // Bit 1 of wall_counts_: touching as found (kept); bit 0: counts (cleared for a repeat).
  for (std::uint32_t k = first; k < end; ++k) wall_counts_[k] = static_cast<std::uint8_t>(wall_counts_[k] ? 3 : 0);
  const auto x = particles_.position_m();
  auto distance_m = [&](std::uint32_t k) { return (x[wall_contact_particle_[k]] - wall_closest_m_[k]).norm(); };
  for (std::uint32_t k = first; k < end; ++k) {
    const Wall& wall = walls_[wall_contact_wall_[k]];
    if (!wall_counts_[k] || wall.surface_id == Wall::kNoSurface || wall_feature_[k].kind == WallFeature::face) continue;
    const double d = distance_m(k);
    // The same point found through two polygons differs by round-off only (~1e-16 d).
    const double tie_m = 1e-13 * particles_.radius_m()[wall_contact_particle_[k]];
    for (std::uint32_t q = first; q < end; ++q) {
      const Wall& other = walls_[wall_contact_wall_[q]];
      if (q == k || !(wall_counts_[q] & 2) || other.surface_id != wall.surface_id || !share_a_corner(wall, other))
        continue;
      const double dq = distance_m(q);
      const bool tie = std::abs(dq - d) <= tie_m;
      // In a tie the face wins, then the edge, then the polygon of lower index.
      const bool preferred =
          wall_feature_[q].kind < wall_feature_[k].kind || (wall_feature_[q].kind == wall_feature_[k].kind && q < k);
      if ((dq < d && !tie) || (tie && preferred)) {
        wall_counts_[k] &= 2;
        break;
      }
    }
  }
  // A contact that starts counting continues the history of one on the same surface that counted
  // at the last evaluation and no longer does: the same touching region, now on the next polygon.
  // The tangential spring is projected onto the new tangent plane by the force law itself.
  for (std::uint32_t k = first; k < end; ++k) {
    const std::uint32_t surface = walls_[wall_contact_wall_[k]].surface_id;
    if (!(wall_counts_[k] & 1) || wall_touching_[k] || surface == Wall::kNoSurface) continue;
    for (std::uint32_t q = first; q < end; ++q) {
      if (!wall_touching_[q] || (wall_counts_[q] & 1) || walls_[wall_contact_wall_[q]].surface_id != surface) continue;
      wall_history_[k] = wall_history_[q];
      wall_history_[q] = ContactHistory{};
      wall_touching_[q] = 0;
      break;
    }
  }
  for (std::uint32_t k = first; k < end; ++k) wall_counts_[k] &= 1;
}

}  // namespace scree
