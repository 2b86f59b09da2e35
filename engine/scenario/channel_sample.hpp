#pragma once
// The moving grains of a simulation (a clump counts once) in channel coordinates (x along the bed, height normal to
// it), as the observables read them. Owns the arrays that the GrainSample view points into.
#include <cstdint>
#include <string>
#include <vector>

#include "flume/flume_profile.hpp"
#include "observables/grain_sample.hpp"
#include "simulation/grain_state.hpp"
#include "simulation/simulation.hpp"

namespace scree {

class ChannelSample {
 public:
  // Fills the arrays from the simulation's moving particles; the view stays valid until the next
  // update() or the destruction of this object or of species_names.
  void update(const Simulation& sim, const FlumeProfile& profile, const std::vector<std::string>& species_names);
  const GrainSample& view() const { return view_; }
  double max_speed_m_s() const { return max_speed_m_s_; }
  bool all_finite() const { return all_finite_; }

 private:
  GrainState grains_;  // one entry per grain (a clump counts once)
  std::vector<double> x_m_, height_m_, speed_m_s_, velocity_x_m_s_;
  GrainSample view_;
  double max_speed_m_s_ = 0.0;
  bool all_finite_ = true;
};

}  // namespace scree
