#include "scenario/settled_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "spec/json_fields.hpp"

namespace scree {

namespace {

using spec_json::Bounds;
using spec_json::child_pointer;
using spec_json::Need;
using spec_json::ObjectReader;

constexpr const char* kFormat = "scree-settled-state";
constexpr std::uint64_t kVersion = 1;

// The store keeps mass, not density. The density whose mass the store recomputes (ParticleStore::add:
// rho * 4/3 pi r^3) is bitwise the stored mass, searched within a few ulps of m / V.
double density_for_mass(double mass_kg, double radius_m) {
  auto mass_of = [radius_m](double rho) { return rho * 4.0 / 3.0 * std::numbers::pi * radius_m * radius_m * radius_m; };
  const double guess = mass_kg / (4.0 / 3.0 * std::numbers::pi * radius_m * radius_m * radius_m);
  double up = guess, down = guess;
  for (int k = 0; k < 8; ++k) {
    if (mass_of(up) == mass_kg) return up;
    if (mass_of(down) == mass_kg) return down;
    up = std::nextafter(up, std::numeric_limits<double>::infinity());
    down = std::nextafter(down, 0.0);
  }
  return guess;
}

nlohmann::json vec_json(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

// [x, y, z] of finite numbers, or an error at `pointer`.
bool read_vec(const nlohmann::json* j, const std::string& pointer, Vec3& out, FieldErrors& errors) {
  if (!j) return false;
  if (!j->is_array() || j->size() != 3) {
    errors.push_back({pointer, "must be an array of 3 numbers [x, y, z] (m)"});
    return false;
  }
  for (int k = 0; k < 3; ++k) {
    const nlohmann::json& c = (*j)[static_cast<std::size_t>(k)];
    if (!c.is_number() || !std::isfinite(c.get<double>())) {
      errors.push_back({child_pointer(pointer, static_cast<std::size_t>(k)), "must be a finite number"});
      return false;
    }
    out[k] = c.get<double>();
  }
  return true;
}

bool read_u16(ObjectReader& r, std::string_view key, std::uint16_t& out, Need need) {
  std::uint64_t v = out;
  if (!r.unsigned_integer(key, v, need)) return false;
  if (v > std::numeric_limits<std::uint16_t>::max()) {
    r.error(key, "must be an integer in [0, 65535]");
    return false;
  }
  out = static_cast<std::uint16_t>(v);
  return true;
}

bool read_bool(ObjectReader& r, std::string_view key, bool& out) {
  const nlohmann::json* j = r.child(key);
  if (!j) return true;
  if (!j->is_boolean()) {
    r.error(key, "must be true or false");
    return false;
  }
  out = j->get<bool>();
  return true;
}

SettledParticle read_particle(const nlohmann::json& j, const std::string& pointer, FieldErrors& errors) {
  SettledParticle p;
  ObjectReader r(&j, pointer, errors);
  r.number("x", p.position_m.x(), Bounds::any(), Need::required);
  r.number("y", p.position_m.y(), Bounds::any(), Need::required);
  r.number("z", p.position_m.z(), Bounds::any(), Need::required);
  r.number("r", p.radius_m, Bounds::positive(), Need::required);
  r.number("density", p.density_kg_m3, Bounds::positive(), Need::required);
  read_u16(r, "species", p.species, Need::required);
  read_u16(r, "material", p.material, Need::required);
  read_bool(r, "fixed", p.fixed);
  r.finish();
  return p;
}

SettledWall read_wall(const nlohmann::json& j, const std::string& pointer, FieldErrors& errors) {
  SettledWall w;
  ObjectReader r(&j, pointer, errors);
  r.string("name", w.name);
  if (const nlohmann::json* v = r.array("vertices", Need::required)) {
    if (v->size() < 3 || v->size() > 4) r.error("vertices", "must hold 3 or 4 vertices");
    for (std::size_t k = 0; k < v->size(); ++k) {
      Vec3 x = Vec3::Zero();
      if (read_vec(&(*v)[k], child_pointer(r.pointer_to("vertices"), k), x, errors)) w.vertices_m.push_back(x);
    }
  }
  read_u16(r, "material", w.material, Need::required);
  read_bool(r, "gate", w.gate);
  r.finish();
  return w;
}

}  // namespace

SettledState capture_settled_state(const FlumeScenario& scenario) {
  return capture_state(scenario.simulation, scenario.species_names, scenario.geometry.gate_walls);
}

namespace {

// A settled state holds spheres: the clumps of a run would come back as loose spheres.
constexpr const char* kNoClumpsInStates =
    "a settled state holds spheres only (its particles are independent grains): a run of clumps can neither write "
    "nor read one; use the checkpoints or the tank cache, which keep the clumps";

}  // namespace

SettledState capture_state(const Simulation& sim, const std::vector<std::string>& species_names,
                           const std::vector<std::size_t>& gate_walls) {
  if (!sim.rigid_bodies().empty()) throw InvalidInput(FieldErrors{{"/species", kNoClumpsInStates}});
  const ParticleStore& p = sim.particles();
  SettledState s;
  s.time_s = sim.time_s();
  s.time_step_s = sim.time_step_s();
  s.skin_m = sim.skin_m();
  s.gravity_m_s2 = sim.settings().gravity_m_s2;
  s.species_names = species_names;
  for (const Material& m : sim.pair_table().materials())
    s.materials.push_back({m.name, m.youngs_modulus_pa, m.poisson_ratio});
  s.particles.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius_m()[i];
    s.particles.push_back(
        {p.position_m()[i], r, density_for_mass(p.mass_kg()[i], r), p.species()[i], p.material()[i], p.is_fixed(i)});
  }
  for (std::size_t w = 0; w < sim.walls().size(); ++w) {
    if (!sim.wall_active(w)) continue;
    const Wall& wall = sim.walls()[w];
    SettledWall sw;
    sw.name = wall.name;
    for (std::size_t k = 0; k < wall.vertex_count(); ++k) sw.vertices_m.push_back(wall.vertex(k));
    sw.material = wall.material();
    sw.gate = std::find(gate_walls.begin(), gate_walls.end(), w) != gate_walls.end();
    s.walls.push_back(std::move(sw));
  }
  return s;
}

nlohmann::json to_json(const SettledState& s) {
  nlohmann::json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["time_s"] = s.time_s;
  j["time_step_s"] = s.time_step_s;
  j["skin_m"] = s.skin_m;
  j["gravity_m_s2"] = vec_json(s.gravity_m_s2);
  j["species_names"] = s.species_names;
  j["materials"] = nlohmann::json::array();
  for (const SettledMaterial& m : s.materials)
    j["materials"].push_back(
        {{"name", m.name}, {"youngs_modulus_pa", m.youngs_modulus_pa}, {"poisson_ratio", m.poisson_ratio}});
  nlohmann::json& particles = j["particles"] = nlohmann::json::array();
  for (const SettledParticle& p : s.particles)
    particles.push_back({{"x", p.position_m.x()},
                         {"y", p.position_m.y()},
                         {"z", p.position_m.z()},
                         {"r", p.radius_m},
                         {"density", p.density_kg_m3},
                         {"species", p.species},
                         {"material", p.material},
                         {"fixed", p.fixed}});
  nlohmann::json& walls = j["walls"] = nlohmann::json::array();
  for (const SettledWall& w : s.walls) {
    nlohmann::json v = nlohmann::json::array();
    for (const Vec3& x : w.vertices_m) v.push_back(vec_json(x));
    walls.push_back({{"name", w.name}, {"vertices", v}, {"material", w.material}, {"gate", w.gate}});
  }
  return j;
}

SettledStateParse parse_settled_state(const nlohmann::json& doc) {
  SettledStateParse out;
  FieldErrors& errors = out.errors;
  SettledState s;
  ObjectReader r(&doc, "", errors);
  std::string format;
  if (r.string("format", format, Need::required) && format != kFormat)
    r.error("format", std::string("must be \"") + kFormat + "\"");
  std::uint64_t version = 0;
  if (r.unsigned_integer("version", version, Need::required) && version != kVersion)
    r.error("version", "must be " + std::to_string(kVersion));
  r.number("time_s", s.time_s, Bounds::non_negative());
  r.number("time_step_s", s.time_step_s, Bounds::positive(), Need::required);
  r.number("skin_m", s.skin_m, Bounds::positive(), Need::required);
  read_vec(r.child("gravity_m_s2"), r.pointer_to("gravity_m_s2"), s.gravity_m_s2, errors);
  if (const nlohmann::json* names = r.array("species_names")) {
    for (std::size_t k = 0; k < names->size(); ++k) {
      if ((*names)[k].is_string())
        s.species_names.push_back((*names)[k].get<std::string>());
      else
        errors.push_back({child_pointer(r.pointer_to("species_names"), k), "must be a string"});
    }
  }
  if (const nlohmann::json* materials = r.array("materials")) {
    for (std::size_t k = 0; k < materials->size(); ++k) {
      SettledMaterial m;
      ObjectReader mr(&(*materials)[k], child_pointer(r.pointer_to("materials"), k), errors);
      mr.string("name", m.name);
      mr.number("youngs_modulus_pa", m.youngs_modulus_pa, Bounds::positive(), Need::required);
      mr.number("poisson_ratio", m.poisson_ratio, Bounds::any(), Need::required);
      mr.finish();
      s.materials.push_back(std::move(m));
    }
  }
  if (const nlohmann::json* particles = r.array("particles", Need::required)) {
    s.particles.reserve(particles->size());
    bool fixed_seen = false;
    for (std::size_t k = 0; k < particles->size(); ++k) {
      const std::string ptr = child_pointer(r.pointer_to("particles"), k);
      SettledParticle p = read_particle((*particles)[k], ptr, errors);
      if (!p.fixed && fixed_seen) {
        errors.push_back({ptr + "/fixed", "moving particles must come before the fixed ones"});
        break;
      }
      fixed_seen = fixed_seen || p.fixed;
      s.particles.push_back(p);
      if (errors.size() > 20) break;  // a broken file: the first problems are enough
    }
  }
  if (const nlohmann::json* walls = r.array("walls", Need::required))
    for (std::size_t k = 0; k < walls->size(); ++k)
      s.walls.push_back(read_wall((*walls)[k], child_pointer(r.pointer_to("walls"), k), errors));
  r.finish();
  if (errors.empty()) out.state = std::move(s);
  return out;
}

void write_settled_state_file(const std::string& path, const SettledState& state) {
  const std::string partial = path + ".partial";
  {
    std::ofstream out(partial);
    if (!out) throw std::runtime_error("cannot write " + partial);
    out << to_json(state).dump() << "\n";
    if (!out.flush()) throw std::runtime_error("writing " + partial + " failed");
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot move " + partial + " to " + path);
}

SettledState read_settled_state_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e309
    throw std::runtime_error(path + " is not JSON: " + e.what());
  }
  SettledStateParse parsed = parse_settled_state(doc);
  if (!parsed.state) throw InvalidInput(std::move(parsed.errors));
  return std::move(*parsed.state);
}

