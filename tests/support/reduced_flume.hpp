#pragma once
// The reduced DEM flume of the calibration tests: a few hundred grains of one species on a short
// flat-based flume that runs in about a second, rolling resistance off (the calibrations'
// baseline). The tests differ only in the run's end time and the released mass.
#include <nlohmann/json.hpp>

namespace scree::test {

// A job spec named "reduced-flume".
nlohmann::json reduced_flume_spec(double end_time_s = 1.2, double grain_mass_kg = 0.5);

}  // namespace scree::test
