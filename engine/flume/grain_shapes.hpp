#pragma once
// The shapes of a job's species as the flume and the repose test build their grains: spheres, or
// clumps (bodies/clump_shape.hpp) scaled so that each grain's sieve size is its drawn diameter
// and turned to a uniformly random orientation (Shoemake 1992, "Uniform random rotations",
// Graphics Gems III, 124).
#include <optional>
#include <vector>

#include "bodies/clump_placement.hpp"
#include "core/rng.hpp"
#include "flume/grain_generator.hpp"
#include "spec/job_spec.hpp"

namespace scree {

class GrainShapes {
 public:
  // The clump of each species with a shape at sieve size 1 m. Throws InvalidInput at
  // /species/<k>/shape for a shape that is not one body.
  explicit GrainShapes(const std::vector<SpeciesSpec>& species);

  bool any_clumps() const;
  // Per species: a grain's volume / d^3 for sieve size d (pi / 6 for spheres), for generate_grains.
  const std::vector<double>& volume_factors() const { return volume_factors_; }
  // The grains as the spheres about their centres of mass that enclose them (the same species):
  // what the tank filler places, so that clumps at those centres never overlap, whatever their turn.
  std::vector<GeneratedGrain> enclosing(const std::vector<GeneratedGrain>& grains) const;
  // Adds grain g centred at centres[g] to the store: a sphere as one particle (grain_particle),
  // a clump as its members at a random orientation with its centre of mass there. Returns the
  // bodies for Simulation::attach_rigid_bodies; adds the grains' masses to mass_kg. Draws from
  // rng only for clumps.
  std::vector<RigidBodyInit> add_to_store(const std::vector<GeneratedGrain>& grains, const std::vector<Vec3>& centres,
                                          const std::vector<SpeciesSpec>& species, Rng& rng, ParticleStore& store,
                                          double& mass_kg) const;

 private:
  struct UnitClump {
    ClumpShape shape;                 // at sieve size 1 m
    ClumpMassProperties props;        // of that shape
    double enclosing_radius_m = 0.0;  // about the centre of mass, at sieve size 1 m
  };
  std::vector<std::optional<UnitClump>> clumps_;
  std::vector<double> volume_factors_;
};

// A uniformly random rotation (Shoemake 1992).
Quaternion random_orientation(Rng& rng);

}  // namespace scree
