#include "flume/tank_filler.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

namespace scree {
namespace {

// Orthonormal local frame of the tank: u horizontal from the back wall towards the gate (normal
// to the back wall and gate), c across, z along the wall axis (up).
struct TankFrame {
  Vec3 origin_m, u_axis, c_axis, z_axis;
  double u_length_m = 0.0;  // distance between back wall and gate
  double normal_z = 0.0;    // z_axis . floor normal
  double normal_u = 0.0;    // u_axis . floor normal

  explicit TankFrame(const TankRegion& t) : origin_m(t.origin_m), c_axis(t.across), z_axis(t.wall_axis) {
    const Vec3 horizontal = t.along_floor - t.along_floor.dot(z_axis) * z_axis;
    u_axis = horizontal.norm() > 0.0 ? Vec3(horizontal.normalized()) : Vec3(Vec3::UnitX());
    u_length_m = t.length_m * t.along_floor.dot(u_axis);
    normal_z = t.normal.dot(z_axis);
    normal_u = t.normal.dot(u_axis);
  }
  // Lowest centre height (along z) at u of a sphere whose centre must stay clearance_m above the
  // floor plane (normal distance): u normal_u + z normal_z >= clearance_m.
  double floor_z(double u_m, double clearance_m) const { return (clearance_m - u_m * normal_u) / normal_z; }
  Vec3 world(double u_m, double c_m, double z_m) const { return origin_m + u_m * u_axis + c_m * c_axis + z_m * z_axis; }
};

// Columns over the (u, c) footprint; each keeps its grains sorted by height so a drop scans only
// the grains near the surface.
class ColumnGrid {
 public:
  struct Entry {
    double z_m;
    std::uint32_t grain;
  };
  ColumnGrid(double u_length_m, double width_m, double cell_m)
      : cell_m_(cell_m),
        half_width_m_(0.5 * width_m),
        nu_(std::max(1, static_cast<int>(std::ceil(u_length_m / cell_m)))),
        nc_(std::max(1, static_cast<int>(std::ceil(width_m / cell_m)))),
        columns_(static_cast<std::size_t>(nu_) * static_cast<std::size_t>(nc_)) {}

  int cu(double u_m) const { return std::clamp(static_cast<int>(std::floor(u_m / cell_m_)), 0, nu_ - 1); }
  int cc(double c_m) const {
    return std::clamp(static_cast<int>(std::floor((c_m + half_width_m_) / cell_m_)), 0, nc_ - 1);
  }
  int nu() const { return nu_; }
  int nc() const { return nc_; }
  const std::vector<Entry>& column(int iu, int ic) const { return columns_[index(iu, ic)]; }
  void insert(double u_m, double c_m, double z_m, std::uint32_t grain) {
    std::vector<Entry>& col = columns_[index(cu(u_m), cc(c_m))];
    const auto at = std::upper_bound(col.begin(), col.end(), z_m, [](double z, const Entry& e) { return z < e.z_m; });
    col.insert(at, Entry{z_m, grain});
  }

