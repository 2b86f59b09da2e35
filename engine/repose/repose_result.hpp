#pragma once
// The result document of an angle-of-repose run (schemas/repose-result.schema.json; the method
// in docs/repose.md).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "observables/result_document.hpp"
#include "repose/heap_angle.hpp"
#include "repose/repose_scene.hpp"

namespace scree::repose {

// One row per output time from the start of the lift (t = 0).
struct ReposeSeries {
  std::vector<double> t_s;
  std::vector<double> kinetic_energy_mean_j;             // per moving grain (J)
  std::vector<double> coordination_number;               // grain-grain contacts per moving grain
  std::vector<double> coordination_number_all;           // including the plate and the cylinder
  std::vector<std::optional<double>> cylinder_bottom_m;  // lift of the cylinder's bottom (m); empty once removed
};

struct ReposeStats {
  std::size_t grains = 0;  // generated and placed in the cylinder
  double grain_mass_kg = 0.0;
  std::size_t grains_on_plate = 0;  // moving grains at the end
  std::size_t grains_lost = 0;      // removed after leaving the plate
  double lost_mass_kg = 0.0;
  std::size_t base_particles = 0;  // fixed spheres of the plate
  std::uint64_t steps = 0;
  double time_step_s = 0.0;
  double wall_s = 0.0;
  double particle_steps_per_s = 0.0;  // moving-particle steps per wall-clock second
  double settle_time_s = 0.0;         // simulated settling in the cylinder (s)
  bool settle_at_rest = false;        // settling met run.settle_at_rest (else settle_max_time_s)
  double lift_time_s = 0.0;           // from the start of the lift until the cylinder was removed (s)
  double simulated_time_s = 0.0;      // from the start of the lift to the end (s)
  int threads = 1;
  EndedBy ended_by = EndedBy::end_time;
  double final_quantile_speed_m_s = 0.0;
  double final_max_speed_m_s = 0.0;
  double final_kinetic_energy_mean_j = 0.0;
};

struct ReposeResult {
  HeapAngle angle;
  double mean_diameter_m = 0.0;  // number mean of the grains (the default bin width)
  ReposeGeometry geometry;       // the sizes the run used (derived ones filled in)
  ReposeSeries series;
  ReposeStats stats;
  std::vector<std::string> species_names;
  nlohmann::json spec;  // the validated job spec
  std::uint64_t seed = 0;
  std::string version;
};

// Absent values (an angle no sector could fit, a radius without a toe) are JSON null, never NaN.
nlohmann::json to_json(const ReposeResult& result);

}  // namespace scree::repose
