#pragma once
// What a job will cost, from its spec alone (no grain is generated): the number of moving grains
// and fixed base spheres, the time step and steps, the engine memory and the CPU time. The server
// refuses jobs over its limits with these figures (admission control) and derives each run's hard
// limits from them; `scree-sim validate` prints them.
//
//   grains of a species  N = m / (rho pi/6 E[d^3]),  "uniform" is uniform by number in d on
//                        [a, b], so E[d^3] = (b^4 - a^4) / (4 (b - a)); a sieve species sums
//                        this over its classes with their mass fractions;
//   fixed base spheres   A 2 / (sqrt(3) d^2): triangular close packing of diameter d over the
//                        bed area A = width x (tank floor + all segments);
//   time step            run.time_step_s, else 0.2 x the smallest Rayleigh time of a grain
//                        (integrate/stable_timestep.hpp) at the species' smallest diameter;
//   steps                (run.settle_max_time_s + run.end_time_s) / dt  (an upper bound: the run
//                        may stop early once the grains are at rest);
//   memory               bytes per moving grain x N + bytes per fixed sphere x N_base + a base,
//                        plus bytes per cell x the hazard grid's cells when it is asked for;
//   CPU time             N x steps / (moving-particle-steps per CPU-second).
// The per-grain figures are measurements (docs/performance.md, "Memory after round 4": 1559 B of
// engine memory per moving grain in the paper's dense tank, 264 B per particle); they are
// parameters so that an operator can refit them to a machine.
#include <string>

#include "spec/job_spec.hpp"

namespace scree {

struct JobCostModel {
  double bytes_per_moving_grain = 1559.0;        // B; grains, their contacts and neighbour lists
  double bytes_per_fixed_sphere = 264.0;         // B; base spheres are stored as particles
  double process_base_bytes = 64.0 * (1 << 20);  // B; program, libraries, result buffers
  double particle_steps_per_cpu_s = 5.0e6;       // moving-particle-steps per CPU-second
  // B per hazard-field cell: 13 doubles of state and frame buffers (observables/hazard_fields.hpp)
  // and the result's five fields as JSON text and values (about 100 B of text, 5 x 16 B of values).
  double bytes_per_field_cell = 400.0;
};

struct JobCostEstimate {
  // Expected count of moving spheres, what memory and time follow: grains, each clump (species
  // shape) counted with its member spheres (a double: a bad spec may ask for 1e11).
  double moving_grains = 0.0;
  double fixed_spheres = 0.0;  // base spheres
  double time_step_s = 0.0;
  double steps = 0.0;           // settling and flow, to the end time
  double particle_steps = 0.0;  // moving grains x steps
  double memory_bytes = 0.0;
  double cpu_s = 0.0;  // CPU-seconds at the model's throughput
  double cpu_hours() const { return cpu_s / 3600.0; }
  // JSON pointers to the field most responsible for each figure (the one that is furthest from a
  // lab-scale value: a grain size or a mass, an end time or a time step), so that a refusal can
  // point at what to change.
  std::string grains_pointer;
  std::string memory_pointer;
  std::string cpu_pointer;
};

// The spec must be valid (parse_job_spec's output).
JobCostEstimate estimate_job_cost(const JobSpec& spec, const JobCostModel& model = {});

// One line per figure, for people ("moving grains  1.2e+05 (/species/1/diameter_min_m)").
std::string describe(const JobCostEstimate& estimate);

}  // namespace scree
