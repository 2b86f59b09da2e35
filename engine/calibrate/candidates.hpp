#pragma once
// The candidate library (issue 6, method step 4): each missing-effect candidate has an
// identifier fixed for scripts, an off value, a physical range, a probe step for its signature
// and a switch into the job spec. A candidate whose value in the baseline spec differs from its
// off value is an *existing* parameter of the model (re-fitted to test for calibration drift);
// the others are the missing effects the workflow can name.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "spec/job_spec.hpp"

namespace scree::calibrate {

struct Candidate {
  std::string id;                   // e.g. "rolling_resistance"
  std::string description;          // what it is and which spec fields it sets
  std::string unit;                 // of its parameter ("" = dimensionless)
  std::optional<double> off_value;  // value that switches the effect off; none: always existing
  double min_value = 0.0;           // physical range
  double max_value = 1.0;
  double probe_step = 0.1;  // parameter step of the paired signature simulations
  // The parameter's value in `spec` (effective: e.g. 0 for a rolling friction the rolling model
  // "none" ignores). `reference` is the baseline spec (setup errors are relative to it).
  std::function<double(const JobSpec& spec, const JobSpec& reference)> get;
  // Sets the parameter in `spec` (reference as above).
  std::function<void(JobSpec& spec, const JobSpec& reference, double value)> set;

  bool active_in(const JobSpec& spec) const { return !off_value || get(spec, spec) != *off_value; }
};

// All candidates, in the order of the issue: rolling_resistance, base_rolling_resistance,
// base_friction, base_roughness, wall_friction, restitution, cohesion, air_drag, released_mass,
// gate_timing.
std::vector<Candidate> candidate_library();

// A spec in which every candidate can be switched without touching the others: rolling model
// "none" becomes "epsd2" with all rolling frictions 0 (the same physics: a zero epsd2 torque).
JobSpec normalised_for_candidates(JobSpec spec);

}  // namespace scree::calibrate