 private:
  std::size_t index(int iu, int ic) const {
    return static_cast<std::size_t>(iu) * static_cast<std::size_t>(nc_) + static_cast<std::size_t>(ic);
  }
  double cell_m_, half_width_m_;
  int nu_, nc_;
  std::vector<std::vector<Entry>> columns_;
};

// Draws of a trial position before a footprint that rejects them all gives the trial up.
constexpr int kFootprintRedraws = 1000;

std::size_t uniform_index(Rng& rng, std::size_t n) {
  return std::min(n - 1, static_cast<std::size_t>(rng.uniform01() * static_cast<double>(n)));
}

void report(FieldErrors found, FieldErrors* errors) {
  if (errors == nullptr) throw InvalidInput(std::move(found));
  errors->insert(errors->end(), found.begin(), found.end());
}

}  // namespace

std::vector<Vec3> place_grains(const std::vector<GeneratedGrain>& grains, const TankRegion& tank,
                               const FlumeProfile& profile, Rng& rng, FieldErrors* errors,
                               const TankFillSettings& settings) {
  if (std::abs(profile.to_channel(tank.origin_m).height_m) > 1e-9 * (1.0 + tank.length_m)) {
    report({{"/flume/tank", "tank region does not lie on the flume's bed"}}, errors);
    return {};
  }
  return place_grains_in_region(grains, tank, rng, errors, settings);
}

namespace {

// What makes a fill impossible: a degenerate tank, bad settings, grains that have no positive size
// or do not fit between the walls (at most about 20 problems). Sets `r_max_m` to the largest
// radius seen.
FieldErrors fill_problems(const std::vector<GeneratedGrain>& grains, const TankRegion& tank, const TankFrame& frame,
                          const TankFillSettings& settings, double& r_max_m) {
  FieldErrors found;
  if (!(tank.length_m > 0.0) || !(tank.width_m > 0.0) || !(frame.normal_z > 0.0) || !(frame.u_length_m > 0.0))
    found.push_back({"/flume/tank", "tank region is degenerate (length, width, or a floor not facing up)"});
  if (settings.trials_per_grain < 1 || settings.local_trials_per_grain < 0 || !(settings.gap_fraction >= 0.0) ||
      !(settings.local_step_fraction >= 0.0))
    found.push_back({"/flume/tank", "fill settings need trials >= 1, local trials >= 0, gap and step >= 0"});
  const double g = settings.gap_fraction;
  r_max_m = 0.0;
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const double r = 0.5 * grains[i].diameter_m;
    r_max_m = std::max(r_max_m, r);
    const std::string at = "/species/" + std::to_string(grains[i].species) + "/diameter_max_m";
    if (!(r > 0.0)) {
      found.push_back({at, "grain " + std::to_string(i) + " has no positive diameter"});
    } else if (2.0 * r * (1.0 + g) > std::min(tank.width_m, frame.u_length_m)) {
      found.push_back({at, "grain of diameter " + std::to_string(2.0 * r) + " m does not fit in the tank"});
    }
    if (found.size() > 20) break;  // enough to say what is wrong
  }
  return found;
}

}  // namespace

