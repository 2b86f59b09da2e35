#pragma once
// Hertz normal contact with viscous damping (LIGGGHTS 3.8, pair_gran model hertz; Di Renzo &
// Di Maio 2004, Chem. Eng. Sci. 59:525; damping form of Tsuji et al. 1992):
//   S_n = 2 E* sqrt(R* d),   k_n = 4/3 E* sqrt(R* d)
//   F_n = k_n d - gamma_n v_n,   gamma_n = eta sqrt(m* S_n)
// d is the overlap (m), v_n the normal relative speed (m/s, negative when approaching), eta the
// damping factor from restitution_damping.hpp. The force acts along n on particle i.
#include <cmath>

#include "contact/pair_table.hpp"

namespace scree {

struct NormalContact {
  double force_n = 0.0;           // total normal force (N), >= 0 unless pulling is allowed
  double stiffness_n_m = 0.0;     // k_n = 4/3 E* sqrt(R* d) (N/m), used by epsd rolling
  double contact_radius_m = 0.0;  // a = sqrt(R* d) (m); S_t = 8 G* a (tangential, epsd2)
  double elastic_energy_j = 0.0;  // 8/15 E* sqrt(R*) d^(5/2) (J), for energy checks
  double damping_n_s_m = 0.0;     // gamma_n (N s/m)
};

inline NormalContact hertz_normal(double overlap_m, double normal_speed_m_s, double effective_radius_m,
                                  double effective_mass_kg, const PairCoefficients& c, bool allow_pull) {
  NormalContact out;
  const double a = std::sqrt(effective_radius_m * overlap_m);
  const double sn = 2.0 * c.effective_youngs_pa * a;
  out.contact_radius_m = a;
  out.stiffness_n_m = (2.0 / 3.0) * sn;
  const double elastic = out.stiffness_n_m * overlap_m;
  const double gamma = c.damping_factor * std::sqrt(effective_mass_kg * sn);
  double f = elastic - gamma * normal_speed_m_s;
  if (!allow_pull && f < 0.0) f = 0.0;
  out.force_n = f;
  out.elastic_energy_j = 0.4 * elastic * overlap_m;
  out.damping_n_s_m = gamma;
  return out;
}

}  // namespace scree
