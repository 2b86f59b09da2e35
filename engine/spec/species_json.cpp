// Parsing and checking the "species" list: each species' size distribution (uniform range or
// sieve classes), density, mass and optional material override; names unique.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "spec/job_spec_sections.hpp"
#include "spec/json_fields.hpp"

namespace scree::spec_json {
namespace {

constexpr double kFractionSumTolerance = 1e-6;

bool valid_species_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

// Reads the classes; returns true when every class is valid on its own, so that the checks
// across classes (overlap, fraction sum) are meaningful.
bool parse_sieve_classes(const nlohmann::json& list, const std::string& pointer, std::vector<SieveClass>& out,
                         FieldErrors& errors) {
  bool all_ok = true;
  for (std::size_t k = 0; k < list.size(); ++k) {
    ObjectReader r(&list[k], child_pointer(pointer, k), errors);
    SieveClass sieve_class;
    const bool min_ok = r.number("diameter_min_m", sieve_class.diameter_min_m, Bounds::positive(), Need::required);
    const bool max_ok = r.number("diameter_max_m", sieve_class.diameter_max_m, Bounds::positive(), Need::required);
    const bool fraction_ok = r.number("mass_fraction", sieve_class.mass_fraction,
                                      {Bounds::Edge::inclusive, 0.0, Bounds::Edge::inclusive, 1.0}, Need::required);
    bool ok = r.usable() && min_ok && max_ok && fraction_ok;
    if (min_ok && max_ok && !(sieve_class.diameter_min_m < sieve_class.diameter_max_m)) {
      r.error("diameter_min_m", "must be < diameter_max_m (" + format_number(sieve_class.diameter_max_m) + ")");
      ok = false;
    }
    r.finish();
    out.push_back(sieve_class);
    all_ok = all_ok && ok;
  }
  return all_ok;
}

// Classes must not overlap (touching is fine) and their fractions must sum to 1.
void check_sieve_classes(const std::vector<SieveClass>& classes, const std::string& pointer, FieldErrors& errors) {
  std::vector<std::size_t> order(classes.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return classes[a].diameter_min_m < classes[b].diameter_min_m; });
  for (std::size_t j = 1; j < order.size(); ++j) {
    const SieveClass& below = classes[order[j - 1]];
    if (classes[order[j]].diameter_min_m < below.diameter_max_m) {
      errors.push_back({child_pointer(child_pointer(pointer, order[j]), "diameter_min_m"),
                        "must be >= diameter_max_m (" + format_number(below.diameter_max_m) + ") of sieve class " +
                            std::to_string(order[j - 1]) + ": classes must not overlap"});
    }
  }
  double sum = 0.0;
  for (const auto& c : classes) sum += c.mass_fraction;
  if (std::abs(sum - 1.0) > kFractionSumTolerance) {
    errors.push_back({pointer, "mass fractions must sum to 1 (within 1e-6); they sum to " + format_number(sum)});
  }
}

// For "sieve", diameter_min_m / diameter_max_m are the envelope of the classes: derived when
// omitted, and when given they must agree (so consumers can rely on them as the true range).
void apply_sieve_envelope(ObjectReader& r, SpeciesSpec& species, bool min_ok, bool max_ok) {
  double min_m = species.sieve_classes.front().diameter_min_m;
  double max_m = species.sieve_classes.front().diameter_max_m;
  for (const auto& c : species.sieve_classes) {
    min_m = std::min(min_m, c.diameter_min_m);
    max_m = std::max(max_m, c.diameter_max_m);
  }
  if (r.has("diameter_min_m") && min_ok && species.diameter_min_m != min_m) {
    r.error("diameter_min_m",
            "must equal the smallest sieve class diameter_min_m (" + format_number(min_m) + "), or be omitted");
  }
  if (r.has("diameter_max_m") && max_ok && species.diameter_max_m != max_m) {
    r.error("diameter_max_m",
            "must equal the largest sieve class diameter_max_m (" + format_number(max_m) + "), or be omitted");
  }
  species.diameter_min_m = min_m;
  species.diameter_max_m = max_m;
}

// shape: {"clump": NAME} or {"spheres": [{"center_m": [x, y, z], "radius_m": r}, ...]}, one of the two.
std::optional<GrainShapeSpec> parse_shape(const nlohmann::json* value, const std::string& pointer,
                                          FieldErrors& errors) {
  ObjectReader r(value, pointer, errors);
  if (!r.usable()) return std::nullopt;
  GrainShapeSpec shape;
  const bool has_clump = r.has("clump"), has_spheres = r.has("spheres");
  bool ok = true;
  if (r.string("clump", shape.clump) && has_clump && !clump_library_spheres(shape.clump)) {
    r.error("clump", "names no clump shape of the library (" + clump_library_list() + ")");
    ok = false;
  }
  if (const nlohmann::json* list = r.array("spheres")) {
    for (std::size_t k = 0; k < list->size(); ++k) {
      ObjectReader sr(&(*list)[k], child_pointer(r.pointer_to("spheres"), k), errors);
      ClumpSphere sphere;
      ok = sr.finite_triple("center_m", sphere.center_m, "m", Need::required) && ok;
      ok = sr.number("radius_m", sphere.radius_m, Bounds::positive(), Need::required) && ok;
      ok = sr.usable() && ok;
      sr.finish();
      shape.spheres.push_back(sphere);
    }
  }
  r.finish();
  if (has_clump == has_spheres) {
    errors.push_back({pointer, "must give exactly one of clump (a library shape: " + clump_library_list() +
                                   ") and spheres (a shape of one's own)"});
    return std::nullopt;
  }
  if (has_spheres && ok) {
    const std::size_t before = errors.size();
    for (FieldError& e : validate_clump_spheres(shape.spheres, pointer)) errors.push_back(std::move(e));
    ok = errors.size() == before;
  }
  return ok ? std::optional<GrainShapeSpec>(std::move(shape)) : std::nullopt;
}

SpeciesSpec parse_species(const nlohmann::json& value, const std::string& pointer, const MaterialSpec& job_material,
                          FieldErrors& errors) {
  SpeciesSpec species;
  ObjectReader r(&value, pointer, errors);
  if (!r.usable()) return species;

  if (r.string("name", species.name, Need::required) && !valid_species_name(species.name)) {
    r.error("name", "must match [A-Za-z0-9_-]+ (letters, digits, '_' and '-', not empty)");
  }
  r.number("mass_kg", species.mass_kg, Bounds::positive(), Need::required);
  r.number("density_kg_m3", species.density_kg_m3, Bounds::positive());
  const bool distribution_ok = r.choice("distribution", species.distribution, {"uniform", "sieve"});
  const bool sieve = distribution_ok && species.distribution == "sieve";
  const bool uniform = distribution_ok && species.distribution == "uniform";

  const Need range_need = uniform ? Need::required : Need::optional;
  const bool min_ok = r.number("diameter_min_m", species.diameter_min_m, Bounds::positive(), range_need);
  const bool max_ok = r.number("diameter_max_m", species.diameter_max_m, Bounds::positive(), range_need);

  const std::string classes_pointer = r.pointer_to("sieve_classes");
  const nlohmann::json* classes = r.array("sieve_classes");
  bool classes_ok = true;
  if (classes != nullptr) classes_ok = parse_sieve_classes(*classes, classes_pointer, species.sieve_classes, errors);

  if (const nlohmann::json* material = r.child("material"); material != nullptr) {
    MaterialSpec override_material = job_material;  // omitted fields inherit the job's values
    if (parse_material(material, r.pointer_to("material"), override_material, errors)) {
      species.material = override_material;
    }
  }
  if (const nlohmann::json* shape = r.child("shape"); shape != nullptr)
    species.shape = parse_shape(shape, r.pointer_to("shape"), errors);
  r.finish();

  if (uniform) {
    if (classes != nullptr && !classes->empty()) {
      r.error("sieve_classes", "must be empty unless distribution is \"sieve\"");
    }
    if (min_ok && max_ok && !(species.diameter_min_m < species.diameter_max_m)) {
      r.error("diameter_min_m", "must be < diameter_max_m (" + format_number(species.diameter_max_m) + ")");
    }
  } else if (sieve) {
    if (!r.has("sieve_classes")) {
      r.error("sieve_classes", "required (distribution \"sieve\")");
    } else if (classes != nullptr && classes->empty()) {
      r.error("sieve_classes", "must have at least one class (distribution \"sieve\")");
    } else if (classes != nullptr && classes_ok) {
      check_sieve_classes(species.sieve_classes, classes_pointer, errors);
      apply_sieve_envelope(r, species, min_ok, max_ok);
    }
  }
  return species;
}

}  // namespace

std::vector<SpeciesSpec> parse_species_list(const nlohmann::json* list, const MaterialSpec& job_material,
                                            FieldErrors& errors) {
  std::vector<SpeciesSpec> species;
  if (list == nullptr) return species;
  const std::string pointer = "/species";
  if (list->empty()) {
    errors.push_back({pointer, "must have at least one species"});
    return species;
  }
  for (std::size_t i = 0; i < list->size(); ++i) {
    species.push_back(parse_species((*list)[i], child_pointer(pointer, i), job_material, errors));
  }
  for (std::size_t i = 0; i < species.size(); ++i) {
    if (!valid_species_name(species[i].name)) continue;
    for (std::size_t j = 0; j < i; ++j) {
      if (species[j].name == species[i].name) {
        errors.push_back(
            {child_pointer(child_pointer(pointer, i), "name"),
             "must be unique: \"" + species[i].name + "\" is also the name of " + child_pointer(pointer, j)});
        break;
      }
    }
  }
  return species;
}

}  // namespace scree::spec_json
