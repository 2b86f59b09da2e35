#include "repose/repose_scene.hpp"

#include <cmath>
#include <numbers>

#include "core/rng.hpp"
#include "flume/base_lattice.hpp"
#include "flume/grain_generator.hpp"
#include "flume/grain_shapes.hpp"
#include "flume/tank_filler.hpp"
#include "repose/repose_sizes.hpp"
#include "scenario/flume_scenario.hpp"

namespace scree::repose {
namespace {

// Density of the base spheres: they are fixed, so it never enters a contact (the moving grain's
// mass is the effective mass there); it only has to be valid.
constexpr double kBaseDensityKgM3 = 2650.0;

// The flume's layout of materials and pairs (scenario/flume_scenario.cpp), with the plate in the
// base's place and the cylinder in the walls'.
void materials_and_pairs(const JobSpec& spec, std::vector<Material>& materials,
                         std::vector<std::vector<InteractionParameters>>& table) {
  const std::size_t species_count = spec.species.size();
  for (const SpeciesSpec& s : spec.species) {
    const MaterialSpec& m = s.material ? *s.material : spec.material;
    materials.push_back({s.name, m.youngs_modulus_pa, m.poisson_ratio});
  }
  materials.push_back({"plate", spec.material.youngs_modulus_pa, spec.material.poisson_ratio});
  materials.push_back({"cylinder", spec.material.youngs_modulus_pa, spec.material.poisson_ratio});
  const std::size_t n = materials.size();
  table.assign(n, std::vector<InteractionParameters>(n, interaction_parameters(spec.contact.flow_flow)));
  for (std::size_t k = 0; k < species_count; ++k) {
    table[k][species_count] = table[species_count][k] = interaction_parameters(spec.contact.flow_base);
    table[k][species_count + 1] = table[species_count + 1][k] = interaction_parameters(spec.contact.flow_wall);
  }
}

SimulationSettings settings_from(const JobSpec& spec, std::size_t parallel_min_items) {
  SimulationSettings settings;
  settings.time_step_s = spec.run.time_step_s;
  settings.rayleigh_fraction = effective_rayleigh_fraction(spec.run);
  settings.rolling_model = rolling_model_from(spec.contact.rolling_model);
  settings.damping_model = damping_model_from(spec.contact.damping);
  settings.tangential_coulomb = coulomb_test_from(spec.contact.tangential_coulomb);
  settings.history_frame = history_frame_from(spec.contact.history_projection);
  settings.integrator = integrator_from(spec.run.integrator);
  settings.air_drag = {spec.air.density_kg_m3, spec.air.drag_coefficient};
  if (parallel_min_items > 0) settings.parallel_min_items = parallel_min_items;
  return settings;
}

}  // namespace

std::vector<Wall> cylinder_walls(double diameter_m, std::size_t sides, double z_bottom_m, double z_top_m,
                                 std::uint16_t material) {
  // Vertices on the circumscribed circle, so the faces' mid-lines touch the inscribed one.
  const double half_angle = std::numbers::pi / static_cast<double>(sides);
  const double vertex_radius_m = 0.5 * diameter_m / std::cos(half_angle);
  auto corner = [&](std::size_t k, double z) {
    const double phi = 2.0 * half_angle * static_cast<double>(k);
    return Vec3(vertex_radius_m * std::cos(phi), vertex_radius_m * std::sin(phi), z);
  };
  std::vector<Wall> walls;
  for (std::size_t k = 0; k < sides; ++k) {
    Wall w = Wall::quad(corner(k, z_bottom_m), corner(k + 1, z_bottom_m), corner(k + 1, z_top_m), corner(k, z_top_m),
                        material);
    w.name = "cylinder_" + std::to_string(k);
    walls.push_back(w);
  }
  return walls;
}

std::vector<ParticleInit> plate_lattice(double plate_diameter_m, double diameter_m, std::uint16_t material,
                                        double density_kg_m3) {
  const double d = diameter_m;
  const double reach_m = 0.5 * plate_diameter_m - 0.5 * d;  // centres at most this far from the axis
  const double row_spacing_m = d * std::sqrt(3.0) / 2.0;
  const int rows = static_cast<int>(std::floor(reach_m / row_spacing_m + 1e-9));
  const int columns = static_cast<int>(std::floor(reach_m / d + 1e-9)) + 1;
  std::vector<ParticleInit> out;
  for (int j = -rows; j <= rows; ++j) {
    const double y = j * row_spacing_m;
    const double shift = (j % 2 == 0) ? 0.0 : 0.5 * d;
    for (int i = -columns; i <= columns; ++i) {
      const double x = i * d + shift;
      if (x * x + y * y > reach_m * reach_m * (1.0 + 1e-12)) continue;
      out.push_back(base_sphere(Vec3(x, y, 0.5 * d), d, material, density_kg_m3));
    }
  }
  return out;
}

ReposeScene build_repose_scene(const JobSpec& spec, std::size_t parallel_min_items) {
  const ReposeSpec& rp = spec.repose;
  const auto plate_material = static_cast<std::uint16_t>(spec.species.size());
  const auto cylinder_material = static_cast<std::uint16_t>(spec.species.size() + 1);
  ReposeGeometry g;
  g.cylinder_diameter_m = cylinder_diameter_m(spec);
  g.cylinder_sides = static_cast<std::size_t>(rp.cylinder_sides);
  g.plate_diameter_m = plate_diameter_m(spec);
  const bool particle_plate = rp.base.kind == "particles";
  g.plate_surface_m = particle_plate ? rp.base.diameter_m : 0.0;

  // The grains, dropped into the square around the cylinder's circle, kept inside the circle.
  Rng rng(spec.run.seed);
  const GrainShapes shapes(spec.species);
  const std::vector<GeneratedGrain> grains = generate_grains(spec.species, rng, nullptr, shapes.volume_factors());
  // Clumps are placed as the spheres that enclose them, so that none overlaps another.
  const std::vector<GeneratedGrain> placed = shapes.any_clumps() ? shapes.enclosing(grains) : grains;
  const double radius_m = 0.5 * g.cylinder_diameter_m;
  TankRegion region;
  region.origin_m = Vec3(-radius_m, 0.0, 0.0);
  region.length_m = g.cylinder_diameter_m;
  region.width_m = g.cylinder_diameter_m;
  region.height_m = rp.cylinder_height_m;
  region.base_thickness_m = g.plate_surface_m;
  TankFillSettings fill;
  fill.footprint = [radius_m](double u_m, double c_m, double clearance_m) {
    const double x = u_m - radius_m, reach = radius_m - clearance_m;
    return reach > 0.0 && x * x + c_m * c_m <= reach * reach;
  };
  const std::vector<Vec3> positions = place_grains_in_region(placed, region, rng, nullptr, fill);
  g.fill_top_m = fill_top_height_m(positions, placed, region) - g.plate_surface_m;
  const double d_max = largest_grain_diameter_m(spec.species);
  if (rp.cylinder_height_m > 0.0 && g.fill_top_m > rp.cylinder_height_m)
    throw InvalidInput({{"/repose/cylinder_height_m",
                         "the loose fill of the species' mass reaches " + std::to_string(g.fill_top_m) +
                             " m above the plate: the cylinder must be at least that tall (or 0: automatic)"}});
  g.cylinder_height_m = rp.cylinder_height_m > 0.0 ? rp.cylinder_height_m : g.fill_top_m + d_max;

  std::vector<Material> materials;
  std::vector<std::vector<InteractionParameters>> table;
  materials_and_pairs(spec, materials, table);

  ParticleStore store;
  double mass_kg = 0.0, diameter_sum_m = 0.0;
  std::vector<RigidBodyInit> bodies = shapes.add_to_store(grains, positions, spec.species, rng, store, mass_kg);
  for (const GeneratedGrain& grain : grains) diameter_sum_m += grain.diameter_m;
  std::vector<Wall> walls;
  if (particle_plate) {
    for (const ParticleInit& b :
         plate_lattice(g.plate_diameter_m, rp.base.diameter_m, plate_material, kBaseDensityKgM3))
      store.add(b);
  } else {
    // One square wall under the plate's circle: a grain whose centre passes the circle is removed
    // by the run as fallen off, so the square's corners never hold one for long.
    const double half = 0.5 * g.plate_diameter_m;
    Wall plate = Wall::rectangle(Vec3(-half, -half, 0.0), Vec3(2.0 * half, 0.0, 0.0), Vec3(0.0, 2.0 * half, 0.0),
                                 plate_material);
    plate.name = "plate";
    walls.push_back(plate);
  }
  for (Wall& w : cylinder_walls(g.cylinder_diameter_m, g.cylinder_sides, 0.0, g.plate_surface_m + g.cylinder_height_m,
                                cylinder_material)) {
    g.cylinder_walls.push_back(walls.size());
    walls.push_back(std::move(w));
  }

  ReposeScene scene{std::move(g),
                    Simulation(settings_from(spec, parallel_min_items), std::move(materials), table, std::move(store),
                               std::move(walls)),
                    {},
                    grains.size(),
                    mass_kg,
                    grains.empty() ? 0.0 : diameter_sum_m / static_cast<double>(grains.size())};
  if (!bodies.empty()) scene.simulation.attach_rigid_bodies(std::move(bodies));
  for (const SpeciesSpec& s : spec.species) scene.species_names.push_back(s.name);
  return scene;
}

}  // namespace scree::repose
