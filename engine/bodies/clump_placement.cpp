#include "bodies/clump_placement.hpp"

namespace scree {

ClumpPlacement place_clump(const ClumpShape& shape, const ClumpMassProperties& props, double density_kg_m3,
                           const ClumpPose& pose, std::uint16_t material, std::uint16_t species) {
  ClumpPlacement out;
  for (std::size_t k = 0; k < shape.size(); ++k) {
    ParticleInit p;
    const Vec3 arm_m = pose.orientation * props.member_offset_m[k];
    p.position_m = pose.center_of_mass_m + arm_m;
    p.velocity_m_s = pose.velocity_m_s + pose.angular_velocity_rad_s.cross(arm_m);
    p.angular_velocity_rad_s = pose.angular_velocity_rad_s;
    p.radius_m = shape.radius_m[k];
    p.density_kg_m3 = density_kg_m3;  // the store's sphere mass is replaced by the member's share
    p.material = material;
    p.species = species;
    out.members.push_back(p);
  }
  out.body.mass_kg = density_kg_m3 * props.volume_m3;
  out.body.principal_inertia_kg_m2 = density_kg_m3 * props.principal_moments_m5;
  out.body.center_of_mass_m = pose.center_of_mass_m;
  out.body.orientation = pose.orientation;
  out.body.velocity_m_s = pose.velocity_m_s;
  out.body.angular_velocity_rad_s = pose.angular_velocity_rad_s;
  return out;
}

std::vector<RigidBodyInit> add_clumps(ParticleStore& store, const std::vector<ClumpPlacement>& clumps) {
  std::vector<RigidBodyInit> bodies;
  bodies.reserve(clumps.size());
  for (const ClumpPlacement& c : clumps) {
    RigidBodyInit body = c.body;
    body.member_ids.clear();
    for (const ParticleInit& p : c.members) body.member_ids.push_back(store.add(p));
    bodies.push_back(std::move(body));
  }
  return bodies;
}

}  // namespace scree
