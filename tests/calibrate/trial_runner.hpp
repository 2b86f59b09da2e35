#pragma once
// One hidden-effect trial on the stand-in: make "measured" data with an effect switched on (or a
// control), start the workflow without it, and score what it says.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "calibrate/standin_model.hpp"
#include "calibrate/workflow.hpp"
#include "synthetic_experiment.hpp"

namespace scree::calibrate::testing {

struct Trial {
  std::string hidden;  // candidate id switched on in the data; "" = none
  double value = 0.0;  // its value in the data
  std::string drift;   // existing candidate id changed by drift_factor; "" = none
  double drift_factor = 1.2;
  bool outside_effect = false;  // a sill at x = 0.8 m (not in the library)
  std::uint64_t index = 0;      // trial number: seeds and perturbations
  bool holdout = true;          // also predict a held-out mixture
};

struct TrialOutcome {
  CalibrationReport report;
  bool truth_named = false;  // named, or in the ambiguous pair
  bool wrong_named = false;  // named (confidently) without the truth
  bool value_in_interval = false;
  double holdout_reduction = 0.0;
};

inline JobSpec holdout_base() {
  JobSpec s = standin_base();
  s.name = "standin-holdout";
  s.species[0].mass_kg = 40.0;  // Phi_L = 67 %
  s.species[1].mass_kg = 20.0;
  return s;
}

inline MeasuredExperiment synthetic_data(const Trial& t, const JobSpec& base_in, std::uint64_t seed) {
  const std::vector<Candidate> lib = candidate_library();
  const JobSpec base = normalised_for_candidates(base_in);
  JobSpec truth = base;
  for (const Candidate& c : lib) {
    if (c.id == t.hidden) c.set(truth, base, t.value);
    if (c.id == t.drift) c.set(truth, base, c.get(base, base) * t.drift_factor);
  }
  Rng rng(seed * 31 + 5);
  const double mass_factor = 1.0 + rng.uniform(-0.03, 0.03);  // the released mass is never exact
  for (SpeciesSpec& s : truth.species) s.mass_kg *= mass_factor;
  truth.run.seed = seed;
  StandinOptions opt;
  if (t.outside_effect) opt.obstacle_x_m = 0.8;
  return weigh(standin_run(truth, opt), MeasurementNoise{}, seed, "trial " + std::to_string(t.index));
}

inline TrialOutcome run_trial(const Trial& t, WorkflowOptions options = {}) {
  const JobSpec base = standin_base();
  options.first_seed = 100000 + 1000 * t.index;
  options.validation_seed = 500000 + 1000 * t.index;
  const MeasuredExperiment measured = synthetic_data(t, base, 900000 + t.index);
  std::vector<HoldOut> holdouts;
  if (t.holdout) holdouts.push_back({synthetic_data(t, holdout_base(), 950000 + t.index), holdout_base()});
  TrialOutcome o;
  o.report = run_calibration(measured, base, standin_simulator(), options, holdouts);
  const CalibrationReport& r = o.report;
  const bool has_truth = std::find(r.effects.begin(), r.effects.end(), t.hidden) != r.effects.end();
  o.truth_named = !t.hidden.empty() && has_truth && (r.kind == VerdictKind::named || r.kind == VerdictKind::ambiguous);
  o.wrong_named = r.kind == VerdictKind::named && !has_truth;
  for (const CalibratedParameter& c : r.calibrated)
    if (c.id == t.hidden && c.interval_lo) o.value_in_interval = *c.interval_lo <= t.value && t.value <= *c.interval_hi;
  if (!r.holdouts.empty()) o.holdout_reduction = r.holdouts[0].w1_reduction;
  return o;
}

// The detectable size of a missing candidate, from a no-effect run: the smallest change whose
// signal the existing parameters cannot absorb, seen with about 50 % power (the report's
// identifiable_change). gap_only: the gap test's own detectable change instead (which an
// existing parameter may mimic: a re-tuning then explains it).
inline std::optional<double> detectable_change(const std::string& id, bool gap_only = false) {
  Trial t;
  t.holdout = false;
  const TrialOutcome o = run_trial(t);
  for (const CandidateRow& row : o.report.candidates)
    if (row.id == id) return gap_only ? row.detectable_change : row.identifiable_change;
  return std::nullopt;
}

// The exact (Clopper & Pearson 1934, Biometrika 26:404) two-sided confidence interval of a
// binomial rate from `successes` of `trials`: the p at which P(X >= x) resp. P(X <= x) is
// (1 - level)/2, found by bisection on the binomial tail (summed in log space).
inline double binomial_cdf(int x, int n, double p) {
  if (x < 0) return 0.0;
  if (x >= n) return 1.0;
  if (p <= 0.0) return 1.0;
  if (p >= 1.0) return 0.0;
  double sum = 0.0;
  for (int k = 0; k <= x; ++k)
    sum += std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) + k * std::log(p) +
                    (n - k) * std::log1p(-p));
  return std::min(1.0, sum);
}

inline std::pair<double, double> clopper_pearson(int successes, int trials, double level = 0.95) {
  const double tail = 0.5 * (1.0 - level);
  auto bisect = [](auto decreasing_in_p, double target) {  // the p with f(p) = target, f decreasing
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      (decreasing_in_p(mid) > target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  const double lower =
      successes == 0 ? 0.0 : bisect([&](double p) { return binomial_cdf(successes - 1, trials, p); }, 1.0 - tail);
  const double upper =
      successes == trials ? 1.0 : bisect([&](double p) { return binomial_cdf(successes, trials, p); }, tail);
  return {lower, upper};
}

}  // namespace scree::calibrate::testing