std::vector<Vec3> place_grains_in_region(const std::vector<GeneratedGrain>& grains, const TankRegion& tank, Rng& rng,
                                         FieldErrors* errors, const TankFillSettings& settings) {
  const TankFrame frame(tank);
  double r_max_m = 0.0;
  if (FieldErrors found = fill_problems(grains, tank, frame, settings, r_max_m); !found.empty()) {
    report(std::move(found), errors);
    return {};
  }
  const double g = settings.gap_fraction;

  std::vector<std::uint32_t> order(grains.size());
  std::iota(order.begin(), order.end(), 0u);
  for (std::size_t k = order.size(); k > 1; --k) std::swap(order[k - 1], order[uniform_index(rng, k)]);  // Fisher-Yates

  // A cell at least as wide as the largest contact reach, so a drop only looks at 3 x 3 columns.
  const double reach_max_m = 2.0 * r_max_m * (1.0 + g);
  ColumnGrid grid(frame.u_length_m, tank.width_m, std::max(reach_max_m, 1e-12));
  std::vector<double> u_m(grains.size()), c_m(grains.size()), z_m(grains.size());
  const double half_width_m = 0.5 * tank.width_m;

  for (const std::uint32_t i : order) {
    const double r = 0.5 * grains[i].diameter_m;
    const double wall_gap_m = r * (1.0 + g);
    const double u_lo = wall_gap_m, u_hi = frame.u_length_m - wall_gap_m;
    const double c_lo = -half_width_m + wall_gap_m, c_hi = half_width_m - wall_gap_m;
    const double prune_reach_m = (r + r_max_m) * (1.0 + g);
    // Landing height (along the wall axis) of the grain dropped at (u, c).
    auto landing_z = [&](double u, double c) {
      double z = frame.floor_z(u, tank.base_thickness_m + wall_gap_m);
      const int iu = grid.cu(u), ic = grid.cc(c);
      for (int a = std::max(0, iu - 1); a <= std::min(grid.nu() - 1, iu + 1); ++a) {
        for (int b = std::max(0, ic - 1); b <= std::min(grid.nc() - 1, ic + 1); ++b) {
          const auto& col = grid.column(a, b);
          for (auto e = col.rbegin(); e != col.rend(); ++e) {
            if (e->z_m + prune_reach_m <= z) break;  // lower grains cannot hold this one higher
            const std::uint32_t j = e->grain;
            const double reach_m = (r + 0.5 * grains[j].diameter_m) * (1.0 + g);
            const double s2 = (u - u_m[j]) * (u - u_m[j]) + (c - c_m[j]) * (c - c_m[j]);
            if (s2 < reach_m * reach_m) z = std::max(z, e->z_m + std::sqrt(reach_m * reach_m - s2));
          }
        }
      }
      return z;
    };
    auto allowed = [&](double u, double c) { return !settings.footprint || settings.footprint(u, c, wall_gap_m); };
    double best_z = std::numeric_limits<double>::infinity(), best_u = 0.0, best_c = 0.0;
    // Keeps (u, c) when the grain is allowed there and lands lower than at the best place so far.
    auto try_place = [&](double u, double c) {
      if (!allowed(u, c)) return;
      const double z = landing_z(u, c);
      if (z < best_z) {
        best_z = z;
        best_u = u;
        best_c = c;
      }
    };
    for (int trial = 0; trial < settings.trials_per_grain; ++trial) {
      // Without a footprint this is one draw per trial, as it always was (the same fill bits).
      double u = rng.uniform(u_lo, u_hi), c = rng.uniform(c_lo, c_hi);
      for (int redraw = 0; redraw < kFootprintRedraws && !allowed(u, c); ++redraw) {
        u = rng.uniform(u_lo, u_hi);
        c = rng.uniform(c_lo, c_hi);
      }
      try_place(u, c);
    }
    // Greedy local search around the best landing place: finds the bottom of the pocket.
    for (int trial = 0; trial < settings.local_trials_per_grain; ++trial) {
      const double step_m = settings.local_step_fraction * r;
      const double u = std::clamp(best_u + rng.uniform(-step_m, step_m), u_lo, u_hi);
      const double c = std::clamp(best_c + rng.uniform(-step_m, step_m), c_lo, c_hi);
      try_place(u, c);
    }
    if (!std::isfinite(best_z)) {
      report({{"/species/" + std::to_string(grains[i].species) + "/diameter_max_m",
               "grain of diameter " + std::to_string(2.0 * r) + " m found no place inside the fill's footprint"}},
             errors);
      return {};
    }
    u_m[i] = best_u;
    c_m[i] = best_c;
    z_m[i] = best_z;
    grid.insert(best_u, best_c, best_z, i);
  }

  std::vector<Vec3> positions(grains.size());
  for (std::size_t i = 0; i < grains.size(); ++i) positions[i] = frame.world(u_m[i], c_m[i], z_m[i]);
  return positions;
}

double fill_top_height_m(const std::vector<Vec3>& positions_m, const std::vector<GeneratedGrain>& grains,
                         const TankRegion& tank) {
  const TankFrame frame(tank);
  double top_m = 0.0;
  for (std::size_t i = 0; i < positions_m.size() && i < grains.size(); ++i) {
    const Vec3 q = positions_m[i] - frame.origin_m;
    const double u = q.dot(frame.u_axis), z = q.dot(frame.z_axis);
    top_m = std::max(top_m, z + 0.5 * grains[i].diameter_m - frame.floor_z(u, 0.0));
  }
  return top_m;
}

}  // namespace scree
