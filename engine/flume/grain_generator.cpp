#include "flume/grain_generator.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace scree {
namespace {

bool positive_finite(double v) { return std::isfinite(v) && v > 0.0; }

void check_range(double lo_m, double hi_m, const std::string& at, FieldErrors& errors) {
  if (!positive_finite(lo_m)) errors.push_back({at + "/diameter_min_m", "must be > 0"});
  if (!positive_finite(hi_m)) errors.push_back({at + "/diameter_max_m", "must be > 0"});
  if (positive_finite(lo_m) && positive_finite(hi_m) && lo_m > hi_m)
    errors.push_back({at + "/diameter_min_m", "must be <= diameter_max_m (" + std::to_string(hi_m) + ")"});
}

// Appends grains with diameters uniform in [lo_m, hi_m] until target_kg is reached, keeping or
// dropping the last grain, whichever leaves the total closer to the target.
// A grain's volume is volume_factor x d^3 (pi / 6 for a sphere).
void draw_until(double target_kg, double lo_m, double hi_m, double density_kg_m3, double volume_factor,
                std::uint16_t species, Rng& rng, std::vector<GeneratedGrain>& out) {
  double total_kg = 0.0;
  while (total_kg < target_kg) {
    const double d = rng.uniform(lo_m, hi_m);
    // A sphere's mass exactly as before shapes existed (the same grains for the same seed).
    const double m = volume_factor == kSphereVolumeFactor ? sphere_mass_kg(d, density_kg_m3)
                                                          : density_kg_m3 * volume_factor * d * d * d;
    if (total_kg + m - target_kg > target_kg - total_kg) break;  // dropping it is closer
    out.push_back({d, species});
    total_kg += m;
  }
}

}  // namespace

double sphere_mass_kg(double diameter_m, double density_kg_m3) {
  return density_kg_m3 * std::numbers::pi / 6.0 * diameter_m * diameter_m * diameter_m;
}

ParticleInit grain_particle(const GeneratedGrain& grain, const Vec3& position_m,
                            const std::vector<SpeciesSpec>& species) {
  ParticleInit p;
  p.position_m = position_m;
  p.radius_m = 0.5 * grain.diameter_m;
  p.density_kg_m3 = species[grain.species].density_kg_m3;
  p.material = grain.species;
  p.species = grain.species;
  return p;
}

FieldErrors validate_species_for_generation(const std::vector<SpeciesSpec>& species) {
  FieldErrors errors;
  if (species.size() > std::numeric_limits<std::uint16_t>::max()) errors.push_back({"/species", "too many species"});
  for (std::size_t k = 0; k < species.size(); ++k) {
    const SpeciesSpec& s = species[k];
    const std::string at = "/species/" + std::to_string(k);
    if (!std::isfinite(s.mass_kg) || s.mass_kg < 0.0) errors.push_back({at + "/mass_kg", "must be >= 0"});
    if (!positive_finite(s.density_kg_m3)) errors.push_back({at + "/density_kg_m3", "must be > 0"});
    if (s.distribution == "uniform") {
      check_range(s.diameter_min_m, s.diameter_max_m, at, errors);
    } else if (s.distribution == "sieve") {
      if (s.sieve_classes.empty()) errors.push_back({at + "/sieve_classes", "must have at least one class"});
      double sum = 0.0;
      for (std::size_t c = 0; c < s.sieve_classes.size(); ++c) {
        const SieveClass& sc = s.sieve_classes[c];
        const std::string cat = at + "/sieve_classes/" + std::to_string(c);
        check_range(sc.diameter_min_m, sc.diameter_max_m, cat, errors);
        if (!std::isfinite(sc.mass_fraction) || sc.mass_fraction < 0.0 || sc.mass_fraction > 1.0)
          errors.push_back({cat + "/mass_fraction", "must be in [0, 1]"});
        sum += sc.mass_fraction;
      }
      if (!s.sieve_classes.empty() && std::abs(sum - 1.0) > 1e-6)
        errors.push_back(
            {at + "/sieve_classes", "mass fractions must sum to 1 (they sum to " + std::to_string(sum) + ")"});
    } else {
      errors.push_back({at + "/distribution", "must be \"uniform\" or \"sieve\""});
    }
  }
  return errors;
}

std::vector<GeneratedGrain> generate_grains(const std::vector<SpeciesSpec>& species, Rng& rng, FieldErrors* errors,
                                            std::span<const double> volume_factors) {
  FieldErrors found = validate_species_for_generation(species);
  if (!found.empty()) {
    if (errors == nullptr) throw InvalidInput(std::move(found));
    errors->insert(errors->end(), found.begin(), found.end());
    return {};
  }
  std::vector<GeneratedGrain> out;
  for (std::size_t k = 0; k < species.size(); ++k) {
    const SpeciesSpec& s = species[k];
    const auto label = static_cast<std::uint16_t>(k);
    const double factor = k < volume_factors.size() ? volume_factors[k] : kSphereVolumeFactor;
    if (s.distribution == "uniform") {
      draw_until(s.mass_kg, s.diameter_min_m, s.diameter_max_m, s.density_kg_m3, factor, label, rng, out);
    } else {
      for (const SieveClass& c : s.sieve_classes)
        draw_until(c.mass_fraction * s.mass_kg, c.diameter_min_m, c.diameter_max_m, s.density_kg_m3, factor, label, rng,
                   out);
    }
  }
  return out;
}

}  // namespace scree
