#pragma once
// Small helpers to set up test scenes: one material, one interaction for every pair.
#include <vector>

#include "simulation/simulation.hpp"

namespace scree::test {

inline std::vector<std::vector<InteractionParameters>> uniform_interactions(std::size_t materials,
                                                                            InteractionParameters p) {
  return std::vector<std::vector<InteractionParameters>>(materials, std::vector<InteractionParameters>(materials, p));
}

inline ParticleInit sphere(const Vec3& position_m, double radius_m, double density_kg_m3,
                           const Vec3& velocity_m_s = Vec3::Zero(), std::uint16_t material = 0) {
  ParticleInit p;
  p.position_m = position_m;
  p.velocity_m_s = velocity_m_s;
  p.radius_m = radius_m;
  p.density_kg_m3 = density_kg_m3;
  p.material = material;
  return p;
}

// A large square floor wall in the plane z = 0 (normal +z), centred on the origin.
inline Wall floor_wall(double half_size_m = 10.0, std::uint16_t material = 0) {
  return Wall::rectangle(Vec3(-half_size_m, -half_size_m, 0.0), Vec3(2 * half_size_m, 0, 0),
                         Vec3(0, 2 * half_size_m, 0), material);
}

}  // namespace scree::test
