#pragma once
// What ranks send each other about particles and contacts (engine/distributed): fixed-size,
// trivially copyable records written as their bytes, so every double arrives bitwise.
#include <cstdint>
#include <string>
#include <vector>

#include "core/binary_archive.hpp"
#include "simulation/simulation_snapshot.hpp"

namespace scree {

// One particle as a store holds it, with its place in the one-process store order (`key`: the
// moving or the fixed block's index in the whole simulation) and the rank that owns it.
struct ParticleRecord {
  std::uint64_t key = 0, id = 0;
  double position_m[3], velocity_m_s[3], angular_velocity_rad_s[3], force_n[3], torque_n_m[3];
  double radius_m = 0.0, mass_kg = 0.0, inverse_mass_per_kg = 0.0, inertia_kg_m2 = 0.0, inverse_inertia_per_kg_m2 = 0.0;
  // The predictor's state (Simulation::PredictorState): what the last forces saw, the dashpot rates.
  double eval_velocity_m_s[3] = {0, 0, 0}, eval_angular_velocity_rad_s[3] = {0, 0, 0};
  double damping_rate_per_s = 0.0, spin_damping_rate_per_s = 0.0;
  std::uint16_t material = 0, species = 0;
  std::uint8_t fixed = 0, owned = 0;  // owned: the receiver owns it (else a ghost)
  std::int32_t owner_rank = 0;
  std::uint32_t wall_contacts = 0;  // how many ContactRecords of its wall contacts follow it
};

// A touching contact: particle ids (a pair) or (particle id, wall index), and its history.
struct ContactRecord {
  std::uint64_t a = 0, b = 0;
  double shear_m[3], rolling_torque_n_m[3];
};

// Particle i of a snapshot, with its predictor state where the snapshot holds one (one entry per
// particle in its eval and dashpot-rate arrays).
ParticleRecord particle_record(const SimulationSnapshot& s, std::size_t i, std::uint64_t key);
ContactRecord contact_record(const ContactState& c);
ContactState contact_state(const ContactRecord& r);

// Messages read: particles, the wall contacts of particle k at [wall_first[k], wall_first[k] +
// particles[k].wall_contacts) of wall_contacts, and pair contacts.
struct RecordMessage {
  std::vector<ParticleRecord> particles;
  std::vector<std::size_t> wall_first;
  std::vector<ContactRecord> wall_contacts;
  std::vector<ContactRecord> pair_contacts;
  void clear() {
    particles.clear();
    wall_first.clear();
    wall_contacts.clear();
    pair_contacts.clear();
  }
};

class RecordWriter {
 public:
  void particle(const ParticleRecord& r, const ContactState* wall_contacts, std::size_t count);
  void pair(const ContactRecord& r) {
    pairs_.value(r);
    ++pair_count_;
  }
  std::string take();  // the message; the writer is empty again

 private:
  ArchiveWriter particles_, pairs_;
  std::uint64_t particle_count_ = 0, pair_count_ = 0;
};

// Appends a message's contents to `into`. Throws ArchiveError on a malformed message.
void read_records(const std::string& bytes, RecordMessage& into);

// Appends record r to a snapshot's particle arrays and predictor state (moving or fixed block as
// the caller orders them).
void append_to_snapshot(const ParticleRecord& r, SimulationSnapshot& s);

}  // namespace scree
