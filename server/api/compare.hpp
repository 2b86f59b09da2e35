#pragma once
// The gap between a simulated deposit and a measured one. The simulated cumulative curves
// (values at the right bin edges, deposit.bin_edges_m[1..]) are interpolated linearly onto the
// experiment's x grid (deposit.x_m); outside the simulated grid the nearest end value is used.
// Per curve ("all" and each species both documents have):
//   rmse_percent: root-mean-square difference of the cumulative percentages on the grid;
//   l1_m: the L1 distance of the cumulative distribution functions, integral of |F_sim - F_exp| dx
//         over the grid (trapezoid rule), with F as fractions; for one-dimensional distributions
//         this is the Wasserstein-1 (earth mover's) distance [Vallender, Theory Probab. Appl. 18
//         (1974) 784-786], in metres.
// Both are computed by the calibration workflow's gap_metrics (engine/calibrate/gap_metrics.hpp).
// Runout error: simulated front_x_m minus the measured runout_m (m).
#include <vector>

#include <nlohmann/json.hpp>

namespace scree::server {

// Linear interpolation of (xs, ys) at x; xs increasing; clamped to the end values outside.
double interpolate_clamped(const std::vector<double>& xs, const std::vector<double>& ys, double x);

struct CurveGap {
  double rmse_percent = 0.0;
  double l1_m = 0.0;  // m
};

// Gap between a simulated curve (sim_x_m, sim_percent) and a measured one on exp_x_m.
CurveGap curve_gap(const std::vector<double>& sim_x_m, const std::vector<double>& sim_percent,
                   const std::vector<double>& exp_x_m, const std::vector<double>& exp_percent);

// The comparison document for a result document and an experiment document (both validated).
nlohmann::json compare_result(const nlohmann::json& result, const nlohmann::json& experiment);

}  // namespace scree::server
