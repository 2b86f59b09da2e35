#pragma once
// Symmetric table of contact parameters for every pair of materials, and the effective elastic
// constants derived from them once, at setup (no lookups by name in the step).
//
// Effective moduli (Johnson 1985, Contact Mechanics, ch. 4 and 7; as in LIGGGHTS 3.8
// pair_gran "hertz" and "tangential history" documentation):
//   E* = 1 / [(1 - nu1^2)/E1 + (1 - nu2^2)/E2]
//   G* = 1 / [2(2 - nu1)(1 + nu1)/E1 + 2(2 - nu2)(1 + nu2)/E2]
#include <cstdint>
#include <string>
#include <vector>

#include "contact/restitution_damping.hpp"
#include "core/field_error.hpp"
#include "particles/material.hpp"

namespace scree {

// Parameters a user chooses for one pair of materials.
struct InteractionParameters {
  double friction = 0.5;                      // Coulomb sliding friction coefficient, >= 0
  double rolling_friction = 0.0;              // rolling resistance coefficient mu_r, >= 0
  double restitution = 0.5;                   // normal coefficient of restitution, in (0, 1]
  double cohesion_energy_density_j_m3 = 0.0;  // k of cohesion sjkr (J/m^3); 0 = off

  FieldErrors validate(const std::string& pointer) const;
};

// What the contact kernel reads per pair of materials.
struct PairCoefficients {
  double effective_youngs_pa = 0.0;  // E*
  double effective_shear_pa = 0.0;   // G*
  double friction = 0.0;
  double rolling_friction = 0.0;
  double restitution = 1.0;
  double damping_factor = 0.0;  // eta (dimensionless): gamma = eta * sqrt(m* S), see normal_hertz
  // sqrt(S_t / S_n) = sqrt(4 G* / E*): gamma_t = gamma_n * this (same eta, same m*, S_t/S_n fixed).
  double tangential_damping_ratio = 0.0;
  double cohesion_energy_density_j_m3 = 0.0;  // sjkr k (J/m^3), contact/cohesion_sjkr.hpp; 0 = off
};

class PairTable {
 public:
  // materials: the material list; interactions[a][b] for a <= b is read (the table is made
  // symmetric). Throws InvalidInput naming "/materials/k/..." or "/interactions/a/b/...".
  PairTable(const std::vector<Material>& materials, const std::vector<std::vector<InteractionParameters>>& interactions,
            DampingModel damping_model);

  const PairCoefficients& operator()(std::uint16_t a, std::uint16_t b) const {
    return table_[static_cast<std::size_t>(a) * count_ + b];
  }
  std::size_t material_count() const { return count_; }
  const std::vector<Material>& materials() const { return materials_; }

 private:
  std::size_t count_ = 0;
  std::vector<Material> materials_;
  std::vector<PairCoefficients> table_;
};

}  // namespace scree
