#include "contact/restitution_damping.hpp"

#include <cmath>
#include <numbers>

namespace scree {

namespace {
// Right-hand side of x'' = -x^(3/2) - c x^(1/4) x' (state: x, x').
struct Reduced {
  double c;
  double accel(double x, double v) const {
    const double xp = x > 0.0 ? x : 0.0;
    return -xp * std::sqrt(xp) - c * std::sqrt(std::sqrt(xp)) * v;
  }
};
}  // namespace

double hertz_restitution_for(double eta, bool allow_pull) {
  if (eta <= 0.0) return 1.0;
  const Reduced f{eta * std::sqrt(1.5)};
  // RK4; the contact lasts about 3.2 reduced time units. A fine step near x = 0 matters
  // because of the x^(1/4) factor; 2e-4 gives restitution to ~1e-5.
  const double h = 2e-4;
  double x = 0.0, v = 1.0;
  for (int step = 0; step < 10'000'000; ++step) {
    const double k1x = v, k1v = f.accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = f.accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = f.accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = f.accel(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (!allow_pull && vn < 0.0 && f.accel(xn, vn) > 0.0) {
      // The contact force would become attractive: it stays zero from here, so the grains part
      // with the speed they have now. Interpolate the zero crossing of the force.
      const double a0 = f.accel(x, v), a1 = f.accel(xn, vn);
      const double s = a0 / (a0 - a1);
      return -(v + s * (vn - v));
    }
    if (xn <= 0.0) {
      const double s = x / (x - xn);
      return -(v + s * (vn - v));
    }
    x = xn;
    v = vn;
  }
  return 0.0;  // fully damped (not reached for eta in the tabulated range)
}

double hertz_damping_factor(double e, DampingModel model) {
  if (e >= 1.0) return 0.0;
  if (model == DampingModel::liggghts || model == DampingModel::liggghts_no_pull) {
    const double log_e = std::log(e);
    const double beta = log_e / std::sqrt(log_e * log_e + std::numbers::pi * std::numbers::pi);
    return 2.0 * std::sqrt(5.0 / 6.0) * std::abs(beta);
  }
  const bool pull = allows_pull(model);
  // Restitution decreases monotonically with eta: bisection on [0, hi].
  double lo = 0.0, hi = 1.0;
  while (hertz_restitution_for(hi, pull) > e && hi < 1e3) hi *= 2.0;
  for (int it = 0; it < 60 && hi - lo > 1e-7 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (hertz_restitution_for(mid, pull) > e)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace scree
