// to_json: the full job document, every default written out, in the layout of
// schemas/job.schema.json. A species' material appears only when it overrides the job's, its shape
// only for clumps.
#include "spec/job_spec_json.hpp"
#include "spec/job_spec_sections.hpp"
#include "spec/repose_json.hpp"

namespace scree {
namespace {

using nlohmann::json;

json material_json(const MaterialSpec& m) {
  return {{"youngs_modulus_pa", m.youngs_modulus_pa}, {"poisson_ratio", m.poisson_ratio}};
}

json interaction_json(const InteractionSpec& i) {
  return {{"friction", i.friction},
          {"rolling_friction", i.rolling_friction},
          {"restitution", i.restitution},
          {"cohesion_energy_density_j_m3", i.cohesion_energy_density_j_m3}};
}

json species_json(const SpeciesSpec& s) {
  json classes = json::array();
  for (const auto& c : s.sieve_classes) {
    classes.push_back({{"diameter_min_m", c.diameter_min_m},
                       {"diameter_max_m", c.diameter_max_m},
                       {"mass_fraction", c.mass_fraction}});
  }
  json out = {{"name", s.name},
              {"mass_kg", s.mass_kg},
              {"density_kg_m3", s.density_kg_m3},
              {"distribution", s.distribution},
              {"diameter_min_m", s.diameter_min_m},
              {"diameter_max_m", s.diameter_max_m},
              {"sieve_classes", std::move(classes)}};
  if (s.material) out["material"] = material_json(*s.material);
  if (s.shape) {
    if (!s.shape->clump.empty()) {
      out["shape"] = {{"clump", s.shape->clump}};
    } else {
      json spheres = json::array();
      for (const ClumpSphere& m : s.shape->spheres)
        spheres.push_back({{"center_m", m.center_m}, {"radius_m", m.radius_m}});
      out["shape"] = {{"spheres", std::move(spheres)}};
    }
  }
  return out;
}

json flume_json(const FlumeSpec& f) {
  json segments = json::array();
  for (const auto& s : f.segments) segments.push_back({{"length_m", s.length_m}, {"angle_deg", s.angle_deg}});
  json out = {{"width_m", f.width_m},
              {"side_wall_height_m", f.side_wall_height_m},
              {"segments", std::move(segments)},
              {"tank",
               {{"length_m", f.tank.length_m},
                {"wall_height_m", f.tank.wall_height_m},
                {"floor", f.tank.floor},
                {"gate_open_time_s", f.tank.gate_open_time_s}}},
              {"base", {{"kind", f.base.kind}, {"diameter_m", f.base.diameter_m}}}};
  // Only when there are meshes: the canonical form (and every hash of it) of a spec without them
  // stays what it was.
  if (!f.meshes.empty()) out["meshes"] = spec_json::meshes_json(f.meshes);
  // Likewise the walls' construction, only when it is not the planar default.
  if (f.walls != "planar") out["walls"] = f.walls;
  if (f.release) out["release"] = spec_json::release_json(*f.release);
  return out;
}

json at_rest_json(const AtRestSpec& a) {
  return {{"rule", a.rule},         {"max_speed_m_s", a.max_speed_m_s},
          {"quantile", a.quantile}, {"cap_speed_m_s", a.cap_speed_m_s},
          {"hold_s", a.hold_s},     {"min_time_s", a.min_time_s}};
}

json run_json(const RunSpec& r) {
  json j = {{"end_time_s", r.end_time_s},
            {"time_step_s", r.time_step_s},
            {"seed", r.seed},
            {"output_interval_s", r.output_interval_s},
            {"settle_max_time_s", r.settle_max_time_s},
            {"settle_at_rest", at_rest_json(r.settle_at_rest)},
            {"at_rest", at_rest_json(r.at_rest)},
            {"integrator", r.integrator}};
  // Written only when given (0: the integrator's own): the documents (and so the hashes of every
  // cache and run store) of the specs from before this field stay what they were.
  if (r.rayleigh_fraction > 0.0) j["rayleigh_fraction"] = r.rayleigh_fraction;
  return j;
}

// The document as for a flume job; spec_json::write_scenario_json adds "scenario" and, for a
// repose job, swaps the flume's sections for its own.
// hazard_fields is omitted when off, so the canonical text (the tank cache's and the calibration
// run store's key) of every spec without it is what it was before the fields existed.
json observables_json(const ObservablesSpec& o) {
  json doc = {{"deposit_bin_width_m", o.deposit_bin_width_m},
              {"segregation_bin_width_m", o.segregation_bin_width_m},
              {"stations_x_m", o.stations_x_m}};
  if (const auto& f = o.hazard_fields) {
    doc["hazard_fields"] = {{"cell_size_m", f->cell_size_m},
                            {"kernel_width_m", f->kernel_width_m},
                            {"packing_fraction", f->packing_fraction},
                            {"depth_threshold_m", f->depth_threshold_m}};
    if (f->extent_m) doc["hazard_fields"]["extent_m"] = *f->extent_m;
    if (f->crs) doc["hazard_fields"]["crs"] = {{"epsg", f->crs->epsg}, {"origin_m", f->crs->origin_m}};
  }
  return doc;
}

json sections_json(const JobSpec& spec) {
  json species = json::array();
  for (const auto& s : spec.species) species.push_back(species_json(s));
  return {{"name", spec.name},
          {"tags", spec.tags},
          {"species", std::move(species)},
          {"material", material_json(spec.material)},
          {"contact",
           {{"preset", spec.contact.preset},
            {"rolling_model", spec.contact.rolling_model},
            {"damping", spec.contact.damping},
            {"tangential_coulomb", spec.contact.tangential_coulomb},
            {"history_projection", spec.contact.history_projection},
            {"flow_flow", interaction_json(spec.contact.flow_flow)},
            {"flow_base", interaction_json(spec.contact.flow_base)},
            {"flow_wall", interaction_json(spec.contact.flow_wall)}}},
          {"flume", flume_json(spec.flume)},
          {"run", run_json(spec.run)},
          {"observables", observables_json(spec.observables)},
          {"air", {{"density_kg_m3", spec.air.density_kg_m3}, {"drag_coefficient", spec.air.drag_coefficient}}}};
}

}  // namespace

nlohmann::json to_json(const JobSpec& spec) {
  json doc = sections_json(spec);
  spec_json::write_scenario_json(spec, doc);
  return doc;
}

}  // namespace scree
