// Rigid bodies (clumps) of Simulation: attaching them, their steps, their forces, and keeping
// track of their members as the store is sorted and thinned. Every loop here runs over bodies
// or members in a fixed order (members in the order they were given), so results do not depend
// on the thread count.
#include <atomic>
#include <cmath>
#include <limits>

#include "core/parallel_for.hpp"
#include "simulation/simulation.hpp"

namespace scree {

namespace {

FieldErrors validate_body(const RigidBodyInit& b, const std::string& ptr) {
  FieldErrors errors;
  if (b.member_ids.empty()) errors.push_back({ptr + "/member_ids", "must name at least one particle"});
  if (!(b.grain_radius_m >= 0.0) || !std::isfinite(b.grain_radius_m))
    errors.push_back({ptr + "/grain_radius_m", "must be a finite number >= 0 m"});
  if (!(b.mass_kg > 0.0) || !std::isfinite(b.mass_kg))
    errors.push_back({ptr + "/mass_kg", "must be a finite number > 0 kg"});
  if (!(b.principal_inertia_kg_m2.array() > 0.0).all() || !b.principal_inertia_kg_m2.allFinite())
    errors.push_back({ptr + "/principal_inertia_kg_m2", "must be three finite numbers > 0 kg m^2"});
  if (!b.center_of_mass_m.allFinite()) errors.push_back({ptr + "/center_of_mass_m", "must be finite"});
  if (!b.velocity_m_s.allFinite()) errors.push_back({ptr + "/velocity_m_s", "must be finite"});
  if (!b.angular_velocity_rad_s.allFinite()) errors.push_back({ptr + "/angular_velocity_rad_s", "must be finite"});
  const double norm = b.orientation.norm();
  if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-6)
    errors.push_back({ptr + "/orientation", "must be a finite unit quaternion"});
  return errors;
}

}  // namespace

void Simulation::attach_rigid_bodies(std::vector<RigidBodyInit> inits) {
  const std::size_t nm = particles_.moving_count();
  // Where each moving particle's id is, and which body claims it.
  index_moving_ids();
  const std::vector<std::uint32_t>& index_by_id = index_of_id_;
  std::vector<std::uint32_t> claimed(nm, kNoBody);
  for (std::size_t i = 0; i < nm; ++i)
    if (!body_of_particle_.empty() && body_of_particle_[i] != kNoBody) claimed[i] = body_of_particle_[i];
  const std::size_t first_new = bodies_.size();
  FieldErrors errors;
  for (std::size_t b = 0; b < inits.size(); ++b) {
    const std::string ptr = "/bodies/" + std::to_string(b);
    for (auto& e : validate_body(inits[b], ptr)) errors.push_back(e);
    for (std::size_t k = 0; k < inits[b].member_ids.size(); ++k) {
      const ParticleId id = inits[b].member_ids[k];
      const std::string mptr = ptr + "/member_ids/" + std::to_string(k);
      if (id >= index_by_id.size() || index_by_id[id] == kNoBody) {
        errors.push_back({mptr, "particle " + std::to_string(id) + " is not a moving particle of the simulation"});
      } else if (claimed[index_by_id[id]] != kNoBody) {
        errors.push_back({mptr, "particle " + std::to_string(id) + " is already a member of a body"});
      } else {
        claimed[index_by_id[id]] = static_cast<std::uint32_t>(first_new + b);
      }
    }
  }
  throw_if_any(std::move(errors));

  const auto x = particles_.position_m();
  const auto r = particles_.radius_m();
  for (RigidBodyInit& init : inits) {
    bodies_.center_of_mass_m.push_back(init.center_of_mass_m);
    bodies_.velocity_m_s.push_back(init.velocity_m_s);
    bodies_.orientation.push_back(init.orientation.normalized());
    bodies_.mass_kg.push_back(init.mass_kg);
    bodies_.principal_inertia_kg_m2.push_back(init.principal_inertia_kg_m2);
    // L = R I R^T omega.
    const Quaternion& q = bodies_.orientation.back();
    const Vec3 body_omega = q.conjugate() * init.angular_velocity_rad_s;
    bodies_.angular_momentum_kg_m2_s.push_back(q * Vec3(init.principal_inertia_kg_m2.cwiseProduct(body_omega)));
    bodies_.force_n.push_back(Vec3::Zero());
    bodies_.torque_n_m.push_back(Vec3::Zero());
    // Each member's share of the mass: its sphere's share of the members' sphere volumes.
    double volume_sum = 0.0;
    for (const ParticleId id : init.member_ids) volume_sum += std::pow(r[index_by_id[id]], 3);
    for (const ParticleId id : init.member_ids) {
      const std::uint32_t i = index_by_id[id];
      bodies_.member_id.push_back(id);
      bodies_.member_index.push_back(i);
      bodies_.member_offset_m.push_back(q.conjugate() * Vec3(x[i] - init.center_of_mass_m));
      particles_.make_rigid_member(i, init.mass_kg * std::pow(r[i], 3) / volume_sum);
    }
    bodies_.member_start.push_back(static_cast<std::uint32_t>(bodies_.member_id.size()));
    double enclosing_m = 0.0;
    for (const ParticleId id : init.member_ids) {
      const std::uint32_t i = index_by_id[id];
      enclosing_m = std::max(enclosing_m, (x[i] - init.center_of_mass_m).norm() + r[i]);
    }
    bodies_.grain_radius_m.push_back(init.grain_radius_m > 0.0 ? init.grain_radius_m : enclosing_m);
  }
  index_body_members();
  // The members' positions and velocities from their bodies (an exact placement).
  const double no_limit = std::numeric_limits<double>::infinity();
  kick_and_drift_bodies(0.0, false, no_limit);
  refresh();
}

