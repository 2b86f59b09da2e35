#pragma once
// Hidden-effect data for the workflow's tests: "measured" deposits made by a simulator with an
// effect switched on, other seeds, a perturbed released mass, weighed in 0.2 m bins with a
// weighing error, and a noisy runout reading; and the baseline spec the workflow starts from.
#include <cmath>
#include <numbers>
#include <string>

#include "calibrate/experiment.hpp"
#include "calibrate/observables_vector.hpp"
#include "calibrate/simulator.hpp"
#include "core/rng.hpp"
#include "spec/job_spec.hpp"

namespace scree::calibrate::testing {

inline double normal(Rng& rng) {
  const double u1 = 1.0 - rng.uniform01(), u2 = rng.uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

struct MeasurementNoise {
  double bin_width_m = 0.2;
  double grid_first_m = 0.2, grid_last_m = 3.0;  // right edges of the weighing bins
  double weighing_relative = 0.02;               // sd of each bin's weighed mass, relative
  double runout_sd_m = 0.03;
  // Percent of the released mass (the lab knows what it released; grains that left or lie beyond
  // the grid count as mass beyond its last edge), as the simulated curves are
  // (calibrate/result_curves.hpp); false: percent of the mass weighed on the grid.
  bool percent_of_released = false;
};

// Weighs a simulated deposit the way the lab does: masses per bin on the measuring grid from the
// cumulative curves, each bin's mass off by a relative error, then cumulative percentages.
inline MeasuredExperiment weigh(const DepositCurves& sim, const MeasurementNoise& noise, std::uint64_t seed,
                                const std::string& name = "synthetic") {
  Rng rng(seed * 7919 + 3);
  MeasuredExperiment e;
  e.name = name;
  for (double x = noise.grid_first_m; x <= noise.grid_last_m + 1e-9; x += noise.bin_width_m) e.deposit.x_m.push_back(x);
  for (const auto& [curve, values] : sim.cumulative_percent) {
    const std::vector<double> at = resample(sim.x_m, values, e.deposit.x_m);
    std::vector<double> bins(at.size());
    double total = 0.0;
    for (std::size_t k = 0; k < at.size(); ++k) {
      bins[k] = std::max(0.0, (at[k] - (k ? at[k - 1] : 0.0)) * (1.0 + noise.weighing_relative * normal(rng)));
      total += bins[k];
    }
    std::vector<double> cum(at.size());
    double run = 0.0;
    for (std::size_t k = 0; k < at.size(); ++k) {
      run += bins[k];
      if (noise.percent_of_released)
        cum[k] = std::min(100.0, run);
      else
        cum[k] = total > 0.0 ? std::min(100.0, 100.0 * run / total) : 0.0;
    }
    e.deposit.cumulative_percent[curve] = cum;
  }
  e.runout_m = sim.runout_m.value_or(0.0) + noise.runout_sd_m * normal(rng);
  e.deposit.runout_m = e.runout_m;
  return e;
}

// The stand-in trials' baseline: the paper's flume and mixture (Phi_L = 33 %), rolling
// resistance off, a rough base of 10 mm spheres, fine simulated bins.
inline JobSpec standin_base() {
  JobSpec s;
  s.name = "standin-base";
  SpeciesSpec large;
  large.name = "large";
  large.mass_kg = 20.0;
  large.diameter_min_m = 0.03;
  large.diameter_max_m = 0.05;
  SpeciesSpec small;
  small.name = "small";
  small.mass_kg = 40.0;
  small.diameter_min_m = 0.01;
  small.diameter_max_m = 0.02;
  s.species = {large, small};
  s.contact.rolling_model = "none";
  s.observables.deposit_bin_width_m = 0.05;
  return s;
}

}  // namespace scree::calibrate::testing
