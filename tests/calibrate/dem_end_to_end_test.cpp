// One end-to-end trial on the DEM flume (issue 6): "measured" data from a reduced flume with
// grain-grain rolling resistance switched on, weighed in bins with a weighing error; the workflow
// starts with rolling resistance off, must name it and shrink the W1 gap by at least half.
#include <gtest/gtest.h>

#include <iostream>

#include "calibrate/dem_simulator.hpp"
#include "calibrate/report_json.hpp"
#include "calibrate/workflow.hpp"
#include "spec/job_spec_json.hpp"
#include "support/reduced_flume.hpp"
#include "synthetic_experiment.hpp"

namespace scree::calibrate {
namespace {

// The reduced flume of tests/support, run for 1.5 s with 0.8 kg of grains.
JobSpec reduced_flume() {
  ParseResult parsed = parse_job_spec(::scree::test::reduced_flume_spec(1.5, 0.8));
  EXPECT_TRUE(parsed.spec) << format_field_errors(parsed.errors);
  return *parsed.spec;
}

TEST(DemEndToEnd, HiddenRollingResistanceIsNamedWithinItsIntervalAndTheW1GapHalves) {
  const JobSpec base = reduced_flume();
  const Simulator dem = dem_simulator();
  JobSpec truth = normalised_for_candidates(base);
  truth.contact.flow_flow.rolling_friction = 0.3;
  truth.run.seed = 777;
  testing::MeasurementNoise weighing;
  weighing.bin_width_m = 0.05;
  weighing.grid_first_m = -0.1;
  weighing.grid_last_m = 1.0;
  weighing.runout_sd_m = 0.01;
  // Weighed as the simulated curves are, in percent of the released mass: renormalised to the
  // mass on the grid, the "measurement" sits above every simulated curve by the share that left
  // the channel or lies beyond the grid, a misfit no candidate can close.
  weighing.percent_of_released = true;
  const DepositCurves truth_curves = dem(truth);
  std::cout << "truth: " << truth_curves.cumulative_percent.at("all").back() << " % of the released mass at x = "
            << truth_curves.x_m.back() << " m\n";
  const MeasuredExperiment measured = testing::weigh(truth_curves, weighing, 777, "reduced flume, hidden rolling");

  WorkflowOptions options;
  // Cohesion is left out: on a flat base a sticky contact stops rolling grains much as rolling
  // resistance does, and this reduced trial has too few observables to tell them apart.
  options.candidates = {"rolling_resistance", "released_mass", "base_friction"};
  // 5 seeds: the critical values come from the calibrated null (noise_model.hpp), and with K
  // seeds the estimated noise has K - 1 degrees of freedom; with 3 (the earlier version) a
  // one-parameter statistic has the tail of F(1, 2) and the nested test's critical value was 31
  // against a chi2 drop of 27 for rolling resistance: called drift.
  options.seeds = 5;
  options.probe_multiples = {1.0, 3.0};
  options.design_levels = 4;
  options.existing_levels = 1;
  options.default_noise.quantile_m = 0.01;
  options.default_noise.runout_m = 0.02;
  options.threads = 1;
  const CalibrationReport r = run_calibration(measured, base, dem, options);
  const nlohmann::json j = to_json(r);
  SCOPED_TRACE(j["verdict"].dump() + " gap " + j["gap_test"].dump() + " before " + j["gap_before"]["w1_m"].dump() +
               " after " + j["gap_after"]["w1_m"].dump());
  std::cout << "simulations: " << r.simulations << "\nverdict: " << j["verdict"].dump() << "\nW1 (all) before "
            << j["gap_before"]["w1_m"]["all"].dump() << " after " << j["gap_after"]["w1_m"]["all"].dump() << "\n"
            << "gap test: " << j["gap_test"].dump() << "\nvalidation: " << j["validation"].dump() << "\n";
  const nlohmann::json& o = j["observables"];
  for (std::size_t i = 0; i < o["names"].size(); ++i)
    std::cout << "observable " << o["names"][i].get<std::string>() << ": measured " << o["measured"][i].dump() << " baseline "
              << o["baseline_mean"][i].dump() << " calibrated " << o["calibrated_mean"][i].dump() << " sigma "
              << o["sigma"][i].dump() << "\n";
  for (const auto& c : j["candidates"])
    std::cout << "candidate " << c["id"].get<std::string>() << ": chi2 " << c["chi2"].dump() << " drop " << c["chi2_drop"].dump()
              << " fitted " << c["fitted_value"].dump() << " admissible " << c["admissible"].dump() << " fits "
              << c["fits"].dump() << "\n";
  // The validation judges the calibrated model against its own runs' spread (workflow.cpp,
  // validate): against the baseline's, whose fronts are censored at the grid's end, x95 sat at
  // 8 sigma and the right effect was `unexplained` (issue 15).
  ASSERT_EQ(r.kind, VerdictKind::named) << r.reason;
  ASSERT_EQ(r.effects, std::vector<std::string>{"rolling_resistance"});
  ASSERT_FALSE(r.calibrated.empty());
  EXPECT_EQ(r.calibrated.front().id, "rolling_resistance");
  ASSERT_TRUE(r.calibrated.front().interval_lo && r.calibrated.front().interval_hi);
  EXPECT_LE(*r.calibrated.front().interval_lo, 0.3);
  EXPECT_GE(*r.calibrated.front().interval_hi, 0.3);
  EXPECT_TRUE(r.gap_shrank);
  EXPECT_GE(r.w1_reduction, 0.5);
}

}  // namespace
}  // namespace scree::calibrate
