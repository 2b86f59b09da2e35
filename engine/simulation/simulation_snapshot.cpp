#include "simulation/simulation_snapshot.hpp"

#include <limits>

namespace scree {
namespace {

// Far above any run this engine can hold in memory; a larger count means a corrupt file.
constexpr std::uint64_t kMaxEntries = std::uint64_t{1} << 34;

void write_contacts(ArchiveWriter& out, const std::vector<ContactState>& contacts) {
  std::vector<std::uint64_t> keys;
  std::vector<double> values;
  keys.reserve(2 * contacts.size());
  values.reserve(6 * contacts.size());
  for (const ContactState& c : contacts) {
    keys.push_back(c.key.a);
    keys.push_back(c.key.b);
    for (int k = 0; k < 3; ++k) values.push_back(c.history.shear_m[k]);
    for (int k = 0; k < 3; ++k) values.push_back(c.history.rolling_torque_n_m[k]);
  }
  out.vector(keys);
  out.vector(values);
}

std::vector<ContactState> read_contacts(ArchiveReader& in) {
  const auto keys = in.vector<std::uint64_t>(2 * kMaxEntries);
  const auto values = in.vector<double>(6 * kMaxEntries);
  if (keys.size() % 2 != 0 || values.size() != 3 * keys.size()) in.fail("contact keys and histories differ in count");
  std::vector<ContactState> contacts(keys.size() / 2);
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    contacts[i].key = {keys[2 * i], keys[2 * i + 1]};
    contacts[i].history.shear_m = Vec3(values[6 * i], values[6 * i + 1], values[6 * i + 2]);
    contacts[i].history.rolling_torque_n_m = Vec3(values[6 * i + 3], values[6 * i + 4], values[6 * i + 5]);
  }
  return contacts;
}

void write_bodies(ArchiveWriter& out, const RigidBodies& b) {
  for (const auto* v : {&b.center_of_mass_m, &b.velocity_m_s, &b.angular_momentum_kg_m2_s, &b.principal_inertia_kg_m2,
                        &b.force_n, &b.torque_n_m, &b.member_offset_m})
    write_vec3s(out, *v);
  std::vector<double> quaternions;
  for (const Quaternion& q : b.orientation) quaternions.insert(quaternions.end(), {q.w(), q.x(), q.y(), q.z()});
  out.vector(quaternions);
  out.vector(b.mass_kg);
  out.vector(b.grain_radius_m);
  out.vector(b.member_start);
  out.vector(b.member_id);
}

RigidBodies read_bodies(ArchiveReader& in) {
  RigidBodies b;
  for (auto* v : {&b.center_of_mass_m, &b.velocity_m_s, &b.angular_momentum_kg_m2_s, &b.principal_inertia_kg_m2,
                  &b.force_n, &b.torque_n_m, &b.member_offset_m})
    *v = read_vec3s(in, kMaxEntries);
  const auto quaternions = in.vector<double>(4 * kMaxEntries);
  for (std::size_t k = 0; k + 3 < quaternions.size(); k += 4)
    b.orientation.emplace_back(quaternions[k], quaternions[k + 1], quaternions[k + 2], quaternions[k + 3]);
  b.mass_kg = in.vector<double>(kMaxEntries);
  b.grain_radius_m = in.vector<double>(kMaxEntries);
  b.member_start = in.vector<std::uint32_t>(kMaxEntries);
  b.member_id = in.vector<ParticleId>(kMaxEntries);
  const std::size_t n = b.mass_kg.size();
  bool ok = quaternions.size() == 4 * n && b.grain_radius_m.size() == n && b.member_start.size() == n + 1 &&
            b.member_start.front() == 0 && b.member_start.back() == b.member_id.size() &&
            b.member_offset_m.size() == b.member_id.size();
  for (const auto* v : {&b.center_of_mass_m, &b.velocity_m_s, &b.angular_momentum_kg_m2_s, &b.principal_inertia_kg_m2,
                        &b.force_n, &b.torque_n_m})
    ok = ok && v->size() == n;
  for (std::size_t k = 0; ok && k < n; ++k) ok = b.member_start[k] < b.member_start[k + 1];
  if (!ok) in.fail("the rigid bodies' arrays differ in length");
  b.member_index.assign(b.member_id.size(), 0);
  return b;
}

}  // namespace

void write_vec3s(ArchiveWriter& out, const std::vector<Vec3>& v) {
  std::vector<double> flat;
  flat.reserve(3 * v.size());
  for (const Vec3& x : v) flat.insert(flat.end(), {x.x(), x.y(), x.z()});
  out.vector(flat);
}

