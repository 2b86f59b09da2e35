#include "calibrate/response_surface.hpp"

#include <cmath>
#include <limits>

namespace scree::calibrate {
namespace {

// Quadratic basis in scaled variables s in [-1, 1].
Eigen::VectorXd basis(const std::vector<double>& s) {
  if (s.size() == 1) return (Eigen::VectorXd(3) << 1.0, s[0], s[0] * s[0]).finished();
  return (Eigen::VectorXd(6) << 1.0, s[0], s[1], s[0] * s[0], s[0] * s[1], s[1] * s[1]).finished();
}

std::vector<double> scaled(const std::vector<double>& u, const std::vector<double>& lo, const std::vector<double>& hi) {
  std::vector<double> s(u.size());
  for (std::size_t k = 0; k < u.size(); ++k) s[k] = hi[k] > lo[k] ? 2.0 * (u[k] - lo[k]) / (hi[k] - lo[k]) - 1.0 : 0.0;
  return s;
}

}  // namespace

SurfaceFit fit_response_surface(const std::vector<std::vector<double>>& design, const Eigen::MatrixXd& means,
                                const std::vector<double>& lo, const std::vector<double>& hi,
                                const Eigen::VectorXd& measured, const NoiseModel& noise, double delta_chi2,
                                std::size_t misfit_dof) {
  const std::size_t d = lo.size();
  const Eigen::Index terms = d == 1 ? 3 : 6;
  Eigen::MatrixXd x(static_cast<Eigen::Index>(design.size()), terms);
  for (std::size_t i = 0; i < design.size(); ++i)
    x.row(static_cast<Eigen::Index>(i)) = basis(scaled(design[i], lo, hi)).transpose();
  // Whitened responses: the surface of z-space directly (the whitening is linear).
  const Eigen::MatrixXd w = noise.whiten(Eigen::MatrixXd(means.transpose())).transpose();  // m x n
  const Eigen::VectorXd wm = noise.whiten(measured);
  const Eigen::MatrixXd coef = x.completeOrthogonalDecomposition().solve(w);  // terms x n

  const int grid1 = 401, grid2 = d == 1 ? 1 : 81;
  std::vector<double> profile(grid1, std::numeric_limits<double>::infinity());
  std::vector<double> best_u2(grid1, 0.0);
  SurfaceFit fit;
  fit.chi2_min = std::numeric_limits<double>::infinity();
  for (int a = 0; a < grid1; ++a) {
    const double s1 = -1.0 + 2.0 * a / (grid1 - 1);
    for (int b = 0; b < grid2; ++b) {
      std::vector<double> s = {s1};
      if (d == 2) s.push_back(-1.0 + 2.0 * b / (grid2 - 1));
      const Eigen::VectorXd pred = coef.transpose() * basis(s);
      const double chi2 = (wm - pred).squaredNorm();
      if (chi2 < profile[a]) {
        profile[a] = chi2;
        best_u2[a] = d == 2 ? s[1] : 0.0;
      }
    }
  }
  int best = 0;
  for (int a = 1; a < grid1; ++a)
    if (profile[a] < profile[best]) best = a;
  auto unscale = [&](double s, std::size_t k) { return lo[k] + 0.5 * (s + 1.0) * (hi[k] - lo[k]); };
  fit.chi2_min = profile[best];
  fit.optimum.push_back(unscale(-1.0 + 2.0 * best / (grid1 - 1), 0));
  if (d == 2) fit.optimum.push_back(unscale(best_u2[best], 1));
  fit.at_edge = best == 0 || best == grid1 - 1;
  // A model that cannot fit within the noise (chi2_min well above its degrees of freedom) would
  // get an interval as narrow as if it fitted: the noise is scaled by the Birge ratio instead,
  // Delta -> Delta chi2_min / dof (Birge 1932, Phys. Rev. 40:207; the PDG's scale factor,
  // Review of Particle Physics, Introduction sec. 5.2.2).
  if (misfit_dof > 0 && fit.chi2_min > static_cast<double>(misfit_dof)) {
    fit.interval_scale = std::sqrt(fit.chi2_min / static_cast<double>(misfit_dof));
    delta_chi2 *= fit.chi2_min / static_cast<double>(misfit_dof);
  }
  int a_lo = best, a_hi = best;
  while (a_lo > 0 && profile[a_lo - 1] <= fit.chi2_min + delta_chi2) --a_lo;
  while (a_hi < grid1 - 1 && profile[a_hi + 1] <= fit.chi2_min + delta_chi2) ++a_hi;
  fit.interval_lo = unscale(-1.0 + 2.0 * a_lo / (grid1 - 1), 0);
  fit.interval_hi = unscale(-1.0 + 2.0 * a_hi / (grid1 - 1), 0);
  return fit;
}

}  // namespace scree::calibrate
