#pragma once
// Rolling resistance models, standing in for grain shape. omega_rel = omega_i - omega_j; only
// its rolling part w = omega_rel - (omega_rel . n) n is resisted: twisting is not rolling
// (LIGGGHTS 3.8 removes it too unless torsionTorque is on). The torque M acts on particle i and
// -M on j. Models (Ai, Chen, Rotter & Ooi 2011, Powder Technol. 206:269, "Ai" below; LIGGGHTS
// 3.8 pair_gran rolling_friction cdt / epsd / epsd2 documentation and LIGGGHTS-PUBLIC
// src/rolling_model_cdt.h, rolling_model_epsd.h, rolling_model_epsd2.h):
//  - none
//  - cdt, constant directional torque (Ai model A):  M = -mu_r R* |F_n| w / |w|
//  - epsd, elastic-plastic spring (Ai model C, eqs. 12-13, with the stiffness of their eq. 14
//    in the 3-D form k_r = 2.25 k_n mu_r^2 R*^2 that LIGGGHTS's rolling_model_epsd.h uses,
//    k_n = 4/3 E* sqrt(R* d) the Hertz normal stiffness):
//      M <- M - k_r w dt,  |M| <= mu_r R* |F_n|
//    WITHOUT Ai's viscous damping torque M_d (LIGGGHTS epsd adds it, scaled by
//    coefficientRollingViscousDamping; Scree's epsd equals LIGGGHTS epsd with that coefficient 0).
//    This was Scree's "epsd2" before: the same formula as LIGGGHTS epsd, not as LIGGGHTS epsd2.
//  - epsd2, LIGGGHTS's "alternative" elastic-plastic spring (Iwashita & Oda 1998, J. Eng. Mech.
//    124:285; LIGGGHTS doc gran_rolling_friction_epsd2: "in contrast to the original model the
//    rolling stiffness k_r is defined as k_t R*^2 ... the viscous damping torque M_rd is
//    disabled"; rolling_model_epsd2.h: kr = cdata.kt*reff*reff, r_torque_max =
//    fabs(cdata.Fn)*reff*rmu):
//      k_r = k_t R*^2,  k_t = 8 G* sqrt(R* d) the tangential (Mindlin) stiffness,
//      M <- M - k_r w dt,  |M| <= mu_r R* |F_n|
//    F_n is the contact's normal force with its damping (clamped at 0 when pulling is not
//    allowed), as LIGGGHTS's cdata.Fn. At a wall R* = r_i. For nu = 0.25 and mu_r = 0.2 this
//    spring is 6 G*/(2.25 E* mu_r^2) ~ 14x stiffer than epsd's. This is the model of the source
//    paper's LIGGGHTS runs ("rolling_friction epsd2").
// Before the increment the stored torque is rotated into the current tangent plane keeping its
// length (HistoryFrame::rotate, as the tangential spring; Luding 2008, Granular Matter 10:235,
// sec. 2.2.3), or, with HistoryFrame::liggghts, left as it is: LIGGGHTS's epsd/epsd2 store the
// torque in the global frame and never project it.
// Each model is a small value type with one compute() so the contact loop can be instantiated
// per model at compile time (no virtual call per contact).
#include <cmath>

#include "contact/normal_hertz.hpp"
#include "contact/pair_table.hpp"
#include "contact/tangential_history.hpp"
#include "core/vec3.hpp"

