#include "simulation/grain_state.hpp"

#include <algorithm>

namespace scree {

void gather_grain_state(const Simulation& sim, GrainState& out, bool with_contacts) {
  const ParticleStore& p = sim.particles();
  const RigidBodies& bodies = sim.rigid_bodies();
  const std::size_t nm = p.moving_count();
  const auto body_of = sim.body_of_particle();
  const bool any_bodies = !bodies.empty();
  out.position_m.clear();
  out.velocity_m_s.clear();
  out.mass_kg.clear();
  out.radius_m.clear();
  out.speed_m_s.clear();
  out.species.clear();
  out.particle.clear();
  std::vector<std::uint8_t>& flags = out.particle_contact_scratch;
  if (with_contacts) sim.contact_flags(flags);
  out.in_contact.clear();
  for (std::size_t i = 0; i < nm; ++i) {
    if (any_bodies && body_of[i] != Simulation::kNoBody) continue;
    out.position_m.push_back(p.position_m()[i]);
    out.velocity_m_s.push_back(p.velocity_m_s()[i]);
    out.mass_kg.push_back(p.mass_kg()[i]);
    out.radius_m.push_back(p.radius_m()[i]);
    out.speed_m_s.push_back(p.velocity_m_s()[i].norm());
    out.species.push_back(p.species()[i]);
    out.particle.push_back(static_cast<std::uint32_t>(i));
    if (with_contacts) out.in_contact.push_back(flags[i]);
  }
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const std::uint32_t first = bodies.member_index[bodies.member_start[b]];
    out.position_m.push_back(bodies.center_of_mass_m[b]);
    out.velocity_m_s.push_back(bodies.velocity_m_s[b]);
    out.mass_kg.push_back(bodies.mass_kg[b]);
    out.radius_m.push_back(bodies.grain_radius_m[b]);
    double fastest_m_s = 0.0;
    for (std::uint32_t k = bodies.member_start[b]; k < bodies.member_start[b + 1]; ++k)
      fastest_m_s = std::max(fastest_m_s, p.velocity_m_s()[bodies.member_index[k]].norm());
    out.speed_m_s.push_back(fastest_m_s);
    out.species.push_back(p.species()[first]);
    out.particle.push_back(first);
    if (with_contacts) {
      std::uint8_t touching = 0;
      for (std::uint32_t k = bodies.member_start[b]; k < bodies.member_start[b + 1]; ++k)
        touching = touching | flags[bodies.member_index[k]];
      out.in_contact.push_back(touching);
    }
  }
}

}  // namespace scree
