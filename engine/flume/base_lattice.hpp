#pragma once
// The rough base: fixed spheres in triangular close packing over the whole bed (paper §2.2:
// "we arrange the base particles with a triangular close packing, and the particles size is set
// as 10 mm").
#include <cstdint>
#include <limits>
#include <vector>

#include "flume/flume_profile.hpp"
#include "particles/particle_store.hpp"

namespace scree {

// Species label of base spheres (they are fixed and belong to no flowing species).
inline constexpr std::uint16_t kBaseSpecies = std::numeric_limits<std::uint16_t>::max();

// One fixed sphere of a rough base (species kBaseSpecies).
inline ParticleInit base_sphere(const Vec3& centre_m, double diameter_m, std::uint16_t material, double density_kg_m3) {
  ParticleInit p;
  p.position_m = centre_m;
  p.radius_m = 0.5 * diameter_m;
  p.density_kg_m3 = density_kg_m3;
  p.material = material;
  p.species = kBaseSpecies;
  p.fixed = true;
  return p;
}

// Touching spheres of diameter_m, centres diameter_m / 2 above the bed plane, in rows along the
// downstream direction (row spacing d sqrt(3)/2, odd rows shifted by d/2), rows centred across the
// channel with |y| <= w/2 - d/2. The phase along a row is anchored to the curvilinear x (centres
// at x = (i + 1/2) d on even rows, x = i d on odd rows), so collinear pieces continue one lattice;
// each piece's lattice is clipped to its own length. A sphere that would overlap an already
// placed one by more than 10% of d (at kinks) is dropped.
std::vector<ParticleInit> build_base_lattice(const FlumeProfile& profile, double diameter_m, std::uint16_t material,
                                             double density_kg_m3);

}  // namespace scree
