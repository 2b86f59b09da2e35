#pragma once
// A rigid, static wall: a planar convex polygon (a triangle or a rectangle), with its own material.
// Contact is with the closest point of the polygon (face, edge or corner), so a sphere sees a
// smooth, two-sided boundary at edges as well. A wall can be removed at a given time (a gate) and
// can move rigidly (translate: a lifted cylinder; Simulation::set_wall_velocity).
#include <array>
#include <cstdint>
#include <limits>
#include <string>

#include "core/field_error.hpp"
#include "core/vec3.hpp"

namespace scree {

// Where on a polygon its closest point to a sphere's centre lies: inside the face, on edge k
// (vertex k to k + 1), or at vertex k.
struct WallFeature {
  enum Kind : std::uint8_t { face, edge, vertex };
  Kind kind = face;
  std::uint8_t index = 0;
};

class Wall {
 public:
  // A triangle a, b, c.
  static Wall triangle(const Vec3& a, const Vec3& b, const Vec3& c, std::uint16_t material);
  // A rectangle (or any planar convex quadrilateral) with corners in order a, b, c, d.
  static Wall quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, std::uint16_t material);
  // A rectangle with a corner, and two perpendicular edge vectors from that corner.
  static Wall rectangle(const Vec3& corner_m, const Vec3& edge_u_m, const Vec3& edge_v_m, std::uint16_t material);

  // Empty when the polygon is valid (planar, convex, non-degenerate).
  FieldErrors validate(const std::string& pointer) const;

  Vec3 closest_point(const Vec3& p) const;
  // The same point, and the feature it lies on.
  Vec3 closest_point(const Vec3& p, WallFeature& feature) const;

  std::size_t vertex_count() const { return vertex_count_; }
  const Vec3& vertex(std::size_t k) const { return vertex_[k]; }
  const Vec3& normal() const { return normal_; }
  std::uint16_t material() const { return material_; }
  const Vec3& aabb_min() const { return aabb_min_; }
  const Vec3& aabb_max() const { return aabb_max_; }
  // Squared distance from p to the bounding box (0 inside): a cheap lower bound of the distance
  // to the polygon.
  double aabb_distance2(const Vec3& p) const {
    return (aabb_min_ - p).cwiseMax(p - aabb_max_).cwiseMax(0.0).squaredNorm();
  }

  // Moves the polygon by d_m. The normal and edge directions are translation invariant and are
  // kept as they are, so a moving wall's orientation never drifts by round-off.
  void translate(const Vec3& d_m) {
    for (std::size_t k = 0; k < vertex_count_; ++k) vertex_[k] += d_m;
    update_aabb();
  }
  // All four vertex slots (a triangle repeats its last), and their restoration from a snapshot of
  // the same wall after translations.
  const std::array<Vec3, 4>& vertex_slots() const { return vertex_; }
  void place_vertex_slots(const std::array<Vec3, 4>& v) {
    vertex_ = v;
    update_aabb();
  }

  // Time (s, simulation clock) at which the wall disappears; +inf: never.
  double removal_time_s = std::numeric_limits<double>::infinity();
  std::string name;

  // Walls of one connected surface (a triangle mesh) share a surface id and number their corners
  // by the surface's vertex ids, so that a grain on an edge or a corner shared by several of them
  // feels one contact, not one per polygon (simulation/wall_contact_features.hpp).
  static constexpr std::uint32_t kNoSurface = 0xffffffffu;
  std::uint32_t surface_id = kNoSurface;
  std::array<std::uint32_t, 4> corner_id{};  // vertex ids of corners 0..vertex_count()-1

 private:
  Wall() = default;
  template <bool WithFeature>
  Vec3 closest(const Vec3& p, WallFeature* feature) const;
  // The first `count` of `slots` are the polygon's vertices (a triangle repeats its last).
  static Wall polygon(const std::array<Vec3, 4>& slots, std::size_t count, std::uint16_t material);
  void finish();
  void update_aabb();

  std::array<Vec3, 4> vertex_{};
  Vec3 aabb_min_ = Vec3::Zero(), aabb_max_ = Vec3::Zero();
  std::size_t vertex_count_ = 0;
  Vec3 normal_ = Vec3::UnitZ();
  std::array<Vec3, 4> edge_inward_{};  // in-plane inward normal of edge k (vertex k -> k+1)
  std::uint16_t material_ = 0;
};

}  // namespace scree
