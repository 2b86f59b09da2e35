#include "spec/job_cost_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>

#include "core/clump_geometry.hpp"
#include "integrate/rayleigh_time.hpp"

namespace scree {

namespace {

// Lab-scale values the responsibility of a field is measured against (in decades off them).
constexpr double kTypicalGrainDiameterM = 0.01;
constexpr double kTypicalSpeciesMassKg = 1.0;
constexpr double kTypicalDurationS = 10.0;
constexpr double kTypicalTimeStepS = 1e-5;

// E[d^3] of diameters uniform by number on [a, b].
double mean_cubed_diameter_m3(double a, double b) {
  if (b - a <= 0.0) return a * a * a;
  return (std::pow(b, 4) - std::pow(a, 4)) / (4.0 * (b - a));
}

// One size range of a species: the whole species ("uniform") or one sieve class.
struct SizeRange {
  double mass_kg, diameter_min_m, diameter_max_m;
  std::string pointer;  // of the range's diameter_min_m
};

std::vector<SizeRange> size_ranges(const SpeciesSpec& s, const std::string& at) {
  if (s.distribution != "sieve") return {{s.mass_kg, s.diameter_min_m, s.diameter_max_m, at + "/diameter_min_m"}};
  std::vector<SizeRange> out;
  for (std::size_t j = 0; j < s.sieve_classes.size(); ++j) {
    const SieveClass& c = s.sieve_classes[j];
    out.push_back({c.mass_fraction * s.mass_kg, c.diameter_min_m, c.diameter_max_m,
                   at + "/sieve_classes/" + std::to_string(j) + "/diameter_min_m"});
  }
  return out;
}

struct Side {
  double decades = -std::numeric_limits<double>::infinity();  // how far off a lab-scale value
  std::string pointer;
};

struct GrainCount {
  double grains = 0.0;
  Side side;
  double min_rayleigh_s = std::numeric_limits<double>::infinity();
  std::string min_rayleigh_pointer;
};

// A species' grains per sieve size d: spheres, or its clump's (core/clump_geometry.hpp). The
// library's are computed once.
ClumpSizeFactors size_factors(const SpeciesSpec& s) {
  if (!s.shape) return {};
  if (!s.shape->clump.empty()) {
    static const std::map<std::string, ClumpSizeFactors> library = [] {
      std::map<std::string, ClumpSizeFactors> m;
      for (const std::string& name : clump_library_names()) m[name] = clump_size_factors(*clump_library_spheres(name));
      return m;
    }();
    const auto it = library.find(s.shape->clump);
    return it == library.end() ? ClumpSizeFactors{} : it->second;
  }
  if (!validate_clump_spheres(s.shape->spheres, "").empty()) return {};
  return clump_size_factors(s.shape->spheres);
}

GrainCount count_grains(const JobSpec& spec) {
  GrainCount g;
  double most = -1.0;
  for (std::size_t i = 0; i < spec.species.size(); ++i) {
    const SpeciesSpec& s = spec.species[i];
    const std::string at = "/species/" + std::to_string(i);
    const MaterialSpec& m = s.material ? *s.material : spec.material;
    const Material material{"", m.youngs_modulus_pa, m.poisson_ratio};
    const ClumpSizeFactors shape = size_factors(s);
    for (const SizeRange& r : size_ranges(s, at)) {
      const double d3 = mean_cubed_diameter_m3(r.diameter_min_m, r.diameter_max_m);
      const double grain_kg = s.density_kg_m3 * shape.volume_per_cubed_sieve * d3;
      const double n = grain_kg > 0.0 ? r.mass_kg / grain_kg * static_cast<double>(shape.spheres) : 0.0;
      g.grains += n;
      if (n > most) {
        most = n;
        const double size_decades = 3.0 * std::log10(kTypicalGrainDiameterM / std::cbrt(d3));
        const double mass_decades = std::log10(std::max(s.mass_kg, 1e-30) / kTypicalSpeciesMassKg);
        g.side = size_decades > mass_decades ? Side{size_decades, r.pointer} : Side{mass_decades, at + "/mass_kg"};
      }
      // The smallest sphere sets the step: a clump's smallest member.
      const double t = rayleigh_time_s(r.diameter_min_m * shape.smallest_radius_per_sieve, s.density_kg_m3, material);
      if (n > 0.0 && t < g.min_rayleigh_s) {
        g.min_rayleigh_s = t;
        g.min_rayleigh_pointer = r.pointer;
      }
    }
  }
  return g;
}

// The flume bed's base (none with walls "none") and the meshes' rough bases: area over the area
// per sphere, d² √3 / 2.
double fixed_base_spheres(const FlumeSpec& f) {
  double spheres = 0.0;
  if (f.base.kind == "particles" && f.base.diameter_m > 0.0 && f.walls != "none") {
    double length_m = f.tank.length_m;
    for (const SegmentSpec& s : f.segments) length_m += s.length_m;
    const double d = f.base.diameter_m;
    spheres += f.width_m * length_m * 2.0 / (std::sqrt(3.0) * d * d);
  }
  for (const MeshSpec& m : f.meshes) {
    if (!m.base_diameter_m) continue;
    spheres += mesh_area_m2(m) * 2.0 / (std::sqrt(3.0) * *m.base_diameter_m * *m.base_diameter_m);
  }
  return spheres;
}

}  // namespace

JobCostEstimate estimate_job_cost(const JobSpec& spec, const JobCostModel& model) {
  JobCostEstimate e;
  const GrainCount g = count_grains(spec);
  e.moving_grains = g.grains;
  e.fixed_spheres = fixed_base_spheres(spec.flume);
  const bool explicit_step = spec.run.time_step_s > 0.0;
  e.time_step_s = explicit_step ? spec.run.time_step_s : effective_rayleigh_fraction(spec.run) * g.min_rayleigh_s;
  const double duration_s = spec.run.settle_max_time_s + spec.run.end_time_s;
  e.steps = std::isfinite(e.time_step_s) && e.time_step_s > 0.0 ? std::ceil(duration_s / e.time_step_s) : 0.0;
  e.particle_steps = e.moving_grains * e.steps;
  const double moving_bytes = model.bytes_per_moving_grain * e.moving_grains;
  const double fixed_bytes = model.bytes_per_fixed_sphere * e.fixed_spheres;
  double field_bytes = 0.0;
  if (const auto& f = spec.observables.hazard_fields) {
    double length_m = spec.flume.tank.length_m, width_m = spec.flume.width_m;
    for (const SegmentSpec& s : spec.flume.segments) length_m += s.length_m;
    if (f->extent_m) {
      length_m = (*f->extent_m)[2] - (*f->extent_m)[0];
      width_m = (*f->extent_m)[3] - (*f->extent_m)[1];
    }
    field_bytes =
        model.bytes_per_field_cell * std::ceil(length_m / f->cell_size_m) * std::ceil(width_m / f->cell_size_m);
  }
  e.memory_bytes = model.process_base_bytes + moving_bytes + fixed_bytes + field_bytes;
  e.cpu_s = e.particle_steps / model.particle_steps_per_cpu_s;

  e.grains_pointer = g.side.pointer;
  e.memory_pointer = fixed_bytes > moving_bytes ? "/flume/base/diameter_m" : g.side.pointer;
  if (field_bytes > std::max(fixed_bytes, moving_bytes)) e.memory_pointer = "/observables/hazard_fields/cell_size_m";
  const Side duration{std::log10(std::max(duration_s, 1e-30) / kTypicalDurationS),
                      spec.run.end_time_s >= spec.run.settle_max_time_s ? "/run/end_time_s" : "/run/settle_max_time_s"};
  const Side step{std::log10(kTypicalTimeStepS / std::max(e.time_step_s, 1e-300)),
                  explicit_step ? "/run/time_step_s" : g.min_rayleigh_pointer};
  const Side& time = duration.decades >= step.decades ? duration : step;
  e.cpu_pointer = time.decades > g.side.decades ? time.pointer : g.side.pointer;
  return e;
}

std::string describe(const JobCostEstimate& e) {
  char text[640];
  std::snprintf(text, sizeof text,
                "  moving grains        %.3g  (%s)\n"
                "  fixed base spheres   %.3g\n"
                "  time step            %.3g s\n"
                "  steps                %.3g  (settling and flow to the end time)\n"
                "  particle-steps       %.3g\n"
                "  memory               %.3g MiB  (%s)\n"
                "  CPU time             %.3g CPU-hours  (%s)\n",
                e.moving_grains, e.grains_pointer.c_str(), e.fixed_spheres, e.time_step_s, e.steps, e.particle_steps,
                e.memory_bytes / (1 << 20), e.memory_pointer.c_str(), e.cpu_hours(), e.cpu_pointer.c_str());
  return text;
}

}  // namespace scree