namespace scree {

enum class RollingModel { none, cdt, epsd, epsd2 };

struct RollingNone {
  static Vec3 compute(Vec3& /*stored*/, const Vec3& /*n*/, const Vec3& /*omega_rel*/, double /*dt*/,
                      const NormalContact& /*normal*/, double /*effective_radius_m*/, const PairCoefficients& /*c*/,
                      HistoryFrame /*frame*/) {
    return Vec3::Zero();
  }
};

struct RollingCdt {
  static Vec3 compute(Vec3& /*stored*/, const Vec3& n, const Vec3& omega_rel, double /*dt*/,
                      const NormalContact& normal, double effective_radius_m, const PairCoefficients& c,
                      HistoryFrame /*frame*/) {
    const Vec3 w = omega_rel - omega_rel.dot(n) * n;
    const double wlen = w.norm();
    if (wlen == 0.0 || c.rolling_friction == 0.0) return Vec3::Zero();
    return (-c.rolling_friction * effective_radius_m * std::abs(normal.force_n) / wlen) * w;
  }
};

// The elastic-plastic rolling spring shared by epsd and epsd2: M <- frame(M) - k_r w dt, capped
// at mu_r R* |F_n| (Ai et al. 2011 eqs. 12-13; LIGGGHTS rolling_model_epsd.h / _epsd2.h:
// r_torque = history + kr wr dt, r_torque_max = fabs(Fn) reff rmu, history = capped torque).
inline Vec3 elastic_plastic_rolling_torque(Vec3& stored_torque_n_m, const Vec3& n, const Vec3& omega_rel,
                                           double time_step_s, double rolling_stiffness_n_m_rad, double normal_force_n,
                                           double effective_radius_m, const PairCoefficients& c, HistoryFrame frame) {
  const Vec3 w = omega_rel - omega_rel.dot(n) * n;
  if (frame == HistoryFrame::rotate) rotate_into_plane(stored_torque_n_m, n);
  stored_torque_n_m -= rolling_stiffness_n_m_rad * time_step_s * w;
  const double cap = c.rolling_friction * effective_radius_m * std::abs(normal_force_n);
  const double m2 = stored_torque_n_m.squaredNorm();
  if (m2 > cap * cap) stored_torque_n_m *= cap / std::sqrt(m2);
  return stored_torque_n_m;
}

// k_r of epsd (Ai et al. 2011 eq. 14, 3-D prefactor 2.25; LIGGGHTS rolling_model_epsd.h:
// kr = 2.25*cdata.kn*rmu*rmu*reff*reff) in N m/rad.
inline double epsd_rolling_stiffness(const NormalContact& normal, double effective_radius_m,
                                     const PairCoefficients& c) {
  const double mu_r_r = c.rolling_friction * effective_radius_m;
  return 2.25 * normal.stiffness_n_m * mu_r_r * mu_r_r;
}

// k_r of epsd2 (Iwashita & Oda 1998; LIGGGHTS rolling_model_epsd2.h: kr = cdata.kt*reff*reff,
// cdata.kt = St = 8 Geff sqrt(reff deltan) from normal_model_hertz.h) in N m/rad.
inline double epsd2_rolling_stiffness(const NormalContact& normal, double effective_radius_m,
                                      const PairCoefficients& c) {
  const double kt = 8.0 * c.effective_shear_pa * normal.contact_radius_m;
  return kt * effective_radius_m * effective_radius_m;
}

// The elastic-plastic spring models, which differ only in their stiffness k_r. With mu_r = 0 the
// cap mu_r R* |F_n| is 0: the spring holds no torque (LIGGGHTS gives the same).
template <double (*RollingStiffness)(const NormalContact&, double, const PairCoefficients&)>
struct RollingElasticPlastic {
  static Vec3 compute(Vec3& stored_torque_n_m, const Vec3& n, const Vec3& omega_rel, double time_step_s,
                      const NormalContact& normal, double effective_radius_m, const PairCoefficients& c,
                      HistoryFrame frame) {
    if (c.rolling_friction == 0.0) {
      stored_torque_n_m.setZero();
      return Vec3::Zero();
    }
    return elastic_plastic_rolling_torque(stored_torque_n_m, n, omega_rel, time_step_s,
                                          RollingStiffness(normal, effective_radius_m, c), normal.force_n,
                                          effective_radius_m, c, frame);
  }
};
using RollingEpsd = RollingElasticPlastic<epsd_rolling_stiffness>;
using RollingEpsd2 = RollingElasticPlastic<epsd2_rolling_stiffness>;

}  // namespace scree
