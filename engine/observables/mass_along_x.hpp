#pragma once
// Grains sorted downstream along x with their masses: the common ground of the front and the
// runout quantiles. Ties in x keep the sample order, so the result is deterministic.
#include <cstddef>
#include <vector>

#include "observables/grain_sample.hpp"

namespace scree {

struct MassAlongX {
  std::vector<double> x_m;      // ascending (m)
  std::vector<double> mass_kg;  // of the grain at the same position (kg)
  double total_mass_kg = 0.0;
  double max_radius_m = 0.0;  // largest grain radius of the sample (m)

  std::size_t size() const { return x_m.size(); }
};

// Precondition: sample.consistent().
MassAlongX sort_mass_along_x(const GrainSample& sample);

// The x at which the cumulative mass fraction reaches `fraction` (in [0, 1]), interpolated
// linearly between grains. Grain k (sorted) sits at the midpoint of its own mass,
//   F_k = (m_0 + ... + m_{k-1} + m_k / 2) / M,
// so n equal grains at x_k = (k + 1/2)/n on [0, 1] give x(F) = F exactly (the Hazen plotting
// position; Hazen 1914, Trans. ASCE 77). Below F_0 it is x_0, above F_{n-1} it is x_{n-1}.
// Precondition: the sample holds mass (total_mass_kg > 0).
double mass_quantile_x_m(const MassAlongX& grains, double fraction);

}  // namespace scree
