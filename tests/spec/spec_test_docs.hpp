#pragma once
// Job documents shared by the spec tests.
#include <algorithm>
#include <string>

#include <nlohmann/json.hpp>

#include "spec/job_spec.hpp"
#include "spec/job_spec_json.hpp"

namespace scree::test {

// The smallest valid document: one uniform species, everything else default.
inline nlohmann::json minimal_doc() {
  return nlohmann::json::parse(R"({
    "species": [{"name": "small", "mass_kg": 60, "diameter_min_m": 0.01, "diameter_max_m": 0.02}]
  })");
}

// A spec that touches every field of the schema, with non-default values everywhere (a sieve
// species with a material override, tags, stations), so all schema paths appear in to_json.
inline JobSpec full_spec() {
  JobSpec spec;
  spec.name = "phi-66";
  spec.tags = {"paper", "mixture"};
  spec.flume.width_m = 0.3;
  spec.flume.side_wall_height_m = 0.4;
  spec.flume.segments = {{1.8, 35.0}, {2.5, 0.0}};
  spec.flume.tank = {0.6, 0.9, "horizontal", 0.25};
  spec.flume.base = {"flat", 0.012};
  spec.flume.walls = "mesh";
  spec.flume.release = ReleaseSpec{{{-1.2, -0.1}, {-0.9, -0.1}, {-0.9, 0.1}, {-1.2, 0.1}}};
  MeshSpec dam;
  dam.name = "dam";
  dam.role = "barrier";
  dam.vertices_m = {{1.0, -0.2, -0.01}, {1.0, 0.2, -0.01}, {1.0, 0.2, 0.3}, {1.0, -0.2, 0.3}};
  dam.triangles = {{0, 1, 2}, {0, 2, 3}};
  dam.contact = {0.4, 0.1, 0.3, 1000.0};
  dam.velocity_m_s = {0.0, 0.0, 0.5};
  dam.motion_start_s = 0.5;
  dam.motion_end_s = 1.0;
  dam.removal_time_s = 2.0;
  MeshSpec floor;  // first: the schema tests edit the first mesh's fields, a base needs a static one
  floor.name = "rough floor";
  floor.role = "terrain";
  floor.vertices_m = {{1.2, -0.15, 0.001}, {1.6, -0.15, 0.001}, {1.6, 0.15, 0.001}};
  floor.triangles = {{0, 1, 2}};
  floor.base_diameter_m = 0.01;
  spec.flume.meshes = {floor, dam};
  spec.material = {2e9, 0.3};
  SpeciesSpec large;
  large.name = "large";
  large.mass_kg = 40.0;
  large.density_kg_m3 = 2600.0;
  large.distribution = "sieve";
  large.sieve_classes = {{0.04, 0.05, 0.25}, {0.05, 0.06, 0.75}};
  large.diameter_min_m = 0.04;
  large.diameter_max_m = 0.06;
  large.material = MaterialSpec{5e8, 0.2};
  large.shape = GrainShapeSpec{"", {{{0.0, 0.0, 0.0}, 1.0}, {{1.2, 0.0, 0.0}, 0.7}}};
  SpeciesSpec small;
  small.name = "small_1";
  small.mass_kg = 20.0;
  small.diameter_min_m = 0.01;
  small.diameter_max_m = 0.02;
  small.shape = GrainShapeSpec{"angular", {}};
  spec.species = {large, small};
  spec.contact = {"scree",    "cdt",           "liggghts",       "spring_only",
                  "liggghts", {0.6, 0.1, 0.3}, {0.2, 0.15, 0.4}, {0.25, 0.05, 1.0}};
  spec.run.end_time_s = 7.5;
  spec.run.time_step_s = 1e-6;
  spec.run.seed = 18446744073709551615ULL;
  spec.run.output_interval_s = 0.1;
  spec.run.settle_max_time_s = 2.0;
  spec.run.at_rest = {"max_speed", 0.02, 0.95, 0.2, 0.3, 1.0};
  spec.run.settle_at_rest = {"speed_quantile", 0.005, 0.9, 0.0, 0.15, 0.1};
  spec.run.integrator = "velocity_verlet";
  spec.run.rayleigh_fraction = 0.3;  // written by to_json only when given
  spec.observables = {
      0.1,
      0.25,
      {-0.5, 0.0, 1.25},
      HazardFieldsSpec{
          0.05, 0.04, 0.55, 0.004, {{{-1.0, -0.2, 3.0, 0.2}}}, HazardFieldsSpec::Crs{32632, {{500000.0, 5200000.0}}}}};
  return spec;
}

// The smallest valid angle-of-repose document: one uniform species, everything else default.
inline nlohmann::json minimal_repose_doc() {
  return nlohmann::json::parse(R"({
    "scenario": "repose",
    "species": [{"name": "small", "mass_kg": 10, "diameter_min_m": 0.01, "diameter_max_m": 0.02}]
  })");
}

// A repose spec with non-default values in every field of its section, so the repose paths of the
// schema appear in to_json (the flume's sections are then absent).
inline JobSpec full_repose_spec() {
  const JobSpec flume = full_spec();
  JobSpec spec;
  spec.name = "repose-large";
  spec.tags = flume.tags;
  spec.scenario = "repose";
  spec.material = flume.material;
  spec.species = flume.species;
  spec.contact = flume.contact;
  spec.run = flume.run;
  spec.air = flume.air;
  spec.repose.cylinder_diameter_m = 0.5;
  spec.repose.cylinder_height_m = 0.6;
  spec.repose.cylinder_sides = 32;
  spec.repose.lift_speed_m_s = 0.05;
  spec.repose.plate_diameter_m = 1.6;
  spec.repose.base = {"flat", 0.02};
  spec.repose.fit = {12, 0.05, 0.2, 0.8};
  return spec;
}

inline bool has_error_at(const FieldErrors& errors, const std::string& pointer) {
  return std::any_of(errors.begin(), errors.end(), [&](const FieldError& e) { return e.pointer == pointer; });
}

}  // namespace scree::test
