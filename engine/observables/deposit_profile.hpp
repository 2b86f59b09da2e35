#pragma once
// Deposit profile along the channel: mass per bin and cumulative mass percentage, for all grains
// and per species. This is what the paper measured after each flow ("we measure the weight of
// large and small grains every 0.2 m along the channel, producing accumulative percentage of
// mass for large, small, and all grains", §2.1; compared in its Fig. 4).
//
//   M_b        = sum of m_k over grains k in bin b                        (kg)
//   P_b        = 100 * (mass with x_k <= right edge of b) / (total mass)   (%)
// P is monotone and, when the bins cover every grain, ends at exactly 100.
#include <cstddef>
#include <span>
#include <vector>

#include "observables/grain_sample.hpp"

namespace scree {

inline constexpr double kDepositBinWidthM = 0.2;  // the paper's measurement spacing (m)

struct DepositProfile {
  std::vector<double> bin_edges_m;                   // n + 1 edges (m); empty when the sample is empty
  std::vector<double> mass_all_kg;                   // n values (kg)
  std::vector<std::vector<double>> mass_species_kg;  // [species id][bin] (kg)
  // n values (%) for all grains; empty when there is no mass.
  std::vector<double> cumulative_all_percent;
  // [species id][bin] (%); the curve of a species without mass is empty.
  std::vector<std::vector<double>> cumulative_species_percent;
  // Mass outside the edges (possible only with caller-supplied edges) (kg). Upstream mass
  // counts in the cumulative curves (it is upstream of every right edge).
  double mass_upstream_kg = 0.0;
  double mass_downstream_kg = 0.0;

  std::size_t bins() const { return mass_all_kg.size(); }
};

// Automatic bins of width bin_width_m aligned at x = 0, enclosing every grain.
// Precondition: sample.consistent(), bin_width_m > 0 (see validate_bin_width).
DepositProfile deposit_profile(const GrainSample& sample, double bin_width_m = kDepositBinWidthM);

// Caller-supplied edges (e.g. a measurement's grid, to compare on it).
// Precondition: sample.consistent(), validate_bin_edges(bin_edges_m) is empty.
DepositProfile deposit_profile(const GrainSample& sample, std::span<const double> bin_edges_m);

}  // namespace scree
