// The "scenario" field and the "repose" section: field rules (the schema's), then the rules across
// fields and sections that the schema cannot state (docs/job-spec.md).
#include "spec/repose_json.hpp"

#include <algorithm>
#include <string>

#include "repose/repose_sizes.hpp"
#include "spec/job_spec_sections.hpp"

namespace scree::spec_json {
namespace {

const Bounds kLowFraction{Bounds::Edge::inclusive, 0.0, Bounds::Edge::exclusive, 1.0};   // [0, 1)
const Bounds kHighFraction{Bounds::Edge::exclusive, 0.0, Bounds::Edge::inclusive, 1.0};  // (0, 1]

// An integer in [lo, hi]; the reader reports a non-integer itself.
void bounded_count(ObjectReader& r, std::string_view key, std::uint64_t& out, std::uint64_t lo, std::uint64_t hi) {
  if (r.unsigned_integer(key, out) && (out < lo || out > hi))
    r.error(key, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

void parse_fit(const nlohmann::json* value, const std::string& pointer, ReposeFitSpec& fit, FieldErrors& errors) {
  ObjectReader r(value, pointer, errors);
  bounded_count(r, "sectors", fit.sectors, 2, 64);
  r.number("bin_width_m", fit.bin_width_m, Bounds::non_negative());
  const bool low_ok = r.number("flank_low_fraction", fit.flank_low_fraction, kLowFraction);
  const bool high_ok = r.number("flank_high_fraction", fit.flank_high_fraction, kHighFraction);
  if (r.usable() && low_ok && high_ok && !(fit.flank_low_fraction < fit.flank_high_fraction))
    r.error("flank_high_fraction", "must be > flank_low_fraction (" + format_number(fit.flank_low_fraction) +
                                       "): the flank lies between them");
  r.finish();
}

// The section's own fields; true when every one is usable.
bool parse_repose(const nlohmann::json* value, ReposeSpec& repose, FieldErrors& errors) {
  const std::size_t before = errors.size();
  ObjectReader r(value, "/repose", errors);
  if (!r.usable()) return false;
  r.number("cylinder_diameter_m", repose.cylinder_diameter_m, Bounds::non_negative());
  r.number("cylinder_height_m", repose.cylinder_height_m, Bounds::non_negative());
  bounded_count(r, "cylinder_sides", repose.cylinder_sides, 8, 128);
  r.number("lift_speed_m_s", repose.lift_speed_m_s, Bounds::non_negative());
  r.number("plate_diameter_m", repose.plate_diameter_m, Bounds::non_negative());
  parse_base(r.child("base"), r.pointer_to("base"), repose.base, errors);
  parse_fit(r.child("fit"), r.pointer_to("fit"), repose.fit, errors);
  r.finish();
  return errors.size() == before;
}

// Sizes against the grains and each other, once every field and species is valid.
void check_repose_sizes(const JobSpec& spec, FieldErrors& errors) {
  const ReposeSpec& rp = spec.repose;
  const double d_max = repose::largest_grain_diameter_m(spec.species);
  const double cylinder = repose::cylinder_diameter_m(spec);
  const bool cylinder_ok = !(rp.cylinder_diameter_m > 0.0 && cylinder < 2.0 * d_max);
  if (!cylinder_ok)
    errors.push_back(
        {"/repose/cylinder_diameter_m", "must be >= 2 x the largest grain diameter (" + format_number(2.0 * d_max) +
                                            " m), or 0 (automatic: 10 x); a heap needs many grains across"});
  if (rp.cylinder_height_m > 0.0 && rp.cylinder_height_m < d_max)
    errors.push_back({"/repose/cylinder_height_m", "must be >= the largest grain diameter (" + format_number(d_max) +
                                                       " m), or 0 (automatic: as tall as the loose fill)"});
  // The plate and its spheres are compared with a cylinder that can hold the grains: one error,
  // not a cascade, when it cannot.
  if (!cylinder_ok) return;
  if (rp.plate_diameter_m > 0.0 && !(rp.plate_diameter_m > cylinder))
    errors.push_back({"/repose/plate_diameter_m", "must be > the cylinder diameter (" + format_number(cylinder) +
                                                      " m), or 0 (automatic: 4 x the cylinder)"});
  if (rp.base.kind == "particles" && rp.base.diameter_m > 0.25 * cylinder)
    errors.push_back({"/repose/base/diameter_m", "must be <= a quarter of the cylinder diameter (" +
                                                     format_number(0.25 * cylinder) +
                                                     " m): the plate's roughness must be finer than the heap"});
}

}  // namespace

void parse_scenario(ObjectReader& top, JobSpec& spec, FieldErrors& errors) {
  const std::size_t before = errors.size();
  const bool scenario_ok = top.choice("scenario", spec.scenario, {"flume", "repose"});
  const nlohmann::json* section = top.child("repose");
  const bool repose_ok = parse_repose(section, spec.repose, errors);
  if (!scenario_ok || !top.usable()) return;
  if (spec.scenario != "repose") {
    if (section != nullptr) errors.push_back({"/repose", "allowed only with \"scenario\": \"repose\""});
    return;
  }
  for (const char* key : {"flume", "observables"})
    if (top.has(key))
      errors.push_back({top.pointer_to(key), "allowed only with \"scenario\": \"flume\" (a repose test has no flume)"});
  // Sizes are compared only when everything they depend on is valid, the species included.
  const bool species_ok = std::none_of(errors.begin(), errors.end(),
                                       [](const FieldError& e) { return e.pointer.rfind("/species", 0) == 0; });
  if (repose_ok && species_ok && errors.size() == before && !spec.species.empty()) check_repose_sizes(spec, errors);
}

void write_scenario_json(const JobSpec& spec, nlohmann::json& doc) {
  doc["scenario"] = spec.scenario;
  if (spec.scenario != "repose") return;
  doc.erase("flume");
  doc.erase("observables");
  const ReposeSpec& r = spec.repose;
  doc["repose"] = {{"cylinder_diameter_m", r.cylinder_diameter_m},
                   {"cylinder_height_m", r.cylinder_height_m},
                   {"cylinder_sides", r.cylinder_sides},
                   {"lift_speed_m_s", r.lift_speed_m_s},
                   {"plate_diameter_m", r.plate_diameter_m},
                   {"base", {{"kind", r.base.kind}, {"diameter_m", r.base.diameter_m}}},
                   {"fit",
                    {{"sectors", r.fit.sectors},
                     {"bin_width_m", r.fit.bin_width_m},
                     {"flank_low_fraction", r.fit.flank_low_fraction},
                     {"flank_high_fraction", r.fit.flank_high_fraction}}}};
}

}  // namespace scree::spec_json
