// One end-to-end trial on the DEM flume (issue 6): "measured" data from a reduced flume with
// grain-grain rolling resistance switched on, weighed in bins with a weighing error; the workflow
// starts with rolling resistance off, must name it and shrink the W1 gap by at least half.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <iostream>

#include "calibrate/dem_simulator.hpp"
#include "calibrate/report_json.hpp"
#include "calibrate/workflow.hpp"
#include "dem_trial_setup.hpp"
#include "spec/job_spec_json.hpp"

namespace scree::calibrate {
namespace {

TEST(DemEndToEnd, HiddenRollingResistanceIsNamedWithinItsIntervalAndTheW1GapHalves) {
  const JobSpec base = testing::dem_trial_flume();
  const Simulator dem = dem_simulator();
  JobSpec truth = normalised_for_candidates(base);
  truth.contact.flow_flow.rolling_friction = 0.3;
  // SCREE_DEM_TRUTH_SEED: another realisation of the measurement (the numbers in the comments below).
  const char* seed_env = std::getenv("SCREE_DEM_TRUTH_SEED");
  const std::uint64_t truth_seed = seed_env ? std::strtoull(seed_env, nullptr, 10) : 777;
  truth.run.seed = truth_seed;
  const testing::MeasurementNoise weighing = testing::dem_trial_weighing();
  const DepositCurves truth_curves = dem(truth);
  std::cout << "truth: " << truth_curves.cumulative_percent.at("all").back()
            << " % of the released mass at x = " << truth_curves.x_m.back() << " m\n";
  const MeasuredExperiment measured =
      testing::weigh(truth_curves, weighing, truth_seed, "reduced flume, hidden rolling");

  WorkflowOptions options = testing::dem_trial_options();
  options.seeds = 8;  // on the DEM eight or more are advised (docs/calibration.md)
  const CalibrationReport r = run_calibration(measured, base, dem, options);
  const nlohmann::json j = to_json(r);
  SCOPED_TRACE(j["verdict"].dump() + " gap " + j["gap_test"].dump() + " before " + j["gap_before"]["w1_m"].dump() +
               " after " + j["gap_after"]["w1_m"].dump());
  std::cout << "simulations: " << r.simulations << "\nverdict: " << j["verdict"].dump() << "\nW1 (all) before "
            << j["gap_before"]["w1_m"]["all"].dump() << " after " << j["gap_after"]["w1_m"]["all"].dump() << "\n"
            << "gap test: " << j["gap_test"].dump() << "\nvalidation: " << j["validation"].dump() << "\n";
  const nlohmann::json& o = j["observables"];
  for (std::size_t i = 0; i < o["names"].size(); ++i)
    std::cout << "observable " << o["names"][i].get<std::string>() << ": measured " << o["measured"][i].dump()
              << " baseline " << o["baseline_mean"][i].dump() << " calibrated " << o["calibrated_mean"][i].dump()
              << " sigma " << o["sigma"][i].dump() << "\n";
  for (const auto& c : j["candidates"])
    std::cout << "candidate " << c["id"].get<std::string>() << ": chi2 " << c["chi2"].dump() << " drop "
              << c["chi2_drop"].dump() << " fitted " << c["fitted_value"].dump() << " admissible "
              << c["admissible"].dump() << " fits " << c["fits"].dump() << "\n";
  // The validation judges the calibrated model against its own runs' spread (workflow.cpp,
  // validate): against the baseline's, whose fronts are censored at the grid's end, x95 sat at
  // 8 sigma and the right effect was `unexplained` (issue 15).
  ASSERT_EQ(r.kind, VerdictKind::named) << r.reason;
  ASSERT_EQ(r.effects, std::vector<std::string>{"rolling_resistance"});
  ASSERT_FALSE(r.calibrated.empty());
  EXPECT_EQ(r.calibrated.front().id, "rolling_resistance");
  // The truth within the 95 % interval. The trial's measurement holds 95 % of its mass only in the
  // grid's last bins and the baseline's runs not at all: x95 is censored and the layout observes
  // the share on the grid instead (observables_vector.hpp). With x95 observed at the grid's end
  // and a 1 cm default sigma, seeds 777-780 gave 0.200 [0.063, 0.252], `unexplained`, 0.456
  // [0.406, 0.499] and 0.432 [0.375, 0.478]; with the share and 8 seeds they give 0.230 [0.10,
  // 0.40], 0.266 [0.12, 0.48], 0.288 [0.16, 0.48] and 0.330 [0.16, 0.48], and 20 trials of the
  // confusion matrix's rolling row (5 seeds) named it in 17, every interval holding 0.3
  // (docs/calibration.md, "Censored levels").
  ASSERT_TRUE(r.calibrated.front().interval_lo && r.calibrated.front().interval_hi);
  EXPECT_LE(*r.calibrated.front().interval_lo, 0.3);
  EXPECT_GE(*r.calibrated.front().interval_hi, 0.3);
  EXPECT_LE(*r.calibrated.front().interval_lo, r.calibrated.front().value);
  EXPECT_GE(*r.calibrated.front().interval_hi, r.calibrated.front().value);
  EXPECT_TRUE(r.gap_shrank);
  EXPECT_GE(r.w1_reduction, 0.5);
}

}  // namespace
}  // namespace scree::calibrate
