#include "distributed/particle_records.hpp"

namespace scree {

namespace {

void put(double (&to)[3], const Vec3& v) {
  to[0] = v.x();
  to[1] = v.y();
  to[2] = v.z();
}

Vec3 get(const double (&from)[3]) { return Vec3(from[0], from[1], from[2]); }

}  // namespace

ParticleRecord particle_record(const SimulationSnapshot& s, std::size_t i, std::uint64_t key) {
  const ParticleArrays& p = s.particles;
  ParticleRecord r;
  r.key = key;
  r.id = p.id[i];
  put(r.position_m, p.position_m[i]);
  put(r.velocity_m_s, p.velocity_m_s[i]);
  put(r.angular_velocity_rad_s, p.angular_velocity_rad_s[i]);
  put(r.force_n, p.force_n[i]);
  put(r.torque_n_m, p.torque_n_m[i]);
  r.radius_m = p.radius_m[i];
  r.mass_kg = p.mass_kg[i];
  r.inverse_mass_per_kg = p.inverse_mass_per_kg[i];
  r.inertia_kg_m2 = p.inertia_kg_m2[i];
  r.inverse_inertia_per_kg_m2 = p.inverse_inertia_per_kg_m2[i];
  r.material = p.material[i];
  r.species = p.species[i];
  r.fixed = i >= p.moving_count;
  if (s.eval_velocity_m_s.size() == p.id.size() && s.damping_rate_per_s.size() == p.id.size()) {
    put(r.eval_velocity_m_s, s.eval_velocity_m_s[i]);
    put(r.eval_angular_velocity_rad_s, s.eval_angular_velocity_rad_s[i]);
    r.damping_rate_per_s = s.damping_rate_per_s[i];
    r.spin_damping_rate_per_s = s.spin_damping_rate_per_s[i];
  }
  return r;
}

ContactRecord contact_record(const ContactState& c) {
  ContactRecord r;
  r.a = c.key.a;
  r.b = c.key.b;
  put(r.shear_m, c.history.shear_m);
  put(r.rolling_torque_n_m, c.history.rolling_torque_n_m);
  return r;
}

ContactState contact_state(const ContactRecord& r) {
  ContactState c;
  c.key = {r.a, r.b};
  c.history.shear_m = get(r.shear_m);
  c.history.rolling_torque_n_m = get(r.rolling_torque_n_m);
  return c;
}

void RecordWriter::particle(const ParticleRecord& r, const ContactState* wall_contacts, std::size_t count) {
  ParticleRecord copy = r;
  copy.wall_contacts = static_cast<std::uint32_t>(count);
  particles_.value(copy);
  for (std::size_t k = 0; k < count; ++k) particles_.value(contact_record(wall_contacts[k]));
  ++particle_count_;
}

std::string RecordWriter::take() {
  ArchiveWriter out;
  out.value(particle_count_);
  std::string bytes = out.take();
  bytes += particles_.take();
  ArchiveWriter count;
  count.value(pair_count_);
  bytes += count.take();
  bytes += pairs_.take();
  particles_ = ArchiveWriter();
  pairs_ = ArchiveWriter();
  particle_count_ = pair_count_ = 0;
  return bytes;
}

void read_records(const std::string& bytes, RecordMessage& into) {
  ArchiveReader in(bytes, "a message between ranks");
  const auto particles = in.value<std::uint64_t>();
  for (std::uint64_t k = 0; k < particles; ++k) {
    into.particles.push_back(in.value<ParticleRecord>());
    into.wall_first.push_back(into.wall_contacts.size());
    for (std::uint32_t c = 0; c < into.particles.back().wall_contacts; ++c)
      into.wall_contacts.push_back(in.value<ContactRecord>());
  }
  const auto pairs = in.value<std::uint64_t>();
  for (std::uint64_t k = 0; k < pairs; ++k) into.pair_contacts.push_back(in.value<ContactRecord>());
  if (!in.at_end()) in.fail("bytes after the last record");
}

void append_to_snapshot(const ParticleRecord& r, SimulationSnapshot& s) {
  ParticleArrays& p = s.particles;
  p.position_m.push_back(get(r.position_m));
  p.velocity_m_s.push_back(get(r.velocity_m_s));
  p.angular_velocity_rad_s.push_back(get(r.angular_velocity_rad_s));
  p.force_n.push_back(get(r.force_n));
  p.torque_n_m.push_back(get(r.torque_n_m));
  p.radius_m.push_back(r.radius_m);
  p.mass_kg.push_back(r.mass_kg);
  p.inverse_mass_per_kg.push_back(r.inverse_mass_per_kg);
  p.inertia_kg_m2.push_back(r.inertia_kg_m2);
  p.inverse_inertia_per_kg_m2.push_back(r.inverse_inertia_per_kg_m2);
  p.material.push_back(r.material);
  p.species.push_back(r.species);
  p.id.push_back(r.id);
  s.eval_velocity_m_s.push_back(get(r.eval_velocity_m_s));
  s.eval_angular_velocity_rad_s.push_back(get(r.eval_angular_velocity_rad_s));
  s.damping_rate_per_s.push_back(r.damping_rate_per_s);
  s.spin_damping_rate_per_s.push_back(r.spin_damping_rate_per_s);
}

}  // namespace scree
