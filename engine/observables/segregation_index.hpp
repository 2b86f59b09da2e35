#pragma once
// Degree of size segregation α (the paper's §3.2, after its Fig. 7):
// "divide the flow at any moment as vertical bins with a width of 0.5 m. In each bin i, calculate
// the normalized (by local flow thickness) centres of mass for large and small particles, C_L^i
// and C_S^i. α^i = (C_L^i − C_S^i) + 0.5. The overall α is the average over all bins where both
// large and small particles exist; its standard deviation is recorded."
//
// Precise definitions used here (docs/observables.md):
//   bins of width w along x, aligned at x = 0 (bin_edges.hpp);
//   h_i   = max over grains k in bin i of (height_k + radius_k): the top of the highest grain,
//           bed-normal (all species count);
//   ζ_k   = height_k / h_i, the normalised height of grain k's centre;
//   C_L^i = Σ_{k large in i} m_k ζ_k / Σ_{k large in i} m_k, likewise C_S^i;
//   α^i   = C_L^i − C_S^i + 1/2, for the bins holding both species;
//   α     = mean of α^i; σ_α = population standard deviation of α^i over those bins.
// α = 1/2: mixed; α → 1: large grains on top; α → 0: inverse (small grains on top).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "observables/grain_sample.hpp"

namespace scree {

inline constexpr double kSegregationBinWidthM = 0.5;  // the paper's bin width (m)

struct SegregationBin {
  double x_center_m = 0.0;   // bin centre (m)
  double thickness_m = 0.0;  // h_i (m)
  double c_large = 0.0;      // C_L^i (dimensionless)
  double c_small = 0.0;      // C_S^i (dimensionless)
  double alpha = 0.0;        // α^i (dimensionless)
};

struct SegregationIndex {
  double mean = 0.0;  // α (dimensionless)
  double std = 0.0;   // σ_α, population standard deviation over bins (dimensionless)
  std::size_t bin_count = 0;
  std::vector<SegregationBin> bins;  // the bins holding both species, downstream order
};

// Empty (no number) when no bin holds both species, when large_species == small_species, or when
// either id names no species of the sample. Which species is "large" is the caller's choice (the
// one with the larger mean diameter). Precondition: sample.consistent(), bin_width_m > 0.
std::optional<SegregationIndex> segregation_index(const GrainSample& sample, std::uint16_t large_species,
                                                  std::uint16_t small_species,
                                                  double bin_width_m = kSegregationBinWidthM);

}  // namespace scree
