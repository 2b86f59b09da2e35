// parse_job_spec: the top level of the job document and its small sections (material, contact,
// run, observables); species and flume live in their own files.
#include <cmath>
#include <string>

#include "core/map_crs.hpp"
#include "integrate/rayleigh_time.hpp"
#include "spec/job_spec_json.hpp"
#include "spec/job_spec_sections.hpp"
#include "spec/json_fields.hpp"
#include "spec/model_preset.hpp"
#include "spec/repose_json.hpp"

namespace scree {
namespace spec_json {

const Bounds kPoissonRatio{Bounds::Edge::exclusive, -1.0, Bounds::Edge::exclusive, 0.5};  // (-1, 0.5)
const Bounds kRestitution{Bounds::Edge::exclusive, 0.0, Bounds::Edge::inclusive, 1.0};    // (0, 1]

bool parse_material(const nlohmann::json* value, const std::string& pointer, MaterialSpec& material,
                    FieldErrors& errors) {
  ObjectReader r(value, pointer, errors);
  const bool modulus_ok = r.number("youngs_modulus_pa", material.youngs_modulus_pa, Bounds::positive());
  const bool poisson_ok = r.number("poisson_ratio", material.poisson_ratio, kPoissonRatio);
  const std::size_t errors_before = errors.size();
  r.finish();
  return r.usable() && modulus_ok && poisson_ok && errors.size() == errors_before;
}

void parse_interaction(const nlohmann::json* value, const std::string& pointer, InteractionSpec& interaction,
                       FieldErrors& errors) {
  ObjectReader r(value, pointer, errors);
  r.number("friction", interaction.friction, Bounds::non_negative());
  r.number("rolling_friction", interaction.rolling_friction, Bounds::non_negative());
  r.number("restitution", interaction.restitution, kRestitution);
  r.number("cohesion_energy_density_j_m3", interaction.cohesion_energy_density_j_m3, Bounds::non_negative());
  r.finish();
}

namespace {

void parse_contact(const nlohmann::json* value, ContactSpec& contact, FieldErrors& errors) {
  ObjectReader r(value, "/contact", errors);
  if (!r.usable()) return;
  r.choice("preset", contact.preset, {"scree", "liggghts-3.8"});
  r.choice("rolling_model", contact.rolling_model, {"none", "cdt", "epsd", "epsd2"});
  r.choice("damping", contact.damping, {"exact_no_pull", "exact_pull", "liggghts", "liggghts_no_pull"});
  r.choice("tangential_coulomb", contact.tangential_coulomb, {"spring_and_dashpot", "spring_only"});
  r.choice("history_projection", contact.history_projection, {"keep_length", "liggghts"});
  parse_interaction(r.child("flow_flow"), r.pointer_to("flow_flow"), contact.flow_flow, errors);
  parse_interaction(r.child("flow_base"), r.pointer_to("flow_base"), contact.flow_base, errors);
  parse_interaction(r.child("flow_wall"), r.pointer_to("flow_wall"), contact.flow_wall, errors);
  r.finish();
}

void parse_at_rest(const nlohmann::json* value, const std::string& pointer, AtRestSpec& at_rest, FieldErrors& errors) {
  ObjectReader r(value, pointer, errors);
  r.choice("rule", at_rest.rule, {"speed_quantile", "max_speed"});
  r.number("max_speed_m_s", at_rest.max_speed_m_s, Bounds::positive());
  r.number("quantile", at_rest.quantile, Bounds{Bounds::Edge::exclusive, 0.0, Bounds::Edge::inclusive, 1.0});
  r.number("cap_speed_m_s", at_rest.cap_speed_m_s, Bounds::non_negative());
  r.number("hold_s", at_rest.hold_s, Bounds::non_negative());
  r.number("min_time_s", at_rest.min_time_s, Bounds::non_negative());
  r.finish();
}

void parse_run(const nlohmann::json* value, RunSpec& run, FieldErrors& errors) {
  ObjectReader r(value, "/run", errors);
  if (!r.usable()) return;
  const bool end_ok = r.number("end_time_s", run.end_time_s, Bounds::positive());
  r.number("time_step_s", run.time_step_s, Bounds::non_negative());
  r.number("rayleigh_fraction", run.rayleigh_fraction,
           {Bounds::Edge::exclusive, 0.0, Bounds::Edge::inclusive, kMaxRayleighFraction});
  r.unsigned_integer("seed", run.seed);
  const bool interval_ok = r.number("output_interval_s", run.output_interval_s, Bounds::positive());
  if (end_ok && interval_ok && run.output_interval_s > run.end_time_s) {
    r.error("output_interval_s", "must be <= end_time_s (" + format_number(run.end_time_s) + ")");
  }
  r.number("settle_max_time_s", run.settle_max_time_s, Bounds::non_negative());
  parse_at_rest(r.child("settle_at_rest"), r.pointer_to("settle_at_rest"), run.settle_at_rest, errors);
  parse_at_rest(r.child("at_rest"), r.pointer_to("at_rest"), run.at_rest, errors);
  r.choice("integrator", run.integrator, {"synchronized_verlet", "velocity_verlet", "synchronized_implicit_damping"});
  r.finish();
}

void parse_map_crs(const nlohmann::json* value, const std::string& pointer, HazardFieldsSpec::Crs& crs,
                   FieldErrors& errors) {
  ObjectReader r(value, pointer, errors);
  if (!r.usable()) return;
  std::uint64_t epsg = 0;
  if (r.unsigned_integer("epsg", epsg, Need::required)) {
    if (!valid_projected_epsg(epsg))
      r.error("epsg", projected_epsg_rule());
    else
      crs.epsg = static_cast<int>(epsg);
  }
  if (const nlohmann::json* origin = r.array("origin_m"); origin != nullptr) {
    const std::string at = r.pointer_to("origin_m");
    if (origin->size() != 2) {
      errors.push_back({at, "must be [easting, northing] of the world point (0, 0) (2 numbers, m)"});
    } else {
      for (std::size_t i = 0; i < 2; ++i) {
        const nlohmann::json& v = (*origin)[i];
        if (!v.is_number() || !std::isfinite(v.get<double>()))
          errors.push_back({child_pointer(at, i), "must be a finite number (m)"});
        else
          crs.origin_m[i] = v.get<double>();
      }
    }
  }
  r.finish();
}

void parse_hazard_fields(const nlohmann::json* value, HazardFieldsSpec& fields, FieldErrors& errors) {
  ObjectReader r(value, "/observables/hazard_fields", errors);
  if (!r.usable()) return;
  r.number("cell_size_m", fields.cell_size_m, Bounds::positive());
  r.number("kernel_width_m", fields.kernel_width_m, Bounds::non_negative());
  r.number("packing_fraction", fields.packing_fraction,
           Bounds{Bounds::Edge::exclusive, 0.0, Bounds::Edge::inclusive, 1.0});
  r.number("depth_threshold_m", fields.depth_threshold_m, Bounds::positive());
  if (const nlohmann::json* extent = r.array("extent_m"); extent != nullptr) {
    const std::string pointer = r.pointer_to("extent_m");
    std::array<double, 4> e{};
    bool ok = extent->size() == 4;
    if (!ok) errors.push_back({pointer, "must be [x_min, y_min, x_max, y_max] (4 numbers)"});
    for (std::size_t i = 0; ok && i < 4; ++i) {
      const nlohmann::json& v = (*extent)[i];
      if (!v.is_number() || !std::isfinite(v.get<double>())) {
        errors.push_back({child_pointer(pointer, i), "must be a finite number"});
        ok = false;
      } else {
        e[i] = v.get<double>();
      }
    }
    if (ok && !(e[2] > e[0] && e[3] > e[1])) {
      errors.push_back({pointer, "must have x_max > x_min and y_max > y_min"});
      ok = false;
    }
    if (ok) fields.extent_m = e;
  }
  if (const nlohmann::json* crs = r.child("crs"); crs != nullptr)
    parse_map_crs(crs, r.pointer_to("crs"), fields.crs.emplace(), errors);
  r.finish();
}

// At most kMaxHazardGridCells cells over extent_m, or over the flume's footprint when there is none
// (bounded by the bed's whole length: tank and segments). More is a mistake of units, not a hazard
// map: the grid is held in memory and written into the result.
void check_hazard_grid_size(const JobSpec& spec, FieldErrors& errors) {
  const auto& fields = spec.observables.hazard_fields;
  if (!fields) return;
  double length_m = spec.flume.tank.length_m, width_m = spec.flume.width_m;
  for (const SegmentSpec& s : spec.flume.segments) length_m += s.length_m;
  if (fields->extent_m) {
    length_m = (*fields->extent_m)[2] - (*fields->extent_m)[0];
    width_m = (*fields->extent_m)[3] - (*fields->extent_m)[1];
  }
  const double cells = std::ceil(length_m / fields->cell_size_m) * std::ceil(width_m / fields->cell_size_m);
  if (cells > static_cast<double>(kMaxHazardGridCells))
    errors.push_back({"/observables/hazard_fields/cell_size_m",
                      "gives " + format_number(cells) +
                          (fields->extent_m ? " cells over extent_m" : " cells over the flume") + "; at most " +
                          std::to_string(kMaxHazardGridCells) + " (2^22)"});
}

void parse_observables(const nlohmann::json* value, ObservablesSpec& observables, FieldErrors& errors) {
  ObjectReader r(value, "/observables", errors);
  if (!r.usable()) return;
  r.number("deposit_bin_width_m", observables.deposit_bin_width_m, Bounds::positive());
  r.number("segregation_bin_width_m", observables.segregation_bin_width_m, Bounds::positive());
  if (const nlohmann::json* stations = r.array("stations_x_m"); stations != nullptr) {
    const std::string pointer = r.pointer_to("stations_x_m");
    observables.stations_x_m.clear();
    for (std::size_t i = 0; i < stations->size(); ++i) {
      const nlohmann::json& x = (*stations)[i];
      if (!x.is_number() || !std::isfinite(x.get<double>())) {
        errors.push_back({child_pointer(pointer, i), "must be a finite number"});
        continue;
      }
      observables.stations_x_m.push_back(x.get<double>());
    }
  }
  if (const nlohmann::json* fields = r.child("hazard_fields"); fields != nullptr)
    parse_hazard_fields(fields, observables.hazard_fields.emplace(), errors);
  r.finish();
}

void parse_air(const nlohmann::json* value, AirSpec& air, FieldErrors& errors) {
  ObjectReader r(value, "/air", errors);
  if (!r.usable()) return;
  r.number("density_kg_m3", air.density_kg_m3, Bounds::non_negative());
  r.number("drag_coefficient", air.drag_coefficient, Bounds::non_negative());
  r.finish();
}

void parse_tags(const nlohmann::json* tags, const std::string& pointer, std::vector<std::string>& out,
                FieldErrors& errors) {
  if (tags == nullptr) return;
  out.clear();
  for (std::size_t i = 0; i < tags->size(); ++i) {
    const nlohmann::json& tag = (*tags)[i];
    if (!tag.is_string() || tag.get_ref<const std::string&>().empty()) {
      errors.push_back({child_pointer(pointer, i), "must be a non-empty string"});
      continue;
    }
    out.push_back(tag.get<std::string>());
  }
}

}  // namespace
}  // namespace spec_json

ParseResult parse_job_spec(const nlohmann::json& doc) {
  using namespace spec_json;
  ParseResult result;
  FieldErrors& errors = result.errors;
  JobSpec spec;
  ObjectReader r(&doc, "", errors);
  if (!r.usable()) return result;

  if (r.string("name", spec.name) && spec.name.empty()) r.error("name", "must be a non-empty string");
  parse_tags(r.array("tags"), r.pointer_to("tags"), spec.tags, errors);
  parse_flume(r.child("flume"), spec.flume, errors);
  parse_material(r.child("material"), "/material", spec.material, errors);
  spec.species = parse_species_list(r.array("species", Need::required), spec.material, errors);
  parse_contact(r.child("contact"), spec.contact, errors);
  parse_run(r.child("run"), spec.run, errors);
  parse_observables(r.child("observables"), spec.observables, errors);
  parse_air(r.child("air"), spec.air, errors);
  parse_scenario(r, spec, errors);
  r.finish();
  if (errors.empty()) check_hazard_grid_size(spec, errors);
  if (errors.empty()) apply_model_preset(doc, spec, errors);

  if (errors.empty()) result.spec = std::move(spec);
  return result;
}

ParseResult parse_job_spec_text(std::string_view text) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number beyond a double (1e309). e.what() is
    // "[json.exception.parse_error.101] parse error at line 1, column 2: ..." or
    // "[json.exception.out_of_range.406] number overflow parsing '1e309'": keep what follows the
    // bracketed id.
    std::string message = e.what();
    if (const auto at = message.find("] "); message.starts_with("[json.exception.") && at != std::string::npos)
      message.erase(0, at + 2);
    ParseResult result;
    result.errors.push_back({"", "malformed JSON: " + message});
    return result;
  }
  return parse_job_spec(doc);
}

}  // namespace scree
