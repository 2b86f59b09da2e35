#pragma once
// The flow front: the furthest grain still connected to the main mass.
//
// Grains are sorted by x; starting from the grain at which the cumulative mass reaches 50 %, we
// walk downstream and stop at the first gap along x larger than the gap tolerance (default:
// twice the largest grain diameter). The front is the last grain before that gap; grains beyond
// it are isolated runaway grains (the paper's "regimes of runny grains ... where only isolated
// grains present", §2.3 and the dashed lines of its Fig. 4) and do not count.
// Only gaps along x matter: a grain bouncing high above the deposit but within the tolerance in x
// still counts as connected.
#include <cstddef>
#include <optional>

#include "observables/grain_sample.hpp"
#include "observables/mass_along_x.hpp"

namespace scree {

struct Front {
  double front_x_m = 0.0;           // x of the last connected grain (m)
  std::size_t isolated_grains = 0;  // grains beyond the front
  double isolated_mass_kg = 0.0;    // their mass (kg)
  double gap_tolerance_m = 0.0;     // the tolerance used (m)
};

// Twice the largest grain diameter of the sample (m); 0 for an empty sample.
double default_gap_tolerance_m(const GrainSample& sample);

// Empty when the sample holds no mass. gap_tolerance_m: empty means the default; otherwise >= 0.
std::optional<Front> find_front(const MassAlongX& grains, std::optional<double> gap_tolerance_m = std::nullopt);
std::optional<Front> find_front(const GrainSample& sample, std::optional<double> gap_tolerance_m = std::nullopt);

// The front position alone (for time series): find_front(...)->front_x_m.
std::optional<double> front_position(const GrainSample& sample, std::optional<double> gap_tolerance_m = std::nullopt);

}  // namespace scree
