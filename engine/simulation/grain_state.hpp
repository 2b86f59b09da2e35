#pragma once
// The moving grains of a simulation as the observables count them: one entry per grain, that is
// per moving particle that is no member of a rigid body, and per body (clump) — its centre of
// mass, velocity, mass, grain radius (half its sieve size), its members' species, and whether
// any member touches a particle or wall. Particles first (store order), then bodies.
#include <cstdint>
#include <vector>

#include "simulation/simulation.hpp"

namespace scree {

struct GrainState {
  std::vector<Vec3> position_m, velocity_m_s;
  std::vector<double> mass_kg, radius_m;
  // How fast the grain moves, for the at-rest test (m/s): |v| of a particle, and for a clump the
  // fastest of its members' centres (a clump rocking about a still centre of mass still moves).
  std::vector<double> speed_m_s;
  std::vector<std::uint16_t> species;
  std::vector<std::uint8_t> in_contact;  // filled only when asked for
  // A moving particle of each grain: the particle itself, or the body's first member (flag it
  // for Simulation::remove_moving and the whole grain goes).
  std::vector<std::uint32_t> particle;
  std::vector<std::uint8_t> particle_contact_scratch;  // per particle, for in_contact
  std::size_t size() const { return mass_kg.size(); }
};

// Fills `out` (its buffers reused); with_contacts also fills in_contact.
void gather_grain_state(const Simulation& sim, GrainState& out, bool with_contacts = false);

}  // namespace scree
