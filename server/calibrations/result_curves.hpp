#pragma once
// A stored result document (schemas/result.schema.json) as the calibration workflow's deposit
// curves, exactly as calibrate::dem_simulator builds them from the engine's ResultDocument: the x
// grid is deposit.bin_edges_m with 0 % at the first (left) edge, each cumulative curve sits at
// the right edges, and the runout is runout.front_x_m (the first edge when there is no front).
#include <nlohmann/json.hpp>

#include "calibrate/simulator.hpp"

namespace scree::server {

// Throws std::runtime_error when the document has no usable deposit.
calibrate::DepositCurves deposit_curves_from_result(const nlohmann::json& result);

}  // namespace scree::server
