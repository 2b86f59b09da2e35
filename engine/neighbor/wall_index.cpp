#include "neighbor/wall_index.hpp"

#include <algorithm>
#include <cmath>

namespace scree {

namespace {

double polygon_area_m2(const Wall& w) {
  Vec3 twice = Vec3::Zero();
  for (std::size_t k = 1; k + 1 < w.vertex_count(); ++k)
    twice += (w.vertex(k) - w.vertex(0)).cross(w.vertex(k + 1) - w.vertex(0));
  return 0.5 * twice.norm();
}

// At most about 2^20 cell entries for thin surfaces: cells no smaller than the reach (a particle
// then needs only its own cell) nor than the walls' total area spread over 2^18 cells.
double choose_cell_size_m(const std::vector<Wall>& walls, double reach_m) {
  double area_m2 = 0.0;
  for (const Wall& w : walls) area_m2 += polygon_area_m2(w);
  return std::max({2.0 * reach_m, std::sqrt(area_m2 / 262144.0), 1e-6});
}

}  // namespace

std::int64_t WallIndex::cell_coord(double v) const { return static_cast<std::int64_t>(std::floor(v / cell_size_m_)); }

std::uint64_t WallIndex::key(std::int64_t x, std::int64_t y, std::int64_t z) {
  constexpr std::int64_t offset = 1 << 20;  // 21 bits per axis: +-1e6 cells
  return (static_cast<std::uint64_t>(x + offset) << 42) | (static_cast<std::uint64_t>(y + offset) << 21) |
         static_cast<std::uint64_t>(z + offset);
}

void WallIndex::build(const std::vector<Wall>& walls, double reach_m) {
  cell_size_m_ = choose_cell_size_m(walls, reach_m);
  const double h = cell_size_m_;
  // A cell holds a wall when the wall comes within reach of one of its points: its centre is then
  // within reach + half the cell's diagonal.
  const double near_m = reach_m + 0.5 * std::sqrt(3.0) * h;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> entries;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Vec3 lo = walls[w].aabb_min().array() - reach_m, hi = walls[w].aabb_max().array() + reach_m;
    for (std::int64_t z = cell_coord(lo.z()); z <= cell_coord(hi.z()); ++z)
      for (std::int64_t y = cell_coord(lo.y()); y <= cell_coord(hi.y()); ++y)
        for (std::int64_t x = cell_coord(lo.x()); x <= cell_coord(hi.x()); ++x) {
          const Vec3 centre((static_cast<double>(x) + 0.5) * h, (static_cast<double>(y) + 0.5) * h,
                            (static_cast<double>(z) + 0.5) * h);
          if ((centre - walls[w].closest_point(centre)).squaredNorm() <= near_m * near_m)
            entries.emplace_back(key(x, y, z), static_cast<std::uint32_t>(w));
        }
  }
  // By cell, then by wall: entries were made wall by wall, so a stable sort by cell keeps each
  // cell's walls in increasing order.
  std::stable_sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  sorted_.resize(entries.size());
  cells_.clear();
  for (std::size_t q = 0; q < entries.size(); ++q) {
    sorted_[q] = entries[q].second;
    auto [it, inserted] = cells_.try_emplace(entries[q].first, static_cast<std::uint32_t>(q), 0u);
    it->second.second = static_cast<std::uint32_t>(q + 1);
  }
}

std::span<const std::uint32_t> WallIndex::candidates(const Vec3& p) const {
  if (!p.allFinite()) return {};
  const auto it = cells_.find(key(cell_coord(p.x()), cell_coord(p.y()), cell_coord(p.z())));
  if (it == cells_.end()) return {};
  return {sorted_.data() + it->second.first, it->second.second - it->second.first};
}

}  // namespace scree