std::size_t Simulation::grain_count() const {
  return particles_.moving_count() - bodies_.member_id.size() + bodies_.size();
}

void Simulation::index_moving_ids() {
  const std::size_t nm = particles_.moving_count();
  const auto ids = particles_.id();
  ParticleId max_id = 0;
  for (std::size_t i = 0; i < nm; ++i) max_id = std::max(max_id, ids[i]);
  index_of_id_.assign(nm ? max_id + 1 : 0, kNoBody);
  for (std::size_t i = 0; i < nm; ++i) index_of_id_[ids[i]] = static_cast<std::uint32_t>(i);
}

void Simulation::index_body_members() {
  index_moving_ids();
  body_of_particle_.assign(particles_.moving_count(), kNoBody);
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    for (std::uint32_t k = bodies_.member_start[b]; k < bodies_.member_start[b + 1]; ++k) {
      const ParticleId id = bodies_.member_id[k];
      const std::uint32_t i = id < index_of_id_.size() ? index_of_id_[id] : kNoBody;
      if (i == kNoBody || body_of_particle_[i] != kNoBody)  // only a corrupt snapshot gets here
        throw InvalidInput(
            FieldErrors{{"/bodies/" + std::to_string(b) + "/member_ids",
                         "particle " + std::to_string(id) + " is no moving particle or is in two bodies"}});
      bodies_.member_index[k] = i;
      body_of_particle_[i] = static_cast<std::uint32_t>(b);
    }
  }
}

bool Simulation::kick_and_drift_bodies(double dt_s, bool synchronized, double limit2_m2) {
  const double half = 0.5 * dt_s;
  auto x = particles_.position_m();
  auto v = particles_.velocity_m_s();
  auto w = particles_.angular_velocity_rad_s();
  RigidBodies& B = bodies_;
  std::atomic<bool> moved_far{false};
  parallel_for_static(B.size(), use_team(B.size(), settings_.parallel_min_items), [&](std::size_t b) {
    const Vec3 dv = (half / B.mass_kg[b]) * B.force_n[b];
    const Vec3 dl = half * B.torque_n_m[b];
    B.velocity_m_s[b] += dv;
    B.angular_momentum_kg_m2_s[b] += dl;
    B.center_of_mass_m[b] += dt_s * B.velocity_m_s[b];
    if (dt_s > 0.0)
      rotate_free_rigid_body(B.orientation[b], B.angular_momentum_kg_m2_s[b], B.principal_inertia_kg_m2[b], dt_s);
    // The rotation matrix once: omega = R I^-1 R^T L, the members' arms R b.
    const Eigen::Matrix3d rotation = B.orientation[b].toRotationMatrix();
    const Vec3 inverse_inertia = B.principal_inertia_kg_m2[b].cwiseInverse();
    auto omega_of = [&](const Vec3& l) {
      return Vec3(rotation * Vec3((rotation.transpose() * l).cwiseProduct(inverse_inertia)));
    };
    const Vec3 omega = omega_of(B.angular_momentum_kg_m2_s[b]);
    // What the next forces see: the predicted full-step velocities (synchronised scheme) or the
    // half-step ones (standard velocity Verlet), as for particles.
    const Vec3 eval_v = synchronized ? Vec3(B.velocity_m_s[b] + dv) : B.velocity_m_s[b];
    const Vec3 eval_omega = synchronized ? omega_of(B.angular_momentum_kg_m2_s[b] + dl) : omega;
    bool far = false;
    for (std::uint32_t k = B.member_start[b]; k < B.member_start[b + 1]; ++k) {
      const std::uint32_t i = B.member_index[k];
      const Vec3 arm = rotation * B.member_offset_m[k];
      x[i] = B.center_of_mass_m[b] + arm;
      v[i] = B.velocity_m_s[b] + omega.cross(arm);
      w[i] = omega;
      eval_velocity_m_s_[i] = eval_v + eval_omega.cross(arm);
      eval_angular_velocity_rad_s_[i] = eval_omega;
      if (i < position_at_build_m_.size() && (x[i] - position_at_build_m_[i]).squaredNorm() > limit2_m2) far = true;
    }
    if (far) moved_far.store(true, std::memory_order_relaxed);
  });
  return moved_far.load(std::memory_order_relaxed);
}

