#pragma once
// Job spec (scenario "repose") -> a ready simulation of the lifted-cylinder test: a circular plate
// (fixed spheres in triangular close packing, or one flat wall), a regular prism of flat walls
// standing on it, and the species' grains dropped loosely into the prism.
//
// Frame: z up, the plate's plane at z = 0 (base spheres' centres at d_b / 2, so their tops, the
// plate's surface, at d_b), the cylinder's axis on x = y = 0. The prism's faces reach from z = 0
// (no gap under them for a grain to leave through) to the plate's surface plus cylinder_height_m.
// Materials as the flume's (scenario/flume_scenario.hpp): species k -> material k, the plate
// species_count (contact.flow_base), the cylinder species_count + 1 (contact.flow_wall).
#include <cstddef>
#include <string>
#include <vector>

#include "simulation/simulation.hpp"
#include "spec/job_spec.hpp"

namespace scree::repose {

struct ReposeGeometry {
  double cylinder_diameter_m = 0.0;  // between opposite faces (the inscribed circle's diameter)
  double cylinder_height_m = 0.0;    // above the plate's surface
  std::size_t cylinder_sides = 0;
  double plate_diameter_m = 0.0;
  double plate_surface_m = 0.0;             // z of the plate's surface: base sphere tops, or 0 when flat
  double fill_top_m = 0.0;                  // loose fill's top above the plate's surface, before settling
  std::vector<std::size_t> cylinder_walls;  // indices of the prism's faces among the walls
};

struct ReposeScene {
  ReposeGeometry geometry;
  Simulation simulation;
  std::vector<std::string> species_names;
  std::size_t grains = 0;
  double grain_mass_kg = 0.0;
  double mean_diameter_m = 0.0;  // number mean of the generated grains
};

// The prism's faces: `sides` quads whose inscribed circle has diameter_m, from z_bottom_m to z_top_m.
std::vector<Wall> cylinder_walls(double diameter_m, std::size_t sides, double z_bottom_m, double z_top_m,
                                 std::uint16_t material);

// Fixed spheres of diameter_m in triangular close packing (rows along x, d sqrt(3)/2 apart, odd
// rows shifted by d/2, one sphere on the axis), centres at z = d/2, every sphere wholly inside the
// plate's circle.
std::vector<ParticleInit> plate_lattice(double plate_diameter_m, double diameter_m, std::uint16_t material,
                                        double density_kg_m3);

// Throws InvalidInput (pointers into the spec) when the grains cannot be placed: e.g. a loose fill
// taller than a given cylinder_height_m.
ReposeScene build_repose_scene(const JobSpec& spec, std::size_t parallel_min_items = 0);

}  // namespace scree::repose
