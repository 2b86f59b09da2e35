#pragma once
// Calibration on a small design with a fitted response surface (issue 6, method step 6): every
// observable is fitted by least squares with a full quadratic in the d <= 2 design variables
// (Box & Wilson 1951, J. R. Stat. Soc. B 13:1; Myers, Montgomery & Anderson-Cook, Response
// Surface Methodology, 2016, ch. 6), chi^2(u) = |L^{-1}(y_meas - y_hat(u))|^2 is minimised on a
// fine grid over the design box, and the interval of the first variable is the profile
// likelihood interval {u_1 : min_{u_2} chi^2 <= chi^2_min + Delta}, Delta = 3.84 for 95 %
// (Press et al., Numerical Recipes, 3rd ed., sec. 15.6.5).
#include <cstddef>
#include <vector>

#include <Eigen/Dense>

#include "calibrate/noise_model.hpp"

namespace scree::calibrate {

struct SurfaceFit {
  std::vector<double> optimum;                  // u* (one per design variable)
  double chi2_min = 0.0;                        // of the surface at u*
  double interval_lo = 0.0, interval_hi = 0.0;  // of the first variable
  bool at_edge = false;                         // u*_1 on the boundary of the design box
  double interval_scale = 1.0;                  // Birge ratio sqrt(chi2_min / dof) applied to the interval (1: none)
};

// design: m points of d (1 or 2) variables; means: m x n observable means at the points;
// lo/hi: the design box. measured: the observable vector; noise: its whitening.
SurfaceFit fit_response_surface(const std::vector<std::vector<double>>& design, const Eigen::MatrixXd& means,
                                const std::vector<double>& lo, const std::vector<double>& hi,
                                const Eigen::VectorXd& measured, const NoiseModel& noise, double delta_chi2 = 3.84,
                                std::size_t misfit_dof = 0);
// misfit_dof > 0: when chi2_min exceeds it, the interval is widened by the Birge ratio (the
// noise scaled so that chi2_min / dof = 1): the interval of a model that does not fit.

}  // namespace scree::calibrate
