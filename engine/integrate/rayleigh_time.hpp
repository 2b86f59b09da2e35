#pragma once
// Rayleigh time: the time a Rayleigh surface wave needs to cross a sphere,
//   T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766),   G = E / (2 (1 + nu))
// (Li, Xu & Thornton 2005, Powder Technol. 160:219, eq. 14; the criterion of EDEM and of
// LIGGGHTS 3.8's "fix check/timestep/gran"). Hertz contacts are resolved with a time step of a
// fraction of the smallest T_R: Scree uses 0.2 with the explicit schemes and 0.3 with the
// implicit-damping predictor, whose dashpots stay stable there (docs/physics.md, "How far the
// step can go"), and refuses more than 0.5. No Eigen here: the job-cost estimate of the spec
// library uses it too.
#include <cmath>
#include <numbers>

#include "particles/material.hpp"

namespace scree {

inline constexpr double kDefaultRayleighFraction = 0.2;          // synchronized_verlet, velocity_verlet
inline constexpr double kImplicitDampingRayleighFraction = 0.3;  // synchronized_implicit_damping
inline constexpr double kMaxRayleighFraction = 0.5;

inline double rayleigh_time_s(double radius_m, double density_kg_m3, const Material& m) {
  const double shear_modulus_pa = m.youngs_modulus_pa / (2.0 * (1.0 + m.poisson_ratio));
  return std::numbers::pi * radius_m * std::sqrt(density_kg_m3 / shear_modulus_pa) /
         (0.1631 * m.poisson_ratio + 0.8766);
}

}  // namespace scree