std::vector<Vec3> read_vec3s(ArchiveReader& in, std::uint64_t max_count) {
  const auto flat = in.vector<double>(3 * max_count);
  if (flat.size() % 3 != 0) in.fail("a vector array whose length is not a multiple of 3");
  std::vector<Vec3> v(flat.size() / 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
  return v;
}

void write_snapshot(ArchiveWriter& out, const SimulationSnapshot& s) {
  out.value(s.time_s);
  out.value(s.time_step_s);
  out.value(s.skin_m);
  out.value(s.steps);
  out.value(s.rebuilds);
  const ParticleArrays& p = s.particles;
  out.value<std::uint64_t>(p.moving_count);
  out.value<std::uint64_t>(p.next_id);
  for (const auto* v : {&p.position_m, &p.velocity_m_s, &p.angular_velocity_rad_s, &p.force_n, &p.torque_n_m})
    write_vec3s(out, *v);
  for (const auto* v :
       {&p.radius_m, &p.mass_kg, &p.inverse_mass_per_kg, &p.inertia_kg_m2, &p.inverse_inertia_per_kg_m2})
    out.vector(*v);
  out.vector(p.material);
  out.vector(p.species);
  out.vector(p.id);
  write_vec3s(out, s.position_at_build_m);
  out.vector(s.wall_active);
  write_vec3s(out, s.wall_vertices_m);
  write_vec3s(out, s.wall_velocity_m_s);
  out.vector(s.wall_moved_m);
  write_contacts(out, s.pair_contacts);
  write_contacts(out, s.wall_contacts);
  write_bodies(out, s.bodies);
  write_vec3s(out, s.eval_velocity_m_s);
  write_vec3s(out, s.eval_angular_velocity_rad_s);
  out.vector(s.damping_rate_per_s);
  out.vector(s.spin_damping_rate_per_s);
}

SimulationSnapshot read_snapshot(ArchiveReader& in) {
  SimulationSnapshot s;
  s.time_s = in.value<double>();
  s.time_step_s = in.value<double>();
  s.skin_m = in.value<double>();
  s.steps = in.value<std::uint64_t>();
  s.rebuilds = in.value<std::uint64_t>();
  ParticleArrays& p = s.particles;
  p.moving_count = in.value<std::uint64_t>();
  p.next_id = in.value<std::uint64_t>();
  for (auto* v : {&p.position_m, &p.velocity_m_s, &p.angular_velocity_rad_s, &p.force_n, &p.torque_n_m})
    *v = read_vec3s(in, kMaxEntries);
  for (auto* v : {&p.radius_m, &p.mass_kg, &p.inverse_mass_per_kg, &p.inertia_kg_m2, &p.inverse_inertia_per_kg_m2})
    *v = in.vector<double>(kMaxEntries);
  p.material = in.vector<std::uint16_t>(kMaxEntries);
  p.species = in.vector<std::uint16_t>(kMaxEntries);
  p.id = in.vector<ParticleId>(kMaxEntries);
  s.position_at_build_m = read_vec3s(in, kMaxEntries);
  s.wall_active = in.vector<std::uint8_t>(kMaxEntries);
  s.wall_vertices_m = read_vec3s(in, kMaxEntries);
  s.wall_velocity_m_s = read_vec3s(in, kMaxEntries);
  s.wall_moved_m = in.vector<double>(kMaxEntries);
  if (s.wall_vertices_m.size() != 4 * s.wall_active.size() || s.wall_velocity_m_s.size() != s.wall_active.size() ||
      s.wall_moved_m.size() != s.wall_active.size())
    in.fail("the wall arrays differ in length");
  s.pair_contacts = read_contacts(in);
  s.wall_contacts = read_contacts(in);
  s.bodies = read_bodies(in);
  // The integrator state came last and later: a payload that ends here has none.
  if (!in.at_end()) {
    s.eval_velocity_m_s = read_vec3s(in, kMaxEntries);
    s.eval_angular_velocity_rad_s = read_vec3s(in, kMaxEntries);
    s.damping_rate_per_s = in.vector<double>(kMaxEntries);
    s.spin_damping_rate_per_s = in.vector<double>(kMaxEntries);
    const std::size_t n = s.particles.position_m.size();
    for (const std::size_t size : {s.eval_velocity_m_s.size(), s.eval_angular_velocity_rad_s.size(),
                                   s.damping_rate_per_s.size(), s.spin_damping_rate_per_s.size()})
      if (size != n) in.fail("the integrator state does not match the particles");
  }
  if (s.position_at_build_m.size() != p.moving_count) in.fail("the build positions do not match the moving particles");
  if (!(s.time_step_s > 0.0) || !(s.skin_m > 0.0) || !std::isfinite(s.time_s))
    in.fail("a non-positive time step or skin, or a non-finite clock");
  return s;
}

}  // namespace scree
