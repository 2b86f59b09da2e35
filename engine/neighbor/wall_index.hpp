#pragma once
// Spatial index of the walls, for scenes with many of them (a triangle-mesh terrain of 10^5-10^6
// faces): a sparse hash of cubic cells, each listing, in increasing order, the walls that come
// within `reach` of some point of the cell. A particle then tests only the walls of its own cell.
// Built when the walls are placed and again when one has moved; the wall candidates of a list
// build are the same set, in the same order, as a test of every wall (simulation.cpp).
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "core/vec3.hpp"
#include "geometry/wall.hpp"

namespace scree {

class WallIndex {
 public:
  // reach_m: the largest distance at which a wall must be found (largest moving radius + skin).
  void build(const std::vector<Wall>& walls, double reach_m);

  // The walls that may lie within reach of p, in increasing index order (empty span: none).
  std::span<const std::uint32_t> candidates(const Vec3& p) const;

  double cell_size_m() const { return cell_size_m_; }
  std::size_t entries() const { return sorted_.size(); }

 private:
  std::int64_t cell_coord(double v) const;
  static std::uint64_t key(std::int64_t x, std::int64_t y, std::int64_t z);

  double cell_size_m_ = 1.0;
  std::vector<std::uint32_t> sorted_;  // wall indices, cell by cell
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> cells_;
};

}  // namespace scree
