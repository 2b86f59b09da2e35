#pragma once
// The series' whole-sample quantities from the simulation's diagnostics.
#include "observables/series_recorder.hpp"
#include "simulation/simulation.hpp"

namespace scree {

inline BulkState bulk_state(const Diagnostics& d) {
  return BulkState{d.kinetic_energy_mean_j(), d.coordination_moving(), d.coordination_all()};
}

}  // namespace scree