void Simulation::gather_body_forces(double half_kick_dt_s) {
  const auto x = particles_.position_m();
  auto v = particles_.velocity_m_s();
  auto w = particles_.angular_velocity_rad_s();
  const auto f = particles_.force_n();
  const auto t = particles_.torque_n_m();
  const auto m = particles_.mass_kg();
  const Vec3 g = settings_.gravity_m_s2;
  RigidBodies& B = bodies_;
  parallel_for_static(B.size(), use_team(B.size(), settings_.parallel_min_items), [&](std::size_t b) {
    // A member's force less its weight is what its contacts (and drag) exert on it; the body's
    // weight acts at its centre of mass.
    Vec3 force = B.mass_kg[b] * g;
    Vec3 torque = Vec3::Zero();
    for (std::uint32_t k = B.member_start[b]; k < B.member_start[b + 1]; ++k) {
      const std::uint32_t i = B.member_index[k];
      const Vec3 contact = f[i] - m[i] * g;
      force += contact;
      torque += t[i] + (x[i] - B.center_of_mass_m[b]).cross(contact);
    }
    B.force_n[b] = force;
    B.torque_n_m[b] = torque;
    if (half_kick_dt_s <= 0.0) return;
    B.velocity_m_s[b] += (half_kick_dt_s / B.mass_kg[b]) * force;
    B.angular_momentum_kg_m2_s[b] += half_kick_dt_s * torque;
    const Vec3 omega = B.angular_velocity_rad_s(b);
    for (std::uint32_t k = B.member_start[b]; k < B.member_start[b + 1]; ++k) {
      const std::uint32_t i = B.member_index[k];
      v[i] = B.velocity_m_s[b] + omega.cross(Vec3(x[i] - B.center_of_mass_m[b]));
      w[i] = omega;
    }
  });
}

void Simulation::remove_flagged_bodies(std::vector<std::uint8_t>& flags) {
  RigidBodies kept;
  kept.member_start = {0};
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    bool gone = false;
    for (std::uint32_t k = bodies_.member_start[b]; k < bodies_.member_start[b + 1]; ++k)
      gone = gone || flags[bodies_.member_index[k]] != 0;
    if (gone) {
      for (std::uint32_t k = bodies_.member_start[b]; k < bodies_.member_start[b + 1]; ++k)
        flags[bodies_.member_index[k]] = 1;
      continue;
    }
    kept.center_of_mass_m.push_back(bodies_.center_of_mass_m[b]);
    kept.velocity_m_s.push_back(bodies_.velocity_m_s[b]);
    kept.angular_momentum_kg_m2_s.push_back(bodies_.angular_momentum_kg_m2_s[b]);
    kept.orientation.push_back(bodies_.orientation[b]);
    kept.mass_kg.push_back(bodies_.mass_kg[b]);
    kept.grain_radius_m.push_back(bodies_.grain_radius_m[b]);
    kept.principal_inertia_kg_m2.push_back(bodies_.principal_inertia_kg_m2[b]);
    kept.force_n.push_back(bodies_.force_n[b]);
    kept.torque_n_m.push_back(bodies_.torque_n_m[b]);
    for (std::uint32_t k = bodies_.member_start[b]; k < bodies_.member_start[b + 1]; ++k) {
      kept.member_id.push_back(bodies_.member_id[k]);
      kept.member_offset_m.push_back(bodies_.member_offset_m[k]);
      kept.member_index.push_back(bodies_.member_index[k]);
    }
    kept.member_start.push_back(static_cast<std::uint32_t>(kept.member_id.size()));
  }
  bodies_ = std::move(kept);
}

}  // namespace scree
