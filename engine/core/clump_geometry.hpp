#pragma once
// The geometry of a clump's union of spheres without the DEM kernel (no Eigen): its volume and
// moments, and its sieve size. bodies/clump_shape.cpp turns the moments into the principal frame;
// the job cost estimate (spec/job_cost_estimate.cpp) reads the sizes.
#include <array>
#include <numbers>
#include <vector>

#include "core/clump_library.hpp"

namespace scree {

// Integrals over the union of the spheres (overlaps once) of 1, x, y, z and the products
// x^2, y^2, z^2, xy, xz, yz (m^3, m^4, m^5): along every line x of a grid of grid_cells x
// grid_cells lines in (y, z) over the bounding box, the union of the members' chords is exact, so
// the integrals of 1, x and x^2 along it are; only the (y, z) midpoint rule is approximate
// (relative error ~ grid_cells^-1.5, 1e-4 at 400). Precondition: validate_clump_spheres passes.
struct UnionMoments {
  double volume_m3 = 0.0;
  std::array<double, 3> first_m4{0.0, 0.0, 0.0};                  // x, y, z
  std::array<double, 6> second_m5{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};  // xx, yy, zz, xy, xz, yz
};
UnionMoments clump_union_moments(const std::vector<ClumpSphere>& spheres, int grid_cells = 400);

// The sieve size (m): the diameter of the smallest circular hole the clump passes through — the
// smallest, over the directions it may pass in, of the circle enclosing its outline projected
// across that direction (a Fibonacci lattice of 400 directions, then a pattern search down to
// 1e-7 rad; each circle by nested golden sections of the convex max_k |c - p_k| + r_k). A sphere's
// is its diameter; two touching spheres pass end on (2 r). Precondition as above.
double clump_sieve_diameter_m(const std::vector<ClumpSphere>& spheres);

// What a clump of sieve size d is made of, per d: for a grain count and a time step from sizes alone.
struct ClumpSizeFactors {
  std::size_t spheres = 1;
  double volume_per_cubed_sieve = std::numbers::pi / 6.0;  // union volume / d^3 (a sphere: pi / 6)
  double smallest_radius_per_sieve = 0.5;                  // smallest member radius / d
};
ClumpSizeFactors clump_size_factors(const std::vector<ClumpSphere>& spheres);

}  // namespace scree
