#pragma once
// The input of every flume observable: a read-only view of the moving grains in channel
// coordinates (see docs/observables.md). The mapping from 3D positions to channel coordinates
// lives elsewhere; observables never see the flume geometry.
//
// Channel coordinates of a grain:
//   x_m      curvilinear distance along the bed; 0 at the start of the last (horizontal) segment,
//            negative upstream, positive downstream (the paper's x on the horizontal part);
//   height_m height of the grain centre above the local bed, measured normal to the bed.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace scree {

struct GrainSample {
  std::span<const double> x_m;               // along the bed (m)
  std::span<const double> height_m;          // centre above the bed, bed-normal (m)
  std::span<const double> mass_kg;           // (kg), > 0
  std::span<const double> radius_m;          // (m), > 0
  std::span<const double> speed_m_s;         // |v| (m/s)
  std::span<const std::uint16_t> species;    // index into species_names
  std::span<const std::uint8_t> in_contact;  // 1 if touching any grain, base sphere or wall
  // Optional: along-channel (downstream) velocity component (m/s); empty when not needed.
  // Required by the station velocity and force (stations.hpp).
  std::span<const double> velocity_x_m_s;
  // Species names; the index is the species id. Names must be unique and not "all".
  std::span<const std::string> species_names;

  std::size_t size() const { return x_m.size(); }
  std::size_t species_count() const { return species_names.size(); }
  bool has_velocity_x() const { return !velocity_x_m_s.empty(); }

  // True when every per-grain span has size() entries (velocity_x_m_s may be empty instead)
  // and every species id names a species. A sample that fails this is a programmer error.
  bool consistent() const {
    const std::size_t n = size();
    if (height_m.size() != n || mass_kg.size() != n || radius_m.size() != n || speed_m_s.size() != n ||
        species.size() != n || in_contact.size() != n)
      return false;
    if (!velocity_x_m_s.empty() && velocity_x_m_s.size() != n) return false;
    for (const std::uint16_t s : species)
      if (s >= species_names.size()) return false;
    return true;
  }
};

}  // namespace scree
