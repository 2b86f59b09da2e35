#include "neighbor/fixed_particle_index.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace scree {

void FixedParticleIndex::build(std::span<const Vec3> points, std::span<const double> radii, double max_moving_radius_m,
                               double skin_m) {
  max_radius_m_ = 0.0;
  for (double r : radii) max_radius_m_ = std::max(max_radius_m_, r);
  cell_size_m_ = std::max(max_moving_radius_m + max_radius_m_ + skin_m, 1e-6);
  const std::size_t n = points.size();
  std::vector<std::uint64_t> keys(n);
  for (std::size_t k = 0; k < n; ++k)
    keys[k] = key(cell_coord(points[k].x()), cell_coord(points[k].y()), cell_coord(points[k].z()));
  sorted_.resize(n);
  std::iota(sorted_.begin(), sorted_.end(), 0u);
  std::stable_sort(sorted_.begin(), sorted_.end(), [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
  cells_.clear();
  cells_.reserve(n);
  for (std::size_t q = 0; q < n;) {
    std::size_t end = q + 1;
    while (end < n && keys[sorted_[end]] == keys[sorted_[q]]) ++end;
    cells_.emplace(keys[sorted_[q]], std::make_pair(static_cast<std::uint32_t>(q), static_cast<std::uint32_t>(end)));
    q = end;
  }
}

}  // namespace scree
