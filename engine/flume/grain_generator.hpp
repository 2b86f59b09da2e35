#pragma once
// Grain sizes of the released mass: per species, diameters drawn until the species' mass is
// reached (paper §2.2: "spherical particles with uniform size distribution"; read as uniform by
// number in diameter, which gives the paper's ~11 600 grains for 60 kg of 10-20 mm, GUIDE.md).
#include <cstdint>
#include <numbers>
#include <span>
#include <vector>

#include "core/field_error.hpp"
#include "core/rng.hpp"
#include "particles/particle_store.hpp"
#include "spec/job_spec.hpp"

namespace scree {

struct GeneratedGrain {
  double diameter_m = 0.0;
  std::uint16_t species = 0;  // index of the species in the spec's list
};

// A sphere's volume over its diameter cubed, pi / 6.
inline constexpr double kSphereVolumeFactor = std::numbers::pi / 6.0;

// Mass of a solid sphere (kg).
double sphere_mass_kg(double diameter_m, double density_kg_m3);

// The moving particle of a generated grain placed at `position_m`: at rest, its species' density,
// and the species index as both material and species label.
ParticleInit grain_particle(const GeneratedGrain& grain, const Vec3& position_m,
                            const std::vector<SpeciesSpec>& species);

// Checks what generation needs from each species (pointers "/species/<k>/...").
FieldErrors validate_species_for_generation(const std::vector<SpeciesSpec>& species);

// Per species, in the spec's order: "uniform" draws diameters uniform by number in
// [diameter_min_m, diameter_max_m]; "sieve" gives each class the mass fraction x mass and draws
// uniform by number within the class. Draws go on until the target mass is reached; the last
// grain is kept or dropped, whichever brings the total closer to the target, so each target
// (species or class) is met within half a grain's mass. Invalid species: errors appended and
// nothing generated when errors != nullptr, otherwise InvalidInput is thrown. volume_factors[k]:
// a grain of species k of diameter (sieve size) d has volume volume_factors[k] x d^3; absent or
// empty: spheres (pi / 6; a clump's comes from flume/grain_shapes.hpp).
std::vector<GeneratedGrain> generate_grains(const std::vector<SpeciesSpec>& species, Rng& rng,
                                            FieldErrors* errors = nullptr, std::span<const double> volume_factors = {});

}  // namespace scree
