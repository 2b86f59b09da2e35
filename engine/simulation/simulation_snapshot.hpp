#pragma once
// Everything a Simulation needs to go on exactly as if it had never stopped: the particles'
// arrays bit for bit (store order, ids, forces of the last step), the clock and step counters,
// the positions at the last neighbour-list build (the list is rebuilt from them, so it is the
// same list), which walls are active, and every touching contact with its history. The
// integrator's predicted velocities and dashpot rates are kept too: the implicit-damping
// predictor (simulation.hpp) starts from the last ones; the other schemes set them before use.
#include <cstdint>
#include <vector>

#include "bodies/rigid_bodies.hpp"
#include "contact/contact_history.hpp"
#include "core/binary_archive.hpp"
#include "particles/particle_store.hpp"

namespace scree {

struct ContactState {
  ContactKey key;  // particle ids (pairs) or (particle id, wall index)
  ContactHistory history;
};

struct SimulationSnapshot {
  double time_s = 0.0;       // simulation clock (s)
  double time_step_s = 0.0;  // dt (s)
  double skin_m = 0.0;       // Verlet skin (m)
  std::uint64_t steps = 0, rebuilds = 0;
  ParticleArrays particles;
  std::vector<Vec3> position_at_build_m;    // moving particles, store order (m)
  std::vector<std::uint8_t> wall_active;    // per wall
  std::vector<Vec3> wall_vertices_m;        // 4 per wall (Wall::vertex_slots), after any motion
  std::vector<Vec3> wall_velocity_m_s;      // per wall
  std::vector<double> wall_moved_m;         // per wall, distance moved since the last list build
  std::vector<ContactState> pair_contacts;  // touching particle pairs
  std::vector<ContactState> wall_contacts;  // touching particle-wall contacts
  RigidBodies bodies;                       // clumps (member_index is recomputed on restore)
  // Integrator state, per particle (store order); absent (empty) in a snapshot of an older build.
  std::vector<Vec3> eval_velocity_m_s, eval_angular_velocity_rad_s;  // m/s, rad/s
  std::vector<double> damping_rate_per_s, spin_damping_rate_per_s;   // 1/s
};

void write_snapshot(ArchiveWriter& out, const SimulationSnapshot& s);
// Throws ArchiveError on a truncated or inconsistent snapshot.
SimulationSnapshot read_snapshot(ArchiveReader& in);

// Vec3 arrays as 3 doubles each (Eigen vectors are not trivially copyable by the standard's rules).
void write_vec3s(ArchiveWriter& out, const std::vector<Vec3>& v);
std::vector<Vec3> read_vec3s(ArchiveReader& in, std::uint64_t max_count);

}  // namespace scree
