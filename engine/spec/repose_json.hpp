#pragma once
// Internal to scree_spec: the "scenario" field and the "repose" section of the job document.
#include <nlohmann/json.hpp>

#include "core/field_error.hpp"
#include "spec/job_spec.hpp"
#include "spec/json_fields.hpp"

namespace scree::spec_json {

// Reads "scenario" and "repose" through the top-level reader (after the species, whose largest
// grain bounds the cylinder). Each scenario's sections are errors in the other: "repose" under
// "flume", "flume" and "observables" under "repose".
void parse_scenario(ObjectReader& top, JobSpec& spec, FieldErrors& errors);

// Writes "scenario" into to_json's document; for "repose" its section replaces the flume's
// ("flume", "observables"), which parse_scenario would reject.
void write_scenario_json(const JobSpec& spec, nlohmann::json& doc);

}  // namespace scree::spec_json
