#pragma once
// The setup shared by the DEM trials (dem_end_to_end_test.cpp, dem_confusion_test.cpp): the
// reduced flume of tests/support run for 1.5 s with 0.8 kg of grains, the weighing of its
// "measurement" and the workflow's options.
#include <gtest/gtest.h>

#include "calibrate/workflow.hpp"
#include "spec/job_spec_json.hpp"
#include "support/reduced_flume.hpp"
#include "synthetic_experiment.hpp"

namespace scree::calibrate::testing {

inline JobSpec dem_trial_flume() {
  ParseResult parsed = parse_job_spec(::scree::test::reduced_flume_spec(1.5, 0.8));
  EXPECT_TRUE(parsed.spec) << format_field_errors(parsed.errors);
  return *parsed.spec;
}

// 5 cm bins from -0.1 to 1.0 m, a 1 cm runout reading error; weighed as the simulated curves
// are, in percent of the released mass: renormalised to the mass on the grid, the "measurement"
// would sit above every simulated curve by the share that left the channel or lies beyond the
// grid, a misfit no candidate can close.
inline MeasurementNoise dem_trial_weighing() {
  MeasurementNoise weighing;
  weighing.bin_width_m = 0.05;
  weighing.grid_first_m = -0.1;
  weighing.grid_last_m = 1.0;
  weighing.runout_sd_m = 0.01;
  weighing.percent_of_released = true;
  return weighing;
}

// Cohesion is left out: on a flat base a sticky contact stops rolling grains much as rolling
// resistance does, and this reduced trial has too few observables to tell them apart (the
// confusion rows `cohesion` and `outside` measure what that does). 5 seeds:
// the critical values come from the calibrated null (noise_model.hpp), and with K seeds the
// estimated noise has K - 1 degrees of freedom; with 3 (an earlier version) a one-parameter
// statistic has the tail of F(1, 2) and the nested test's critical value was 31 against a chi2
// drop of 27 for rolling resistance: called drift.
inline WorkflowOptions dem_trial_options() {
  WorkflowOptions options;
  options.candidates = {"rolling_resistance", "released_mass", "base_friction"};
  options.seeds = 5;
  options.probe_multiples = {1.0, 3.0};
  options.design_levels = 4;
  options.existing_levels = 1;
  options.default_noise.quantile_m = 0.01;
  options.default_noise.runout_m = 0.02;
  options.threads = 1;
  return options;
}

}  // namespace scree::calibrate::testing
