// The workflow's error rates measured on the DEM itself (issue 15, item 4): trials on the reduced
// flume of tests/support (a few hundred grains, 1.5 s; about half a minute of one core per trial),
// each a "measurement" made by the DEM with its own packing seed and a weighing error, the
// workflow started from the base model. Rows (SCREE_DEM_ROWS, comma-separated, default all):
//   none      the measurement is the base model itself (negative control: no_discrepancy)
//   rolling   grain-grain rolling resistance 0.3 hidden (the base has it off): named
//   rolling2  the same at 0.15
//   drift     the base friction 20 % higher (an existing parameter: calibration_drift)
//   cohesion  grain-grain and grain-base cohesion 2e4 J/m^3 hidden, cohesion in the library: named
//   outside   the same cohesion hidden, the library without it (an effect outside the library:
//             any name is a wrong one; unexplained or drift are honest answers)
//   shape     the measurement made with angular clumps (four spheres, no rolling resistance), the
//             model with spheres, the library unchanged (issue 20): rolling resistance, shape's
//             stand-in, is the right name; unexplained is honest; any other name is wrong
// SCREE_DEM_TRIALS=N trials per row (skipped when unset); SCREE_DEM_FIRST=K the first trial index
// (default 0), so that two processes can share a row; SCREE_DEM_SEEDS=K the workflow's seeds per
// design point (default 5, dem_trial_setup.hpp); SCREE_DEM_DEBUG=1 also prints each trial's candidate
// scores and observables. Prints one line per trial and the table
// with exact 95 % intervals (Clopper-Pearson); docs/calibration.md has the numbers and command.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>

#include "calibrate/dem_simulator.hpp"
#include "calibrate/report_json.hpp"
#include "calibrate/workflow.hpp"
#include "dem_trial_setup.hpp"
#include "spec/job_spec_json.hpp"
#include "trial_runner.hpp"

