#pragma once
// Job spec -> a ready simulation of the flume: materials and pair table (flow-flow, flow-base,
// flow-wall), the walls and fixed base, and the species' grains placed in the closed tank.
#include <cstdint>
#include <string>
#include <vector>

#include "flume/flume_builder.hpp"
#include "simulation/simulation.hpp"
#include "spec/job_spec.hpp"

namespace scree {

struct FlumeScenario {
  FlumeGeometry geometry;
  Simulation simulation;
  std::vector<std::string> species_names;
  std::size_t released_grains = 0;
  double released_mass_kg = 0.0;
  double fill_top_height_m = 0.0;  // top of the loose fill above the tank floor, before settling
};

// The contact parameters of one kind of contact (flow-flow, flow-base, flow-wall) as the pair
// table holds them (the repose test's table too).
InteractionParameters interaction_parameters(const InteractionSpec& s);

// Material ids: species k uses material k; the base uses species_count, walls species_count + 1.
RollingModel rolling_model_from(const std::string& name);
DampingModel damping_model_from(const std::string& name);
CoulombTest coulomb_test_from(const std::string& name);
HistoryFrame history_frame_from(const std::string& name);
Integrator integrator_from(const std::string& name);

// Builds everything from a validated spec (throws InvalidInput if the geometry or a species
// cannot be built, with pointers into the spec). With `particles`, those (moving and fixed, e.g.
// a settled state) replace the generated tank fill and the base spheres.
FlumeScenario build_flume_scenario(const JobSpec& spec, std::size_t parallel_min_items = 0,
                                   const std::vector<ParticleInit>* particles = nullptr);

// The flume of `spec` continuing the simulation of a snapshot taken from a scenario of the same
// spec (a checkpoint or a cached settled tank). Throws InvalidInput when it does not fit.
// released_grains and released_mass_kg count the snapshot's grains; fill_top_height_m is 0.
FlumeScenario build_flume_scenario_from_snapshot(const JobSpec& spec, SimulationSnapshot snapshot,
                                                 std::size_t parallel_min_items = 0);

}  // namespace scree
