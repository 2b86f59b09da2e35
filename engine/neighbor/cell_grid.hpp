#pragma once
// Uniform cell grid over the bounding box of all particles, filled by a counting sort (stable:
// particles in a cell are in index order, which keeps pair lists deterministic).
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec3.hpp"

namespace scree {

class CellGrid {
 public:
  // Bins the points with cells of at least min_cell_size_m; the cell size grows if the box
  // would need more than max_cells cells.
  void build(std::span<const Vec3> points_m, double min_cell_size_m, std::size_t max_cells);

  double cell_size_m() const { return cell_size_m_; }
  std::array<int, 3> dims() const { return {nx_, ny_, nz_}; }
  // Cell coordinates of a point (clamped into the grid).
  std::array<int, 3> cell_of(const Vec3& p) const;
  std::size_t linear(int cx, int cy, int cz) const {
    return static_cast<std::size_t>(cx) +
           static_cast<std::size_t>(nx_) *
               (static_cast<std::size_t>(cy) + static_cast<std::size_t>(ny_) * static_cast<std::size_t>(cz));
  }
  // Indices of the points in a cell.
  std::span<const std::uint32_t> cell(std::size_t linear_index) const {
    return {sorted_.data() + start_[linear_index], sorted_.data() + start_[linear_index + 1]};
  }
  // Indices of the points in the consecutive cells first_linear .. last_linear (inclusive), in the
  // order of visiting those cells one by one: a row of cells along x is one contiguous run.
  std::span<const std::uint32_t> cell_run(std::size_t first_linear, std::size_t last_linear) const {
    return {sorted_.data() + start_[first_linear], sorted_.data() + start_[last_linear + 1]};
  }
  std::span<const std::uint32_t> cell_index_of_point() const { return point_cell_; }
  // Every point's index, cell by cell in linear cell order, in index order within a cell: the
  // order a stable sort by cell index gives.
  std::span<const std::uint32_t> points_in_cell_order() const { return sorted_; }
  // Bytes held by the grid's arrays (capacities).
  std::size_t capacity_bytes() const {
    return (start_.capacity() + sorted_.capacity() + point_cell_.capacity() + fill_.capacity()) * sizeof(std::uint32_t);
  }

 private:
  Vec3 origin_m_ = Vec3::Zero();
  double cell_size_m_ = 1.0;
  int nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<std::uint32_t> start_, sorted_, point_cell_;
  std::vector<std::uint32_t> fill_;  // the counting sort's write cursors (kept: no allocation per build)
};

}  // namespace scree
