#include "neighbor/cell_grid.hpp"

#include <algorithm>
#include <cmath>

#include "core/reserve_headroom.hpp"

namespace scree {

void CellGrid::build(std::span<const Vec3> points, double min_cell, std::size_t max_cells) {
  Vec3 lo = Vec3::Constant(0.0), hi = Vec3::Constant(0.0);
  if (!points.empty()) {
    lo = points[0];
    hi = points[0];
    for (const Vec3& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  const Vec3 extent = hi - lo;
  double h = min_cell;
  auto count_for = [&](double size) {
    double c = 1.0;
    for (int d = 0; d < 3; ++d) c *= std::floor(extent[d] / size) + 1.0;
    return c;
  };
  while (count_for(h) > static_cast<double>(std::max<std::size_t>(max_cells, 1))) h *= 1.25;
  cell_size_m_ = h;
  origin_m_ = lo;
  nx_ = static_cast<int>(std::floor(extent.x() / h)) + 1;
  ny_ = static_cast<int>(std::floor(extent.y() / h)) + 1;
  nz_ = static_cast<int>(std::floor(extent.z() / h)) + 1;
  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_ * nz_;

  reserve_headroom(start_, cells + 1);
  reserve_headroom(fill_, cells);
  start_.assign(cells + 1, 0);
  point_cell_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto c = cell_of(points[i]);
    const auto lin = static_cast<std::uint32_t>(linear(c[0], c[1], c[2]));
    point_cell_[i] = lin;
    ++start_[lin + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  sorted_.resize(points.size());
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i) sorted_[fill_[point_cell_[i]]++] = static_cast<std::uint32_t>(i);
}

std::array<int, 3> CellGrid::cell_of(const Vec3& p) const {
  const Vec3 rel = (p - origin_m_) / cell_size_m_;
  const int n[3] = {nx_, ny_, nz_};
  std::array<int, 3> c{};
  for (int d = 0; d < 3; ++d) {
    const double f = std::floor(rel[d]);
    c[d] = f < 0.0 ? 0 : (f >= n[d] ? n[d] - 1 : static_cast<int>(f));
  }
  return c;
}

}  // namespace scree
