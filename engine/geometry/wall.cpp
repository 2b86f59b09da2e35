#include "geometry/wall.hpp"

#include <cmath>

namespace scree {

Wall Wall::polygon(const std::array<Vec3, 4>& slots, std::size_t count, std::uint16_t material) {
  Wall w;
  w.vertex_ = slots;
  w.vertex_count_ = count;
  w.material_ = material;
  w.finish();
  return w;
}

Wall Wall::triangle(const Vec3& a, const Vec3& b, const Vec3& c, std::uint16_t material) {
  return polygon({a, b, c, c}, 3, material);
}

Wall Wall::quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, std::uint16_t material) {
  return polygon({a, b, c, d}, 4, material);
}

Wall Wall::rectangle(const Vec3& corner, const Vec3& u, const Vec3& v, std::uint16_t material) {
  return quad(corner, corner + u, corner + u + v, corner + v, material);
}

void Wall::finish() {
  update_aabb();
  Vec3 n = Vec3::Zero();
  // Newell's method: robust normal of a planar polygon.
  for (std::size_t k = 0; k < vertex_count_; ++k) {
    const Vec3& p = vertex_[k];
    const Vec3& q = vertex_[(k + 1) % vertex_count_];
    n += p.cross(q);
  }
  const double len = n.norm();
  normal_ = len > 0.0 ? Vec3(n / len) : Vec3::Zero();
  for (std::size_t k = 0; k < vertex_count_; ++k) {
    const Vec3 edge = vertex_[(k + 1) % vertex_count_] - vertex_[k];
    const Vec3 inward = normal_.cross(edge);
    const double l = inward.norm();
    edge_inward_[k] = l > 0.0 ? Vec3(inward / l) : Vec3::Zero();
  }
}

FieldErrors Wall::validate(const std::string& pointer) const {
  FieldErrors errors;
  for (std::size_t k = 0; k < vertex_count_; ++k) {
    if (!vertex_[k].allFinite()) {
      errors.push_back({pointer + "/vertices", "must be finite"});
      return errors;
    }
  }
  if (normal_.squaredNorm() == 0.0) {
    errors.push_back({pointer, "polygon is degenerate (zero area)"});
    return errors;
  }
  double size = 0.0;
  for (std::size_t k = 0; k < vertex_count_; ++k) size = std::max(size, (vertex_[k] - vertex_[0]).norm());
  for (std::size_t k = 0; k < vertex_count_; ++k) {
    if (std::abs((vertex_[k] - vertex_[0]).dot(normal_)) > 1e-9 * size) {
      errors.push_back({pointer, "vertices are not coplanar"});
      return errors;
    }
    // Convexity: every vertex on the inner side of every edge.
    for (std::size_t m = 0; m < vertex_count_; ++m) {
      if ((vertex_[m] - vertex_[k]).dot(edge_inward_[k]) < -1e-9 * size) {
        errors.push_back({pointer, "polygon is not convex or its vertices are out of order"});
        return errors;
      }
    }
  }
  return errors;
}

namespace {
// The point of segment ab closest to p, and its parameter t in [0, 1] (0: a, 1: b).
Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b, double& t) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return a + t * ab;
}
}  // namespace

Vec3 Wall::closest_point(const Vec3& p) const { return closest<false>(p, nullptr); }

Vec3 Wall::closest_point(const Vec3& p, WallFeature& feature) const { return closest<true>(p, &feature); }

template <bool WithFeature>
Vec3 Wall::closest(const Vec3& p, WallFeature* feature) const {
  const Vec3 projected = p - (p - vertex_[0]).dot(normal_) * normal_;
  bool inside = true;
  for (std::size_t k = 0; k < vertex_count_; ++k) {
    if ((projected - vertex_[k]).dot(edge_inward_[k]) < 0.0) {
      inside = false;
      break;
    }
  }
  if constexpr (WithFeature) *feature = WallFeature{};
  if (inside && !WithFeature) return projected;
  if (inside) {
    // A projection on the boundary (within round-off of the polygon's size) lies on that edge, or
    // on the corner of two edges: it is the same point as the neighbouring polygon's.
    int on_edges = 0;
    std::size_t first_edge = 0, last_edge = 0;
    for (std::size_t k = 0; k < vertex_count_; ++k) {
      const double tolerance_m = 1e-9 * (vertex_[(k + 1) % vertex_count_] - vertex_[k]).norm();
      if ((projected - vertex_[k]).dot(edge_inward_[k]) > tolerance_m) continue;
      if (on_edges++ == 0) first_edge = k;
      last_edge = k;
    }
    if (on_edges == 1) *feature = {WallFeature::edge, static_cast<std::uint8_t>(first_edge)};
    // Edges k and k + 1 meet at corner k + 1; edges 0 and n - 1 at corner 0.
    if (on_edges >= 2)
      *feature = {WallFeature::vertex,
                  static_cast<std::uint8_t>(first_edge == 0 && last_edge == vertex_count_ - 1 ? 0 : last_edge)};
    return projected;
  }
  Vec3 best = vertex_[0];
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < vertex_count_; ++k) {
    double t = 0.0;
    const Vec3 c = closest_on_segment(p, vertex_[k], vertex_[(k + 1) % vertex_count_], t);
    const double d2 = (p - c).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = c;
      if constexpr (WithFeature) {
        const auto index = static_cast<std::uint8_t>(t >= 1.0 ? (k + 1) % vertex_count_ : k);
        *feature = {t > 0.0 && t < 1.0 ? WallFeature::edge : WallFeature::vertex, index};
      }
    }
  }
  return best;
}

void Wall::update_aabb() {
  aabb_min_ = aabb_max_ = vertex_[0];
  for (std::size_t k = 1; k < vertex_count_; ++k) {
    aabb_min_ = aabb_min_.cwiseMin(vertex_[k]);
    aabb_max_ = aabb_max_.cwiseMax(vertex_[k]);
  }
}

}  // namespace scree