FlumeScenario build_flume_scenario_from_state(const JobSpec& spec, const SettledState& state,
                                              std::size_t parallel_min_items) {
  const std::size_t material_count = spec.species.size() + 2;  // species, base, walls
  FieldErrors errors;
  for (std::size_t k = 0; k < spec.species.size(); ++k)
    if (spec.species[k].shape) errors.push_back({"/species/" + std::to_string(k) + "/shape", kNoClumpsInStates});
  throw_if_any(errors);
  std::vector<ParticleInit> particles;
  particles.reserve(state.particles.size());
  for (std::size_t k = 0; k < state.particles.size(); ++k) {
    const SettledParticle& sp = state.particles[k];
    if (sp.material >= material_count) {
      errors.push_back({"/particles/" + std::to_string(k) + "/material",
                        "names no material of this job spec (" + std::to_string(material_count) + " defined)"});
      break;
    }
    ParticleInit p;
    p.position_m = sp.position_m;
    p.radius_m = sp.radius_m;
    p.density_kg_m3 = sp.density_kg_m3;
    p.material = sp.material;
    p.species = sp.species;
    p.fixed = sp.fixed;
    particles.push_back(p);
  }
  throw_if_any(std::move(errors));

  FlumeScenario sc = build_flume_scenario(spec, parallel_min_items, &particles);
  // The state must belong to this spec: the same walls (the flume geometry) ...
  const Simulation& sim = sc.simulation;
  if (state.walls.size() != sim.walls().size()) {
    errors.push_back({"/walls", "has " + std::to_string(state.walls.size()) + " walls; the job spec's flume has " +
                                    std::to_string(sim.walls().size())});
  } else {
    for (std::size_t w = 0; w < state.walls.size(); ++w) {
      const Wall& wall = sim.walls()[w];
      const SettledWall& sw = state.walls[w];
      bool same = sw.vertices_m.size() == wall.vertex_count() && sw.material == wall.material();
      for (std::size_t k = 0; same && k < sw.vertices_m.size(); ++k)
        same = (sw.vertices_m[k] - wall.vertex(k)).norm() <= 1e-9;
      if (!same)
        errors.push_back({"/walls/" + std::to_string(w), "differs from the job spec's wall " + wall.name +
                                                             " (the state was written for another flume)"});
    }
  }
  // ... and the same time step and skin (derived from the same particles and materials).
  auto differs = [](double a, double b) { return std::abs(a - b) > 1e-12 * std::abs(b); };
  if (differs(state.time_step_s, sim.time_step_s()))
    errors.push_back({"/time_step_s", "the state was written with time step " +
                                          spec_json::format_number(state.time_step_s) + " s; the job spec gives " +
                                          spec_json::format_number(sim.time_step_s()) +
                                          " s (run.integrator and run.rayleigh_fraction set the automatic step; "
                                          "run.time_step_s = " +
                                          spec_json::format_number(state.time_step_s) + " flows from this state)"});
  if (differs(state.skin_m, sim.skin_m()))
    errors.push_back({"/skin_m", "the state was written with skin " + spec_json::format_number(state.skin_m) +
                                     " m; the job spec gives " + spec_json::format_number(sim.skin_m()) + " m"});
  throw_if_any(std::move(errors));
  return sc;
}

}  // namespace scree