namespace scree::calibrate {
namespace {

struct Row {
  std::string id, truth_effect, expected_kind;
  double rolling_friction = 0.0;
  double base_friction_factor = 1.0;
  double cohesion_j_m3 = 0.0;  // hidden sjkr cohesion energy density of grain-grain and grain-base contacts
  bool cohesion_in_library = false;
  std::uint64_t first_index = 0;  // trial k of this row is measured with seeds from first_index + k
  std::string clump_shape;        // the measurement's grains as this library clump ("" : spheres)
  double truth_value() const { return truth_effect == "cohesion" ? cohesion_j_m3 : rolling_friction; }
};

struct Outcome {
  std::string kind, effects, reason;
  std::string calibrated;  // "id value [lo, hi]" of each calibrated parameter
  double chi2_after = 0.0, chi2_after_critical = 0.0;
  bool truth_named = false, wrong_named = false, in_interval = false, shrank = false;
  double w1_before = 0.0, w1_after = 0.0;
};

Outcome run_trial(const JobSpec& base, const Row& row, std::uint64_t index) {
  JobSpec truth = normalised_for_candidates(base);
  truth.contact.flow_flow.rolling_friction = row.rolling_friction;
  truth.contact.flow_base.friction *= row.base_friction_factor;
  truth.contact.flow_flow.cohesion_energy_density_j_m3 = row.cohesion_j_m3;
  truth.contact.flow_base.cohesion_energy_density_j_m3 = row.cohesion_j_m3;
  if (!row.clump_shape.empty())
    for (SpeciesSpec& s : truth.species) s.shape = GrainShapeSpec{row.clump_shape, {}};
  truth.run.seed = 50000 + index;  // never a seed of the workflow's own runs (1001.., 9001..)
  const testing::MeasurementNoise weighing = testing::dem_trial_weighing();
  const Simulator dem = dem_simulator();
  const MeasuredExperiment measured = testing::weigh(dem(truth), weighing, 70000 + index, "DEM trial " + row.id);
  WorkflowOptions options = testing::dem_trial_options();
  if (row.cohesion_in_library) options.candidates.push_back("cohesion");
  if (const char* seeds = std::getenv("SCREE_DEM_SEEDS")) options.seeds = std::atoi(seeds);
  const CalibrationReport r = run_calibration(measured, base, dem, options);
  if (std::getenv("SCREE_DEM_DEBUG"))  // the screen's scores of every candidate, to read a verdict
    for (const CandidateRow& c : r.candidates)
      std::cout << "  candidate " << c.id << (c.existing ? " (existing)" : "") << ": chi2 " << c.chi2 << " drop "
                << c.chi2_drop << " bic " << c.bic << " value " << c.fitted_value << " admissible " << c.admissible
                << " fits " << c.fits << "\n";
  if (std::getenv("SCREE_DEM_DEBUG")) {  // the observables: measured, baseline, calibrated, sigma
    const nlohmann::json o = to_json(r)["observables"];
    for (std::size_t i = 0; i < o["names"].size(); ++i)
      std::cout << "  observable " << o["names"][i].get<std::string>() << ": measured " << o["measured"][i].dump()
                << " baseline " << o["baseline_mean"][i].dump() << " calibrated " << o["calibrated_mean"][i].dump()
                << " sigma " << o["sigma"][i].dump() << "\n";
  }
  Outcome o;
  o.kind = to_string(r.kind);
  o.reason = r.reason;
  o.chi2_after = r.chi2_after;
  o.chi2_after_critical = r.chi2_after_critical;
  for (const std::string& e : r.effects) o.effects += (o.effects.empty() ? "" : "+") + e;
  const bool names = r.kind == VerdictKind::named;
  const bool truth_in =
      !row.truth_effect.empty() && std::find(r.effects.begin(), r.effects.end(), row.truth_effect) != r.effects.end();
  o.truth_named = (names || r.kind == VerdictKind::ambiguous) && truth_in;
  o.wrong_named = names && !truth_in;
  // Shape has no value of its own to recover: the stand-in's calibrated value is only reported.
  if (o.truth_named && row.clump_shape.empty())
    for (const CalibratedParameter& cp : r.calibrated)
      if (cp.id == row.truth_effect && cp.interval_lo && cp.interval_hi)
        o.in_interval = *cp.interval_lo <= row.truth_value() && row.truth_value() <= *cp.interval_hi;
  for (const CalibratedParameter& cp : r.calibrated) {
    char buf[160];
    std::snprintf(buf, sizeof buf, " %s %.4g [%.4g, %.4g]", cp.id.c_str(), cp.value, cp.interval_lo.value_or(NAN),
                  cp.interval_hi.value_or(NAN));
    o.calibrated += buf;
  }
  o.shrank = r.gap_shrank;
  if (r.gap_before.w1_m.contains("all")) o.w1_before = r.gap_before.w1_m.at("all").mean;
  if (r.gap_after.w1_m.contains("all")) o.w1_after = r.gap_after.w1_m.at("all").mean;
  return o;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string rate(int x, int trials) {
  const auto [lo, hi] = testing::clopper_pearson(x, trials);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%d / %d = %.0f %% [%.0f, %.0f]", x, trials, 100.0 * x / std::max(trials, 1),
                100.0 * lo, 100.0 * hi);
  return buf;
}

TEST(DemCalibrationTrials, ConfusionMatrix) {
  const char* env = std::getenv("SCREE_DEM_TRIALS");
  if (env == nullptr) GTEST_SKIP() << "set SCREE_DEM_TRIALS=N to measure the workflow's error rates on the DEM";
  const int trials = std::atoi(env);
  const char* env_first = std::getenv("SCREE_DEM_FIRST");
  const std::uint64_t first = env_first ? std::strtoull(env_first, nullptr, 10) : 0;
  const char* env_rows = std::getenv("SCREE_DEM_ROWS");
  const std::vector<Row> all = {{"none", "", "no_discrepancy", 0.0, 1.0, 0.0, false, 0, ""},
                                {"rolling", "rolling_resistance", "named", 0.3, 1.0, 0.0, false, 1000, ""},
                                {"rolling2", "rolling_resistance", "named", 0.15, 1.0, 0.0, false, 2000, ""},
                                {"drift", "", "calibration_drift", 0.0, 1.2, 0.0, false, 3000, ""},
                                {"cohesion", "cohesion", "named", 0.0, 1.0, 2e4, true, 4000, ""},
                                {"outside", "", "unexplained", 0.0, 1.0, 2e4, false, 5000, ""},
                                {"shape", "rolling_resistance", "named", 0.0, 1.0, 0.0, false, 6000, "angular"}};
  const std::vector<std::string> wanted = split(env_rows ? env_rows : "none,rolling,rolling2,drift,cohesion,outside");
  const JobSpec base = testing::dem_trial_flume();
  std::cout
      << "| row | trials | expected verdict | expected | named (truth) | named (wrong) | ambiguous | unexplained | "
         "no_discrepancy | calibration_drift | value in 95 % interval | gap shrank | seconds |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::ostringstream table;
  for (const Row& row : all) {
    if (std::find(wanted.begin(), wanted.end(), row.id) == wanted.end()) continue;
    const auto t0 = std::chrono::steady_clock::now();
    std::map<std::string, int> kinds;
    int truth = 0, wrong = 0, interval = 0, shrank = 0;
    for (int k = 0; k < trials; ++k) {
      const std::uint64_t index = row.first_index + first + static_cast<std::uint64_t>(k);
      const Outcome o = run_trial(base, row, index);
      ++kinds[o.kind];
      truth += o.truth_named;
      wrong += o.wrong_named;
      interval += o.in_interval;
      shrank += o.shrank;
      std::cout << "trial " << row.id << " " << index << ": " << o.kind << (o.effects.empty() ? "" : " " + o.effects)
                << " W1 " << o.w1_before << " -> " << o.w1_after << " validation chi2 " << o.chi2_after << " (critical "
                << o.chi2_after_critical << ")" << (o.calibrated.empty() ? "" : ";" + o.calibrated)
                << (o.kind == row.expected_kind ? "" : ": " + o.reason) << "\n"
                << std::flush;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    auto n = [&](const char* k) { return kinds.contains(k) ? kinds.at(k) : 0; };
    table << "| " << row.id << " | " << trials << " | " << row.expected_kind << " | "
          << rate(n(row.expected_kind.c_str()), trials) << " | " << truth << " | " << wrong << " | " << n("ambiguous")
          << " | " << n("unexplained") << " | " << n("no_discrepancy") << " | " << n("calibration_drift") << " | "
          << interval << " | " << shrank << " | " << seconds << " |\n";
  }
  std::cout << table.str();
}

}  // namespace
}  // namespace scree::calibrate
