#include "scenario/channel_sample.hpp"

#include <cmath>

namespace scree {

void ChannelSample::update(const Simulation& sim, const FlumeProfile& profile,
                           const std::vector<std::string>& species_names) {
  const ParticleStore& p = sim.particles();
  const std::size_t n = p.moving_count();
  x_m_.resize(n);
  height_m_.resize(n);
  mass_kg_.resize(n);
  radius_m_.resize(n);
  speed_m_s_.resize(n);
  velocity_x_m_s_.resize(n);
  species_.resize(n);
  sim.contact_flags(in_contact_);
  const auto x = p.position_m();
  const auto v = p.velocity_m_s();
  max_speed_m_s_ = 0.0;
  all_finite_ = true;
  for (std::size_t i = 0; i < n; ++i) {
    if (!x[i].allFinite() || !v[i].allFinite()) {
      all_finite_ = false;
      x_m_[i] = height_m_[i] = speed_m_s_[i] = velocity_x_m_s_[i] = 0.0;
    } else {
      const ChannelPoint c = profile.to_channel(x[i]);
      x_m_[i] = c.x_m;
      height_m_[i] = c.height_m;
      speed_m_s_[i] = v[i].norm();
      velocity_x_m_s_[i] = v[i].dot(profile.downstream_direction(c.segment));
    }
    mass_kg_[i] = p.mass_kg()[i];
    radius_m_[i] = p.radius_m()[i];
    species_[i] = p.species()[i];
    max_speed_m_s_ = std::max(max_speed_m_s_, speed_m_s_[i]);
  }
  view_ = GrainSample{
      x_m_,        height_m_,       mass_kg_,
      radius_m_,   speed_m_s_,      species_,
      in_contact_, velocity_x_m_s_, std::span<const std::string>(species_names.data(), species_names.size())};
}

}  // namespace scree
