#pragma once
// The calibration resource as JSON (GET /v1/calibrations/{id}, list items) and its ETag.
#include <string>

#include <nlohmann/json.hpp>

#include "store/calibration_store.hpp"

namespace scree::server {

// `with_request`: include the stored (normalised) request: base spec, candidates, options.
nlohmann::json calibration_json(const CalibrationRow& row, bool with_request);
std::string calibration_etag(const CalibrationRow& row);

}  // namespace scree::server
