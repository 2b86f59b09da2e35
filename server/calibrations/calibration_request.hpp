#pragma once
// The body of POST /v1/calibrations, checked and normalised. Fields (docs/api.md#calibrations):
// experiment_id (a stored experiment), base (a job spec), optional name, candidates (ids of the
// candidate library; default all), seeds (2..32, default 6), first_seed, validation_seed,
// probe_multiples, design_levels, existing_levels, default_noise {quantile_m, runout_m,
// tail_percent, share_percent}, holdouts [{experiment_id, base}] (held-out mixtures, predicted, never fitted) and
// joint [{experiment_id, base}] (further experiments of one joint fit, every candidate shared).
// Errors carry JSON pointers into the body (/base/... for the engine validator's own pointers).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibrate/workflow.hpp"
#include "core/field_error.hpp"

namespace scree::server {

// The stored experiment document of an id, or nullopt when there is none.
using ExperimentLookup = std::function<std::optional<nlohmann::json>(std::int64_t id)>;

struct CalibrationRequestParse {
  std::optional<nlohmann::json> normalised;  // every default written out; base as a canonical spec
  std::string experiment_name;
  FieldErrors errors;
};

CalibrationRequestParse parse_calibration_request(const nlohmann::json& body, const ExperimentLookup& experiments);

// What the runner gives run_calibration, rebuilt from a normalised request.
struct CalibrationInputs {
  calibrate::MeasuredExperiment experiment;
  JobSpec base;
  calibrate::WorkflowOptions options;
  std::vector<calibrate::HoldOut> holdouts;
  // A joint fit (calibrate/joint_cases.hpp): every case, the first being experiment and base,
  // labelled by the experiments' names; empty for a fit to one experiment.
  std::vector<calibrate::CalibrationCase> cases;
};
// Throws InvalidInput when the request no longer parses (an experiment that is gone).
CalibrationInputs calibration_inputs(const nlohmann::json& normalised, const ExperimentLookup& experiments);

}  // namespace scree::server
