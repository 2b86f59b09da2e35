#include "calibrate/candidates.hpp"

namespace scree::calibrate {

JobSpec normalised_for_candidates(JobSpec spec) {
  if (spec.contact.rolling_model == "none") {
    spec.contact.rolling_model = "epsd2";
    spec.contact.flow_flow.rolling_friction = 0.0;
    spec.contact.flow_base.rolling_friction = 0.0;
    spec.contact.flow_wall.rolling_friction = 0.0;
  }
  return spec;
}

namespace {

double effective_rolling(const JobSpec& s, double mu_r) { return s.contact.rolling_model == "none" ? 0.0 : mu_r; }

}  // namespace

std::vector<Candidate> candidate_library() {
  std::vector<Candidate> c;
  c.push_back(
      {"rolling_resistance", "rolling friction of grain-grain contacts (contact.flow_flow.rolling_friction)", "", 0.0,
       0.0, 0.5, 0.1,
       [](const JobSpec& s, const JobSpec&) { return effective_rolling(s, s.contact.flow_flow.rolling_friction); },
       [](JobSpec& s, const JobSpec&, double v) { s.contact.flow_flow.rolling_friction = v; }});
  c.push_back(
      {"base_rolling_resistance", "rolling friction of grain-base contacts (contact.flow_base.rolling_friction)", "",
       0.0, 0.0, 0.5, 0.1,
       [](const JobSpec& s, const JobSpec&) { return effective_rolling(s, s.contact.flow_base.rolling_friction); },
       [](JobSpec& s, const JobSpec&, double v) { s.contact.flow_base.rolling_friction = v; }});
  c.push_back({"base_friction", "sliding friction of grain-base contacts (contact.flow_base.friction)", "", 0.0, 0.0,
               1.0, 0.04, [](const JobSpec& s, const JobSpec&) { return s.contact.flow_base.friction; },
               [](JobSpec& s, const JobSpec&, double v) { s.contact.flow_base.friction = v; }});
  c.push_back(
      {"base_roughness", "diameter of the fixed base spheres; 0 = a flat base (flume.base)", "m", 0.0, 0.0, 0.03, 0.003,
       [](const JobSpec& s, const JobSpec&) { return s.flume.base.kind == "flat" ? 0.0 : s.flume.base.diameter_m; },
       [](JobSpec& s, const JobSpec& ref, double v) {
         if (v <= 0.0) {
           s.flume.base.kind = "flat";
           s.flume.base.diameter_m = ref.flume.base.diameter_m;
         } else {
           s.flume.base.kind = "particles";
           s.flume.base.diameter_m = v;
         }
       }});
  c.push_back({"wall_friction", "sliding friction of grain-wall contacts (contact.flow_wall.friction)", "", 0.0, 0.0,
               1.0, 0.05, [](const JobSpec& s, const JobSpec&) { return s.contact.flow_wall.friction; },
               [](JobSpec& s, const JobSpec&, double v) { s.contact.flow_wall.friction = v; }});
  c.push_back({"restitution", "normal restitution of all three contact kinds (contact.*.restitution)", "", std::nullopt,
               0.05, 0.95, 0.1, [](const JobSpec& s, const JobSpec&) { return s.contact.flow_flow.restitution; },
               [](JobSpec& s, const JobSpec&, double v) {
                 s.contact.flow_flow.restitution = v;
                 s.contact.flow_base.restitution = v;
                 s.contact.flow_wall.restitution = v;
               }});
  c.push_back({"cohesion",
               "sjkr cohesion energy density of grain-grain and grain-base contacts "
               "(contact.flow_flow/flow_base.cohesion_energy_density_j_m3)",
               "J/m^3", 0.0, 0.0, 2e5, 1e4,
               [](const JobSpec& s, const JobSpec&) { return s.contact.flow_flow.cohesion_energy_density_j_m3; },
               [](JobSpec& s, const JobSpec&, double v) {
                 s.contact.flow_flow.cohesion_energy_density_j_m3 = v;
                 s.contact.flow_base.cohesion_energy_density_j_m3 = v;
               }});
  c.push_back({"air_drag", "density of still air dragging every grain (air.density_kg_m3; C_d from the spec)", "kg/m^3",
               0.0, 0.0, 1.3, 1.2, [](const JobSpec& s, const JobSpec&) { return s.air.density_kg_m3; },
               [](JobSpec& s, const JobSpec&, double v) { s.air.density_kg_m3 = v; }});
  c.push_back(
      {"released_mass", "factor on every species' released mass relative to the baseline spec (species[*].mass_kg)", "",
       1.0, 0.7, 1.3, 0.1,
       [](const JobSpec& s, const JobSpec& ref) {
         return ref.species.empty() || ref.species[0].mass_kg <= 0.0 ? 1.0
                                                                     : s.species[0].mass_kg / ref.species[0].mass_kg;
       },
       [](JobSpec& s, const JobSpec& ref, double v) {
         for (std::size_t k = 0; k < s.species.size() && k < ref.species.size(); ++k)
           s.species[k].mass_kg = ref.species[k].mass_kg * v;
       }});
  c.push_back({"gate_timing", "delay of the gate opening after the baseline's (flume.tank.gate_open_time_s)", "s", 0.0,
               0.0, 1.0, 0.2,
               [](const JobSpec& s, const JobSpec& ref) {
                 return s.flume.tank.gate_open_time_s - ref.flume.tank.gate_open_time_s;
               },
               [](JobSpec& s, const JobSpec& ref, double v) {
                 s.flume.tank.gate_open_time_s = ref.flume.tank.gate_open_time_s + v;
               }});
  return c;
}

}  // namespace scree::calibrate
