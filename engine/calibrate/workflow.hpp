#pragma once
// The discrepancy workflow (issue 6): find the gap between a simulation and a measured flume
// experiment, name the missing effect, add it, calibrate it, and show whether the gap shrank.
// The steps, their statistics and their sources are in docs/calibration.md; each step lives in
// its own file (observables_vector, noise_model, candidates, model_selection, response_surface,
// gap_metrics); this file only runs them in order.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "calibrate/candidates.hpp"
#include "calibrate/experiment.hpp"
#include "calibrate/gap_metrics.hpp"
#include "calibrate/joint_cases.hpp"
#include "calibrate/model_selection.hpp"
#include "calibrate/noise_model.hpp"
#include "calibrate/observables_vector.hpp"
#include "calibrate/simulator.hpp"

namespace scree::calibrate {

// Measurement noise assumed when the experiment has fewer than two repeats (flagged in the
// report): standard deviations of one measured value.
struct DefaultNoise {
  double quantile_m = 0.02;    // a deposit quantile (m): about a tenth of the 0.2 m weighing bins
  double runout_m = 0.05;      // the measured runout (m)
  double tail_percent = 1.0;   // the front-tail share (%)
  double share_percent = 1.0;  // a curve's share on the measuring grid (%), observed where its top levels are censored
};

struct WorkflowOptions {
  std::vector<std::string> candidates;   // candidate ids to consider; empty: the whole library
  std::size_t seeds = 6;                 // packing seeds of every simulated point
  std::uint64_t first_seed = 1001;       // seeds first_seed .. first_seed + seeds - 1 (common)
  std::uint64_t validation_seed = 9001;  // fresh seeds of the validation runs
  // Probe changes of a missing candidate, in probe steps: paired runs at each give its response
  // beyond the linear range (an existing parameter is probed at the first only).
  std::vector<double> probe_multiples = {1.0, 2.0, 4.0, 8.0, 16.0};
  std::size_t design_levels = 5;    // levels of the effect's parameter in the design
  std::size_t existing_levels = 3;  // levels of its most similar existing parameter (1: none)
  DefaultNoise default_noise;
  double level = 0.95;  // of the gap and fit tests
  int threads = 1;      // simulations run in parallel
  std::string command;  // the command that reproduces the run (provenance)
  // Called as each step starts its simulations: "baseline", "signatures", "calibration",
  // "validation", "holdouts". Empty: not called.
  std::function<void(const std::string& stage)> on_stage;
};

// Another mixture of the same setup, used only to check the calibrated model's prediction.
struct HoldOut {
  MeasuredExperiment experiment;
  JobSpec base;
};

struct CandidateRow {
  std::string id, unit, description;
  bool existing = false;  // active in the baseline: re-fitted, not named
  double base_value = 0.0;
  std::optional<double> off_value;
  double min_value = 0.0, max_value = 0.0, probe_step = 0.0;
  std::vector<double> signature;              // d(observable)/d(parameter), observable units per unit
  double signature_norm = 0.0;                // whitened, after removing the existing parameters' span
  std::optional<double> detectable_change;    // smallest change the gap test sees with 50 % power
  std::optional<double> identifiable_change;  // the same for the part the existing parameters cannot mimic
  double chi2 = 0.0, chi2_drop = 0.0, bic = 0.0, fitted_value = 0.0;
  bool admissible = false, fits = false;
  int rank = 0;  // 1 = best missing candidate; 0 for existing parameters
};

struct CalibratedParameter {
  std::string id, unit, role;  // role: "effect" or "existing"
  double base_value = 0.0, value = 0.0;
  std::optional<double> interval_lo, interval_hi;  // 95 % profile interval (response surface)
  bool at_design_edge = false;
};

struct CurveBand {
  std::vector<double> mean, low, high;  // on the measuring grid (%), low/high = mean -/+ sd
};

struct HoldOutResult {
  std::string name;
  GapMetrics before, after;
  bool shrank = false;
  double w1_reduction = 0.0;  // 1 - after/before of W1 (all)
};

// One of the rules a `named` verdict must pass (issue 15): whether it held, and why.
struct VerdictRule {
  std::string rule;  // "effect_off_value", "interval_covers_off_value", "range_bound", "validates", "gap_shrank",
                     // "beats_retuning"
  bool passed = true;
  std::string detail;  // the numbers it was decided on
};

// A joint fit's case in the report's provenance.
struct CaseProvenance {
  std::string label, experiment_name;
  nlohmann::json base_spec, calibrated_spec;  // calibrated_spec: its base with the calibrated values
};

struct CalibrationReport {
  double level = 0.95;  // of the tests and intervals (WorkflowOptions::level)
  VerdictKind kind = VerdictKind::no_discrepancy;
  std::vector<std::string> effects;
  std::string reason;
  std::vector<VerdictRule> rules;            // checked on every `named` candidate verdict
  std::vector<std::string> refused_effects;  // a name the rules refused (then not in `effects`)
  std::vector<CalibratedParameter> calibrated;
  ObservableLayout layout;
  Eigen::VectorXd measured, baseline_mean, after_mean, sigma, residual_whitened;
  std::string noise_source;
  bool noise_default_flagged = false;
  double shrinkage = 0.0;
  double chi2_before = 0.0, chi2_critical = 0.0, chi2_after = 0.0, chi2_after_critical = 0.0;
  bool gap = false;
  bool validated = false;  // the validation runs happened (a verdict with a calibration)
  std::vector<CandidateRow> candidates;
  struct Ambiguity {
    std::string first, second, observable;
    double cosine = 0.0, separation_sigma = 0.0;
    std::string note;
  };
  std::optional<Ambiguity> ambiguity;
  DepositCurves measured_curves;
  std::map<std::string, CurveBand> before_curves, after_curves;
  GapMetrics gap_before, gap_after;
  bool gap_shrank = false;
  double w1_reduction = 0.0;
  std::vector<HoldOutResult> holdouts;
  std::size_t simulations = 0;  // distinct runs
  std::vector<std::uint64_t> seeds, validation_seeds;
  std::string command, experiment_name;
  nlohmann::json base_spec, calibrated_spec;  // of the first case in a joint fit
  std::vector<CaseProvenance> cases;          // a joint fit's cases; empty for one experiment
};

// Throws InvalidInput ("/candidates/k": unknown id) and whatever the simulator throws.
CalibrationReport run_calibration(const MeasuredExperiment& experiment, const JobSpec& base, const Simulator& simulator,
                                  const WorkflowOptions& options, const std::vector<HoldOut>& holdouts = {});
// The same with a batch simulator (the server's job queue); options.threads is not used.
CalibrationReport run_calibration(const MeasuredExperiment& experiment, const JobSpec& base,
                                  const BatchSimulator& simulator, const WorkflowOptions& options,
                                  const std::vector<HoldOut>& holdouts = {});
// A joint fit over several experiments (joint_cases.hpp; one case: the single fit above).
// Also throws InvalidInput at "/cases/k/..." (check_joint_cases).
CalibrationReport run_calibration(const std::vector<CalibrationCase>& cases, const Simulator& simulator,
                                  const WorkflowOptions& options, const std::vector<HoldOut>& holdouts = {});
CalibrationReport run_calibration(const std::vector<CalibrationCase>& cases, const BatchSimulator& simulator,
                                  const WorkflowOptions& options, const std::vector<HoldOut>& holdouts = {});

}  // namespace scree::calibrate
