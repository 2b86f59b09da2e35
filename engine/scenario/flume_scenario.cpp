#include "scenario/flume_scenario.hpp"

#include <numbers>

#include "core/rng.hpp"
#include "flume/base_lattice.hpp"
#include "flume/grain_generator.hpp"
#include "flume/grain_shapes.hpp"
#include "flume/release_area.hpp"
#include "flume/tank_filler.hpp"
#include "geometry/mesh_base.hpp"
#include "geometry/mesh_walls.hpp"
#include "scenario/flow_outputs.hpp"

namespace scree {

RollingModel rolling_model_from(const std::string& name) {
  if (name == "cdt") return RollingModel::cdt;
  if (name == "epsd") return RollingModel::epsd;
  if (name == "epsd2") return RollingModel::epsd2;
  return RollingModel::none;
}

DampingModel damping_model_from(const std::string& name) {
  if (name == "exact_pull") return DampingModel::exact_pull;
  if (name == "liggghts") return DampingModel::liggghts;
  if (name == "liggghts_no_pull") return DampingModel::liggghts_no_pull;
  return DampingModel::exact_no_pull;
}

CoulombTest coulomb_test_from(const std::string& name) {
  return name == "spring_only" ? CoulombTest::spring_only : CoulombTest::spring_and_dashpot;
}

HistoryFrame history_frame_from(const std::string& name) {
  return name == "liggghts" ? HistoryFrame::liggghts : HistoryFrame::rotate;
}

Integrator integrator_from(const std::string& name) {
  if (name == "velocity_verlet") return Integrator::standard_verlet;
  if (name == "synchronized_implicit_damping") return Integrator::synchronized_implicit_damping;
  return Integrator::synchronized_verlet;
}

InteractionParameters interaction_parameters(const InteractionSpec& s) {
  InteractionParameters p;
  p.friction = s.friction;
  p.rolling_friction = s.rolling_friction;
  p.restitution = s.restitution;
  p.cohesion_energy_density_j_m3 = s.cohesion_energy_density_j_m3;
  return p;
}

namespace {

TriangleMesh triangle_mesh(const MeshSpec& spec) {
  TriangleMesh mesh;
  for (const auto& v : spec.vertices_m) mesh.vertices_m.emplace_back(v[0], v[1], v[2]);
  mesh.triangles = spec.triangles;
  return mesh;
}

// Grain-mesh contact of mesh k: contact.flow_wall with the mesh's own values where it gives them.
InteractionParameters mesh_interaction(const JobSpec& spec, std::size_t k) {
  const MeshContactSpec& c = spec.flume.meshes[k].contact;
  InteractionParameters p = interaction_parameters(spec.contact.flow_wall);
  p.friction = c.friction.value_or(p.friction);
  p.rolling_friction = c.rolling_friction.value_or(p.rolling_friction);
  p.restitution = c.restitution.value_or(p.restitution);
  p.cohesion_energy_density_j_m3 = c.cohesion_energy_density_j_m3.value_or(p.cohesion_energy_density_j_m3);
  return p;
}

// The ground under a release area: the static meshes of role terrain and, where the flume keeps
// its bed, the bed's points below the area's box (its kinks and its two ends there).
std::optional<GroundUnderArea> release_ground(const JobSpec& spec, const PlanPolygon& polygon,
                                              const FlumeProfile& profile) {
  std::vector<std::array<Vec3, 3>> triangles;
  for (const MeshSpec& m : spec.flume.meshes) {
    if (m.role != "terrain" || m.velocity_m_s != std::array<double, 3>{0.0, 0.0, 0.0}) continue;
    for (const auto& t : m.triangles) {
      std::array<Vec3, 3> tri;
      for (int k = 0; k < 3; ++k) tri[k] = Vec3(m.vertices_m[t[k]][0], m.vertices_m[t[k]][1], m.vertices_m[t[k]][2]);
      triangles.push_back(tri);
    }
  }
  std::vector<Vec3> bed;
  if (spec.flume.walls != "none") {
    double x_lo = polygon[0][0], x_hi = polygon[0][0];
    for (const PlanPoint& p : polygon) x_lo = std::min(x_lo, p[0]), x_hi = std::max(x_hi, p[0]);
    bed.push_back(profile.bed_point(channel_x_below(profile, x_lo)));
    bed.push_back(profile.bed_point(channel_x_below(profile, x_hi)));
    for (int seg = 0; seg < profile.segment_count(); ++seg)
      if (const Vec3 p = profile.segment_start_m(seg); p.x() > x_lo && p.x() < x_hi) bed.push_back(p);
  }
  return ground_under(polygon, triangles, bed);
}

// The release area of spec.flume.release over its ground, its fence of wall_material.
ReleaseArea release_area_of(const JobSpec& spec, const FlumeProfile& profile, std::uint16_t wall_material) {
  const PlanPolygon& polygon = spec.flume.release->polygon_m;
  const std::optional<GroundUnderArea> ground = release_ground(spec, polygon, profile);
  if (!ground)
    throw InvalidInput(
        FieldErrors{{"/flume/release",
                     "nothing lies under the release area: put a static mesh of role terrain under it, or keep "
                     "the flume's bed (walls planar or mesh)"}});
  double solid_volume_m3 = 0.0, d_max_m = 0.0, base_m = 0.0;
  for (const SpeciesSpec& sp : spec.species) {
    solid_volume_m3 += sp.mass_kg / sp.density_kg_m3;
    d_max_m = std::max(d_max_m, sp.diameter_max_m);
    for (const SieveClass& c : sp.sieve_classes) d_max_m = std::max(d_max_m, c.diameter_max_m);
  }
  if (spec.flume.walls != "none" && spec.flume.base.kind == "particles") base_m = spec.flume.base.diameter_m;
  for (const MeshSpec& m : spec.flume.meshes)
    if (m.role == "terrain" && m.base_diameter_m) base_m = std::max(base_m, *m.base_diameter_m);
  return build_release_area(polygon, *ground, base_m,
                            release_fence_height_m(polygon, *ground, solid_volume_m3, d_max_m), wall_material);
}

// What a spec makes of the model, whatever the particles: materials, the contact table, the
// simulation settings and the flume's geometry.
struct ScenarioModel {
  std::vector<Material> materials;
  std::vector<std::vector<InteractionParameters>> table;
  SimulationSettings settings;
  FlumeGeometry geometry;
};

ScenarioModel scenario_model(const JobSpec& spec, std::size_t parallel_min_items) {
  const std::size_t species_count = spec.species.size();
  const auto base_material = static_cast<std::uint16_t>(species_count);
  const auto wall_material = static_cast<std::uint16_t>(species_count + 1);
  FlumeGeometry geometry = build_flume(spec.flume, base_material, wall_material);
  // Mesh k: material wall_material + 1 + k, surface k (geometry/mesh_walls.hpp).
  geometry.mesh_first_wall = {geometry.walls.size()};
  for (std::size_t k = 0; k < spec.flume.meshes.size(); ++k) {
    append_mesh_walls(triangle_mesh(spec.flume.meshes[k]), static_cast<std::uint16_t>(wall_material + 1 + k),
                      static_cast<std::uint32_t>(k), spec.flume.meshes[k].name, geometry.walls);
    geometry.mesh_first_wall.push_back(geometry.walls.size());
    // Its rough base, fixed spheres of the flume's base material (geometry/mesh_base.hpp).
    if (const auto d = spec.flume.meshes[k].base_diameter_m)
      for (const Vec3& centre : mesh_base_centres(triangle_mesh(spec.flume.meshes[k]), *d))
        geometry.base_particles.push_back(base_sphere(centre, *d, base_material, kBaseDensityKgM3));
  }
  // A release area: the grains fill its prism, its fence is the gate (flume/release_area.hpp).
  if (spec.flume.release) {
    ReleaseArea area = release_area_of(spec, geometry.profile, wall_material);
    geometry.tank = area.region;
    for (Wall& w : area.fence) {
      geometry.gate_walls.push_back(geometry.walls.size());
      geometry.walls.push_back(std::move(w));
    }
    area.fence.clear();
    geometry.release = std::move(area);
  }
  // The gate is opened by the run (after settling), not by the clock.
  for (const std::size_t g : geometry.gate_walls)
    geometry.walls[g].removal_time_s = std::numeric_limits<double>::infinity();
  ScenarioModel m{{}, {}, {}, std::move(geometry)};
  for (const SpeciesSpec& s : spec.species) {
    const MaterialSpec& e = s.material ? *s.material : spec.material;
    m.materials.push_back({s.name, e.youngs_modulus_pa, e.poisson_ratio});
  }
  m.materials.push_back({"base", spec.material.youngs_modulus_pa, spec.material.poisson_ratio});
  m.materials.push_back({"wall", spec.material.youngs_modulus_pa, spec.material.poisson_ratio});
  for (const MeshSpec& mesh : spec.flume.meshes)
    m.materials.push_back({"mesh " + mesh.name, spec.material.youngs_modulus_pa, spec.material.poisson_ratio});

  const std::size_t n_materials = m.materials.size();
  m.table.assign(n_materials, std::vector<InteractionParameters>(n_materials));
  for (std::size_t a = 0; a < n_materials; ++a) {
    for (std::size_t b = 0; b < n_materials; ++b) {
      const bool a_flow = a < species_count, b_flow = b < species_count;
      if (a_flow && b_flow)
        m.table[a][b] = interaction_parameters(spec.contact.flow_flow);
      else if ((a_flow && b == base_material) || (b_flow && a == base_material))
        m.table[a][b] = interaction_parameters(spec.contact.flow_base);
      else if ((a_flow && b == wall_material) || (b_flow && a == wall_material))
        m.table[a][b] = interaction_parameters(spec.contact.flow_wall);
      else if ((a_flow && b > wall_material) || (b_flow && a > wall_material))
        m.table[a][b] = mesh_interaction(spec, (a_flow ? b : a) - wall_material - 1);
      else
        m.table[a][b] = interaction_parameters(spec.contact.flow_flow);  // base-wall, base-base: never evaluated
    }
  }

  m.settings.time_step_s = spec.run.time_step_s;
  m.settings.rayleigh_fraction = effective_rayleigh_fraction(spec.run);
  m.settings.rolling_model = rolling_model_from(spec.contact.rolling_model);
  m.settings.damping_model = damping_model_from(spec.contact.damping);
  m.settings.tangential_coulomb = coulomb_test_from(spec.contact.tangential_coulomb);
  m.settings.history_frame = history_frame_from(spec.contact.history_projection);
  m.settings.integrator = integrator_from(spec.run.integrator);
  m.settings.air_drag = {spec.air.density_kg_m3, spec.air.drag_coefficient};
  if (parallel_min_items > 0) m.settings.parallel_min_items = parallel_min_items;
  return m;
}

}  // namespace

FlumeScenario build_flume_scenario(const JobSpec& spec, std::size_t parallel_min_items,
                                   const std::vector<ParticleInit>* particles) {
  ScenarioModel model = scenario_model(spec, parallel_min_items);
  FlumeGeometry& geometry = model.geometry;

  ParticleStore store;
  double released_mass_kg = 0.0;
  std::size_t released_grains = 0;
  double fill_top = 0.0;
  std::vector<RigidBodyInit> bodies;
  if (particles) {
    for (const ParticleInit& p : *particles) {
      store.add(p);
      if (p.fixed) continue;
      ++released_grains;
      released_mass_kg += sphere_mass_kg(2.0 * p.radius_m, p.density_kg_m3);
    }
  } else {
    Rng rng(spec.run.seed);
    const GrainShapes shapes(spec.species);
    const std::vector<GeneratedGrain> grains = generate_grains(spec.species, rng, nullptr, shapes.volume_factors());
    // Clumps are placed as the spheres that enclose them, so that none overlaps another.
    const std::vector<GeneratedGrain> placed = shapes.any_clumps() ? shapes.enclosing(grains) : grains;
    std::vector<Vec3> positions;
    if (geometry.release) {
      TankFillSettings fill;
      const ReleaseArea& area = *geometry.release;
      fill.footprint = [&area](double u, double c, double clearance) { return area.allows(u, c, clearance); };
      positions = place_grains_in_region(placed, geometry.tank, rng, nullptr, fill);
      if (const double top = fill_top_height_m(positions, placed, geometry.tank); top > geometry.tank.height_m)
        throw InvalidInput(
            FieldErrors{{"/flume/release", "the loose fill rises " + std::to_string(top) +
                                               " m above the release area's floor, over its fence: the area is "
                                               "too small for the species' masses"}});
    } else {
      positions = place_grains(placed, geometry.tank, geometry.profile, rng);
    }
    bodies = shapes.add_to_store(grains, positions, spec.species, rng, store, released_mass_kg);
    for (const ParticleInit& b : geometry.base_particles) store.add(b);
    released_grains = grains.size();
    fill_top = fill_top_height_m(positions, placed, geometry.tank);
  }

  std::vector<Wall> walls = geometry.walls;
  FlumeScenario scenario{
      std::move(geometry),
      Simulation(model.settings, std::move(model.materials), model.table, std::move(store), std::move(walls)),
      {},
      released_grains,
      released_mass_kg,
      fill_top};
  if (!bodies.empty()) scenario.simulation.attach_rigid_bodies(std::move(bodies));
  for (const SpeciesSpec& s : spec.species) scenario.species_names.push_back(s.name);
  return scenario;
}

FlumeScenario build_flume_scenario_from_snapshot(const JobSpec& spec, SimulationSnapshot snapshot,
                                                 std::size_t parallel_min_items) {
  ScenarioModel model = scenario_model(spec, parallel_min_items);
  // A member's mass is its share of its clump's, so the sum over particles is the grains' mass.
  const std::size_t particles = snapshot.particles.moving_count;
  const std::size_t grains = particles - snapshot.bodies.member_id.size() + snapshot.bodies.size();
  double mass_kg = 0.0;
  for (std::size_t i = 0; i < particles; ++i) mass_kg += snapshot.particles.mass_kg[i];
  std::vector<Wall> walls = model.geometry.walls;
  FlumeScenario scenario{
      std::move(model.geometry),
      Simulation(model.settings, std::move(model.materials), model.table, std::move(snapshot), std::move(walls)),
      {},
      grains,
      mass_kg,
      0.0};
  for (const SpeciesSpec& s : spec.species) scenario.species_names.push_back(s.name);
  return scenario;
}

}  // namespace scree
