#pragma once
// A result document (schemas/result.schema.json) as the workflow's deposit curves: the x grid is
// deposit.bin_edges_m with 0 % at the first (left) edge, each cumulative curve sits at the right
// edges, and the runout is runout.front_x_m. The one conversion for the in-process DEM simulator
// and the server's job results.
//
// Percentages are of the mass the run released, not of what stayed: grains that left the channel
// (stats.lost_mass_kg, per species stats.lost_mass_by_species_kg) count as mass beyond its end, as
// a flume's weighing along the channel counts them, so a curve reaches only 100 % minus the lost
// share at the last edge and a quantile beyond it is censored there (observables_vector.hpp).
// A run that left nothing in the channel has no curves; its runout is then absent.
#include <nlohmann/json.hpp>

#include "calibrate/simulator.hpp"

namespace scree::calibrate {

// Throws std::runtime_error when the document is not a result (no deposit object).
DepositCurves deposit_curves_from_result(const nlohmann::json& result);

}  // namespace scree::calibrate
