#pragma once
// A clump put into the world: its member spheres as particles to add to a store, and the rigid
// body that joins them (for Simulation::attach_rigid_bodies).
#include <vector>

#include "bodies/clump_shape.hpp"
#include "bodies/rigid_bodies.hpp"
#include "particles/particle_store.hpp"

namespace scree {

struct ClumpPose {
  Vec3 center_of_mass_m = Vec3::Zero();
  Quaternion orientation = Quaternion::Identity();  // the principal frame -> world
  Vec3 velocity_m_s = Vec3::Zero();
  Vec3 angular_velocity_rad_s = Vec3::Zero();
};

struct ClumpPlacement {
  std::vector<ParticleInit> members;
  RigidBodyInit body;  // member_ids empty until the members are added (add_clumps)
};

// The clump of `shape` (mass properties `props` from clump_mass_properties) of this density
// (kg/m^3) at this pose. Each member moves with the body (v + omega x r).
ClumpPlacement place_clump(const ClumpShape& shape, const ClumpMassProperties& props, double density_kg_m3,
                           const ClumpPose& pose, std::uint16_t material = 0, std::uint16_t species = 0);

// Adds the members of each placement to the store; returns the bodies with their member ids.
std::vector<RigidBodyInit> add_clumps(ParticleStore& store, const std::vector<ClumpPlacement>& clumps);

}  // namespace scree
