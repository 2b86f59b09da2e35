#pragma once
// Tangential contact: Mindlin-type spring with stored history and a Coulomb cap.
// (LIGGGHTS 3.8 pair_gran "tangential history"; Di Renzo & Di Maio 2004.)
//   S_t = 8 G* sqrt(R* d),   gamma_t = eta sqrt(m* S_t) = gamma_n sqrt(S_t / S_n)
//   xi  <- frame(xi) + v_t dt             (stored tangential displacement, m)
// Two Coulomb tests (CoulombTest):
//  - spring_and_dashpot (default): F_t = -S_t xi - gamma_t v_t, capped at |F_t| <= mu |F_n|, so
//    the friction force never exceeds the Coulomb limit (Luding 2008, Granular Matter 10:235,
//    eqs. 17-19). On sliding the spring is reset so that it alone carries the Coulomb force,
//    xi = -F_t / S_t (as LIGGGHTS's history model resets the spring to the Coulomb limit).
//    Luding's variant xi = -(F_t + gamma_t v_t)/S_t (eq. 19) leaves a spring pointing the wrong
//    way whenever the dashpot alone exceeds mu F_n, as it does at the start of a fast oblique
//    impact: the next step then pushes the grain forward (seen in Chung & Ooi test 4).
//  - spring_only (LIGGGHTS-PUBLIC src/tangential_model_history.h): the limit is tested on the
//    spring force alone, Ft_shear = kt |xi| > xmu |Fn|; then F_t = the spring force scaled to
//    mu |F_n|, xi = -F_t / S_t and no dashpot ("energy loss from sliding or damping"); otherwise
//    F_t = -S_t xi - gamma_t v_t, which may exceed mu |F_n| while the spring is below the limit.
// Two ways to keep xi in the tangent plane as the contact turns (HistoryFrame):
//  - rotate (default): before the increment xi is projected onto the current tangent plane and
//    its length restored, so a rigidly rotating contact neither gains nor loses stored energy
//    (Luding 2008, sec. 2.2.3);
//  - liggghts: after the increment xi is projected onto the tangent plane and keeps the shorter
//    length (tangential_model_history.h: "rotate shear displacements", rsht = shear . en,
//    shear -= rsht en).
#include <cmath>

#include "contact/pair_table.hpp"
#include "core/vec3.hpp"

namespace scree {

// Projects a stored vector onto the plane normal to n and restores its length.
inline void rotate_into_plane(Vec3& stored, const Vec3& n) {
  const double len2 = stored.squaredNorm();
  if (len2 == 0.0) return;
  stored -= stored.dot(n) * n;
  const double new_len2 = stored.squaredNorm();
  if (new_len2 > 0.0) stored *= std::sqrt(len2 / new_len2);
}

enum class CoulombTest { spring_and_dashpot, spring_only };
enum class HistoryFrame { rotate, liggghts };

inline Vec3 tangential_history_force(Vec3& shear_m, const Vec3& n, const Vec3& tangential_velocity_m_s,
                                     double time_step_s, double normal_force_n, double contact_radius_m,
                                     double normal_damping_n_s_m, const PairCoefficients& c,
                                     CoulombTest coulomb = CoulombTest::spring_and_dashpot,
                                     HistoryFrame frame = HistoryFrame::rotate) {
  if (frame == HistoryFrame::rotate) {
    rotate_into_plane(shear_m, n);
    shear_m += tangential_velocity_m_s * time_step_s;
  } else {
    shear_m += tangential_velocity_m_s * time_step_s;
    shear_m -= shear_m.dot(n) * n;
  }
  const double st = 8.0 * c.effective_shear_pa * contact_radius_m;
  const double gamma = normal_damping_n_s_m * c.tangential_damping_ratio;
  const double cap = c.friction * std::abs(normal_force_n);
  if (coulomb == CoulombTest::spring_only) {
    // tangential_model_history.h: Ft = -kt shear; if kt |shear| > xmu |Fn| scale it to the limit
    // and reset shear = -Ft/kt (no dashpot), else add the dashpot -gammat vtr.
    const Vec3 spring = -st * shear_m;
    const double spring2 = spring.squaredNorm();
    if (spring2 > cap * cap) {
      const Vec3 ft = (cap / std::sqrt(spring2)) * spring;
      shear_m = -ft / st;  // spring2 > 0 here, so st > 0
      return ft;
    }
    return spring - gamma * tangential_velocity_m_s;
  }
  Vec3 ft = -st * shear_m - gamma * tangential_velocity_m_s;
  const double ft2 = ft.squaredNorm();
  if (ft2 > cap * cap) {
    ft *= cap / std::sqrt(ft2);
    shear_m = st > 0.0 ? Vec3(-ft / st) : Vec3::Zero();
  }
  return ft;
}

}  // namespace scree
