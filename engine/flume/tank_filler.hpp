#pragma once
// Initial positions of the grains in the release tank, before they settle under gravity.
//
// Method: sequential ballistic deposition with lowest-of-K selection. Grains are taken in an
// Rng-shuffled order (species well mixed, not all large first). For each grain, K footprint
// positions are drawn uniformly; at each, the grain is dropped along the wall axis (vertically)
// until it first touches the floor (above the base layer) or an already placed grain, which is
// computed in closed form: the drop height onto grain j at horizontal distance s is
// z_j + sqrt(R^2 - s^2), R = r + r_j + gap. The lowest of the K landing heights is kept, then a
// greedy local search (small random steps around it, kept when lower) slides the grain towards
// the bottom of its pocket. This never overlaps (a grain rests at or above the contact height of
// every grain under its footprint), fills holes rather than building towers, and costs
// O(trials x grains near the surface) per grain with a column grid sorted by height. Grains are
// not rolled into stable rest positions, so the fill is loose: solid fraction about 0.45 in the
// bulk, about 0.5 m of column for the paper's 60 kg in its tank (~0.13 s for 11 600 grains). The
// column may rise above the tank walls; settling under gravity compacts it. Every clearance is
// gap_fraction of the radii, so no contact starts preloaded.
#include <functional>
#include <vector>

#include "core/field_error.hpp"
#include "core/rng.hpp"
#include "core/vec3.hpp"
#include "flume/flume_profile.hpp"
#include "flume/grain_generator.hpp"
#include "flume/tank_region.hpp"

namespace scree {

struct TankFillSettings {
  int trials_per_grain = 8;         // K, footprint positions drawn uniformly per grain
  int local_trials_per_grain = 16;  // then greedy tries within local_step_fraction x r of the best
  double local_step_fraction = 0.5;
  double gap_fraction = 0.01;  // clearance between grains (and to walls) as a fraction of the radii
  // Where in the floor's rectangle a grain may be dropped: footprint(u, c, clearance) with u from
  // the back wall along the floor, c across from the centre line and clearance = r (1 + gap), the
  // distance the centre must keep from a side. Empty: the whole rectangle (the flume's tank); a
  // cylinder standing on a plate passes its circle. Trial positions outside are drawn again.
  std::function<bool(double u_m, double c_m, double clearance_m)> footprint;
};

// Centre positions (world frame), positions[i] for grains[i]. Grains are kept at least
// r (1 + gap) from the back wall, gate and side walls and r (1 + gap) + base_thickness_m above
// the floor plane (clear of the tops of the base spheres). The profile is used only to check that
// the tank region lies on the tank floor. A grain too large for the tank: errors appended and an
// empty result when errors != nullptr, otherwise InvalidInput is thrown.
std::vector<Vec3> place_grains(const std::vector<GeneratedGrain>& grains, const TankRegion& tank,
                               const FlumeProfile& profile, Rng& rng, FieldErrors* errors = nullptr,
                               const TankFillSettings& settings = {});

// The same deposition into a region that need not lie on a flume's bed (e.g. a cylinder on a plate).
std::vector<Vec3> place_grains_in_region(const std::vector<GeneratedGrain>& grains, const TankRegion& region, Rng& rng,
                                         FieldErrors* errors = nullptr, const TankFillSettings& settings = {});

// Height of the highest grain top above the tank floor, measured along the wall axis (as
// TankRegion::height_m is): compare with tank.height_m to see if the fill rises above the walls.
double fill_top_height_m(const std::vector<Vec3>& positions_m, const std::vector<GeneratedGrain>& grains,
                         const TankRegion& tank);

}  // namespace scree
