#pragma once
// Rigid bodies made of moving particles of the store (clumps): each body's state, and which
// particles are its members. The members stay ordinary particles for contacts (their own radius,
// material, the pair and wall lists); the body carries the mass, the inertia and the motion.
#include <cstdint>
#include <vector>

#include "bodies/rigid_body_motion.hpp"
#include "core/vec3.hpp"
#include "particles/particle_store.hpp"

namespace scree {

struct RigidBodyInit {
  std::vector<ParticleId> member_ids;  // moving particles of the simulation's store
  double mass_kg = 0.0;
  Vec3 principal_inertia_kg_m2 = Vec3::Zero();  // about the centre of mass, in the body frame
  Vec3 center_of_mass_m = Vec3::Zero();
  Quaternion orientation = Quaternion::Identity();  // body (principal) frame -> world
  Vec3 velocity_m_s = Vec3::Zero();
  Vec3 angular_velocity_rad_s = Vec3::Zero();
  // The grain's size for observables that need one (m): half its sieve size; 0: the radius of the
  // sphere about the centre of mass that encloses the members.
  double grain_radius_m = 0.0;
};

// Structure of arrays, one entry per body; members in CSR form.
struct RigidBodies {
  std::vector<Vec3> center_of_mass_m, velocity_m_s;
  std::vector<Vec3> angular_momentum_kg_m2_s;  // world frame
  std::vector<Quaternion> orientation;
  std::vector<double> mass_kg;
  std::vector<double> grain_radius_m;  // see RigidBodyInit
  std::vector<Vec3> principal_inertia_kg_m2;
  std::vector<Vec3> force_n, torque_n_m;  // at the last force evaluation (torque about the centre of mass)
  // Body b's members are [member_start[b], member_start[b + 1]) of the member arrays.
  std::vector<std::uint32_t> member_start{0};
  std::vector<ParticleId> member_id;
  std::vector<Vec3> member_offset_m;        // each member's centre in the body frame (m)
  std::vector<std::uint32_t> member_index;  // each member's index in the store now

  std::size_t size() const { return mass_kg.size(); }
  bool empty() const { return mass_kg.empty(); }
  Vec3 angular_velocity_rad_s(std::size_t b) const {
    return rigid_angular_velocity_rad_s(orientation[b], angular_momentum_kg_m2_s[b], principal_inertia_kg_m2[b]);
  }
  // Kinetic energy of translation and of rotation of body b (J).
  double translational_energy_j(std::size_t b) const { return 0.5 * mass_kg[b] * velocity_m_s[b].squaredNorm(); }
  double rotational_energy_j(std::size_t b) const {
    return 0.5 * angular_velocity_rad_s(b).dot(angular_momentum_kg_m2_s[b]);
  }
};

}  // namespace scree
