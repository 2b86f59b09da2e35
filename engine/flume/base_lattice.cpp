#include "flume/base_lattice.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace scree {
namespace {

// Points in cubic cells, for "is any point closer than r" queries. Cells are keyed by a hash of
// their indices; a hash collision merely puts two cells in one bucket, the distance test decides.
class PointHash {
 public:
  explicit PointHash(double cell_m) : cell_m_(cell_m) {}

  bool any_closer_than(const Vec3& p, double distance_m) const {
    const auto c = cell(p);
    const double d2 = distance_m * distance_m;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(key(c[0] + dx, c[1] + dy, c[2] + dz));
          if (it == cells_.end()) continue;
          for (const std::uint32_t k : it->second)
            if ((points_[k] - p).squaredNorm() < d2) return true;
        }
    return false;
  }

  void insert(const Vec3& p) {
    const auto c = cell(p);
    cells_[key(c[0], c[1], c[2])].push_back(static_cast<std::uint32_t>(points_.size()));
    points_.push_back(p);
  }

 private:
  std::array<std::int64_t, 3> cell(const Vec3& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x() / cell_m_)),
            static_cast<std::int64_t>(std::floor(p.y() / cell_m_)),
            static_cast<std::int64_t>(std::floor(p.z() / cell_m_))};
  }
  static std::uint64_t key(std::int64_t x, std::int64_t y, std::int64_t z) {
    return static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ULL ^
           static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4FULL ^
           static_cast<std::uint64_t>(z) * 0x165667B19E3779F9ULL;
  }

  double cell_m_;
  std::vector<Vec3> points_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

}  // namespace

std::vector<ParticleInit> build_base_lattice(const FlumeProfile& profile, double diameter_m, std::uint16_t material,
                                             double density_kg_m3) {
  const double d = diameter_m;
  const double row_spacing_m = d * std::sqrt(3.0) / 2.0;  // triangular close packing of touching spheres
  const double usable_half_width_m = 0.5 * profile.width_m() - 0.5 * d;
  const int rows = static_cast<int>(std::floor(2.0 * usable_half_width_m / row_spacing_m + 1e-9)) + 1;
  const double first_row_y_m = -0.5 * (rows - 1) * row_spacing_m;  // rows centred across the channel
  const double min_distance_m = 0.9 * d;                           // overlap by more than 10% of d: drop
  const double eps = 1e-9;

  std::vector<ParticleInit> out;
  PointHash placed(d);
  for (int s = kTankSegment; s < profile.segment_count(); ++s) {
    const Vec3 start = profile.segment_start_m(s);
    const Vec3 along = profile.downstream_direction(s);
    const Vec3 lift = 0.5 * d * profile.bed_normal(s);
    const double x0 = profile.segment_start_x_m(s);
    const double x1 = x0 + profile.segment_length_m(s);
    for (int j = 0; j < rows; ++j) {
      const double phase = (j % 2 == 0) ? 0.5 : 0.0;
      const double y = first_row_y_m + j * row_spacing_m;
      const auto i_first = static_cast<std::int64_t>(std::ceil(x0 / d - phase - eps));
      const auto i_last = static_cast<std::int64_t>(std::floor(x1 / d - phase + eps));
      for (std::int64_t i = i_first; i <= i_last; ++i) {
        const double x = (static_cast<double>(i) + phase) * d;
        const Vec3 centre = start + (x - x0) * along + y * Vec3::UnitY() + lift;
        if (placed.any_closer_than(centre, min_distance_m)) continue;
        placed.insert(centre);
        out.push_back(base_sphere(centre, d, material, density_kg_m3));
      }
    }
  }
  return out;
}

}  // namespace scree
