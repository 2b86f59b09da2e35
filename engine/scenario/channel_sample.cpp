#include "scenario/channel_sample.hpp"

#include <cmath>

namespace scree {

void ChannelSample::update(const Simulation& sim, const FlumeProfile& profile,
                           const std::vector<std::string>& species_names) {
  gather_grain_state(sim, grains_, true);
  const std::size_t n = grains_.size();
  x_m_.resize(n);
  height_m_.resize(n);
  speed_m_s_.resize(n);
  velocity_x_m_s_.resize(n);
  const auto& x = grains_.position_m;
  const auto& v = grains_.velocity_m_s;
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
      speed_m_s_[i] = grains_.speed_m_s[i];
      velocity_x_m_s_[i] = v[i].dot(profile.downstream_direction(c.segment));
    }
    max_speed_m_s_ = std::max(max_speed_m_s_, speed_m_s_[i]);
  }
  view_ = GrainSample{x_m_,
                      height_m_,
                      grains_.mass_kg,
                      grains_.radius_m,
                      speed_m_s_,
                      grains_.species,
                      grains_.in_contact,
                      velocity_x_m_s_,
                      std::span<const std::string>(species_names.data(), species_names.size())};
}

}  // namespace scree
