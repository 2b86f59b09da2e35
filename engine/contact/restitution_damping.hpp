#pragma once
// Damping factor of the Hertz normal law for a target coefficient of restitution.
//
// The normal law (see normal_hertz.hpp) is  F = K d^(3/2) - eta sqrt(m* S_n) v_n, with
// S_n = 2 E* sqrt(R* d) and K = 4/3 E* sqrt(R*). In the variables x = d/d0, tau = t v0/d0 with
// d0 = (m* v0^2 / K)^(2/5) the impact reduces to the parameter-free equation
//     x'' = -x^(3/2) - c x^(1/4) x',   c = eta * sqrt(3/2),   x(0) = 0, x'(0) = 1,
// so the restitution depends on eta alone, not on speed, size or stiffness (Tsuji et al. 1992,
// Powder Technol. 71:239). Two ways to choose eta:
//  - liggghts: eta = 2 sqrt(5/6) |beta|, beta = ln e / sqrt(ln^2 e + pi^2) (LIGGGHTS 3.8
//    pair_gran hertz documentation; normal_model_hertz.h: gamman = -2 sqrtFiveOverSix betaeff
//    sqrt(Sn meff); Antypov & Elliott 2011, EPL 94:50004). This meets e exactly only for the
//    linear spring; with Hertz and an attractive tail it is close, and when the contact may not
//    pull (force clamped at zero) the achieved e is too high (Thornton et al. 2013, Powder
//    Technol. 233:30, sec. 3).
//  - liggghts_no_pull: the same eta with the force clamped at >= 0, as LIGGGHTS's
//    "model hertz limitForce on" (normal_model_hertz.h: if (limitForce && Fn < 0) Fn = 0).
//  - exact (default): eta solves the reduced equation above so that the achieved restitution
//    equals the target, with or without the attractive tail, to about 1e-4.
namespace scree {

enum class DampingModel {
  exact_no_pull,     // force clamped at >= 0 (no attraction); eta tuned to meet e exactly
  exact_pull,        // attractive damping force allowed near separation; eta tuned to meet e
  liggghts,          // LIGGGHTS's closed form, attractive force allowed (as LIGGGHTS does)
  liggghts_no_pull,  // LIGGGHTS's closed form, force clamped at >= 0 (LIGGGHTS limitForce on)
};

inline bool allows_pull(DampingModel m) {
  return m != DampingModel::exact_no_pull && m != DampingModel::liggghts_no_pull;
}

// eta for restitution e in (0, 1] under the given model (e = 1 gives 0).
double hertz_damping_factor(double restitution, DampingModel model);

// Restitution that eta produces (integrating the reduced equation); used by the tuning and tests.
double hertz_restitution_for(double damping_factor, bool allow_pull);

}  // namespace scree
