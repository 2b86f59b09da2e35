// The contact loops of Simulation: per pair (in parallel, each pair writes only its own slots),
// then a per-particle gather in a fixed order, so results are bitwise identical for any number
// of threads. Sub-models run in a fixed order: geometry -> normal -> tangential -> rolling.
#include <cmath>


#include "contact/cohesion_sjkr.hpp"
#include "contact/normal_hertz.hpp"
#include "contact/rolling_resistance.hpp"
#include "contact/tangential_history.hpp"
#include "simulation.hpp"

namespace scree {

template <class Rolling>
void Simulation::pair_forces(double history_dt) {
  const std::size_t np = pairs_.size();
  const std::size_t nm = particles_.moving_count();
  const auto x = particles_.position_m();
  const auto r = particles_.radius_m();
  const auto m = particles_.mass_kg();
  const auto mat = particles_.material();
  const bool pull = allows_pull(settings_.damping_model);
  const Vec3* ve = eval_velocity_m_s_.data();
  const Vec3* we = eval_angular_velocity_rad_s_.data();

#pragma omp parallel for schedule(static) if(np >= settings_.parallel_min_items)
  for (std::size_t k = 0; k < np; ++k) {
    const std::uint32_t i = pairs_.owner[k];
    const std::uint32_t j = pairs_.partner[k];
    const Vec3 d = x[i] - x[j];
    const double r_sum = r[i] + r[j];
    const double dist2 = d.squaredNorm();
    if (dist2 >= r_sum * r_sum) {
      // Open: the gather skips it by its flag, so its force slots need no writing.
      if (pair_touching_[k]) {
        pair_touching_[k] = 0;
        if (j < nm) partner_touching_[pairs_.partner_slot[k]] = 0;
        pair_history_[k] = ContactHistory{};
      }
      continue;
    }
    pair_touching_[k] = 1;
    const double dist = std::sqrt(dist2);
    const Vec3 n = d / dist;  // from partner j to owner i
    const double overlap = r_sum - dist;
    const double arm_i = r[i] - 0.5 * overlap;  // centre to contact point
    const double arm_j = r[j] - 0.5 * overlap;
    const double r_eff = r[i] * r[j] / r_sum;
    // A fixed partner has infinite mass: the effective mass is the moving particle's own.
    const double m_eff = j >= nm ? m[i] : m[i] * m[j] / (m[i] + m[j]);
    const Vec3 v_rel = ve[i] - ve[j] - (arm_i * we[i] + arm_j * we[j]).cross(n);
    const double vn = v_rel.dot(n);
    const Vec3 vt = v_rel - vn * n;
    const PairCoefficients& c = pairs_table_(mat[i], mat[j]);

    const NormalContact normal = hertz_normal(overlap, vn, r_eff, m_eff, c, pull);
    ContactHistory& h = pair_history_[k];
    const Vec3 ft = tangential_history_force(h.shear_m, n, vt, history_dt, normal.force_n,
                                             normal.contact_radius_m, normal.damping_n_s_m, c,
                                             settings_.tangential_coulomb, settings_.history_frame);
    const Vec3 roll = Rolling::compute(h.rolling_torque_n_m, n, we[i] - we[j], history_dt, normal, r_eff, c,
                                       settings_.history_frame);
    const Vec3 n_cross_ft = n.cross(ft);
    double force_normal_n = normal.force_n;
    if (c.cohesion_energy_density_j_m3 > 0.0)
      force_normal_n -= sjkr_cohesion_force_n(c.cohesion_energy_density_j_m3, sphere_intersection_area_m2(dist, r[i], r[j]));
    const Vec3 force = force_normal_n * n + ft;
    pair_force_n_[k] = force;
    pair_torque_owner_n_m_[k] = -arm_i * n_cross_ft + roll;
    if (j < nm) {
      // The partner's share goes to its own contiguous slot (see PairList::partner_slot).
      const std::uint32_t q = pairs_.partner_slot[k];
      partner_touching_[q] = 1;
      partner_force_n_[q] = force;
      partner_torque_n_m_[q] = -arm_j * n_cross_ft - roll;
    }
  }
}

template <class Rolling>
void Simulation::wall_forces(double history_dt) {
  const std::size_t nw = wall_contact_particle_.size();
  const auto x = particles_.position_m();
  const auto r = particles_.radius_m();
  const auto m = particles_.mass_kg();
  const auto mat = particles_.material();
  const bool pull = allows_pull(settings_.damping_model);
  const Vec3* ve = eval_velocity_m_s_.data();
  const Vec3* we = eval_angular_velocity_rad_s_.data();

#pragma omp parallel for schedule(static) if(nw >= settings_.parallel_min_items)
  for (std::size_t k = 0; k < nw; ++k) {
    const std::uint32_t i = wall_contact_particle_[k];
    const std::uint32_t w = wall_contact_wall_[k];
    wall_force_n_[k].setZero();
    wall_torque_n_m_[k].setZero();
    if (!wall_active_[w]) continue;
    const Wall& wall = walls_[w];
    const Vec3 d = x[i] - wall.closest_point(x[i]);
    const double dist2 = d.squaredNorm();
    if (dist2 >= r[i] * r[i] || dist2 == 0.0) {
      if (wall_touching_[k]) {
        wall_touching_[k] = 0;
        wall_history_[k] = ContactHistory{};
      }
      continue;
    }
    wall_touching_[k] = 1;
    const double dist = std::sqrt(dist2);
    const Vec3 n = d / dist;  // from the wall to the particle
    const double overlap = r[i] - dist;
    const double arm = dist;  // the contact point lies on the wall surface
    const Vec3 v_rel = ve[i] - arm * we[i].cross(n);
    const double vn = v_rel.dot(n);
    const Vec3 vt = v_rel - vn * n;
    const PairCoefficients& c = pairs_table_(mat[i], wall.material());
    // The wall is rigid and of infinite mass: R* = r_i, m* = m_i.
    const NormalContact normal = hertz_normal(overlap, vn, r[i], m[i], c, pull);
    ContactHistory& h = wall_history_[k];
    const Vec3 ft = tangential_history_force(h.shear_m, n, vt, history_dt, normal.force_n,
                                             normal.contact_radius_m, normal.damping_n_s_m, c,
                                             settings_.tangential_coulomb, settings_.history_frame);
    const Vec3 roll = Rolling::compute(h.rolling_torque_n_m, n, we[i], history_dt, normal, r[i], c,
                                       settings_.history_frame);
    double force_normal_n = normal.force_n;
    if (c.cohesion_energy_density_j_m3 > 0.0)
      force_normal_n -= sjkr_cohesion_force_n(c.cohesion_energy_density_j_m3, plane_intersection_area_m2(dist, r[i]));
    wall_force_n_[k] = force_normal_n * n + ft;
    wall_torque_n_m_[k] = -arm * n.cross(ft) + roll;
  }
}

void Simulation::gather_forces(double half_kick_dt_s) {
  const std::size_t nm = particles_.moving_count();
  auto f = particles_.force_n();
  auto t = particles_.torque_n_m();
  const auto m = particles_.mass_kg();
  const Vec3 g = settings_.gravity_m_s2;
  const auto r = particles_.radius_m();
  const AirDrag& drag = settings_.air_drag;
  const bool drag_on = drag.enabled();
  const Vec3* ve = eval_velocity_m_s_.data();
  const bool kick = half_kick_dt_s > 0.0;
  auto v = particles_.velocity_m_s();
  auto w = particles_.angular_velocity_rad_s();
  const auto inv_m = particles_.inverse_mass_per_kg();
  const auto inv_i = particles_.inverse_inertia_per_kg_m2();
  // Local pointers: the stores to f, t, v, w below would otherwise make the compiler reload
  // every vector's data pointer in the inner loops.
  const std::uint32_t* owner_start = pairs_.owner_start.data();
  const std::uint32_t* partner_start = pairs_.partner_start.data();
  const std::uint8_t* touching = pair_touching_.data();
  const std::uint8_t* partner_touching = partner_touching_.data();
  const Vec3* owner_force = pair_force_n_.data();
  const Vec3* owner_torque = pair_torque_owner_n_m_.data();
  const Vec3* partner_force = partner_force_n_.data();
  const Vec3* partner_torque = partner_torque_n_m_.data();
#pragma omp parallel for schedule(static) if(nm >= settings_.parallel_min_items)
  for (std::size_t i = 0; i < nm; ++i) {
    Vec3 force = m[i] * g;
    // Drag with the same predicted velocity as the dashpots (see simulation.hpp).
    if (drag_on) force += drag.force_n(r[i], ve[i]);
    Vec3 torque = Vec3::Zero();
    // Branch-free: about half the listed pairs touch, in no predictable pattern, so a skipped
    // slot costs a mispredicted branch. An open slot adds flag 0 x (its last, finite value; slots
    // are zeroed at each rebuild) = a signed zero, which leaves the sum's value unchanged.
    for (std::uint32_t k = owner_start[i]; k < owner_start[i + 1]; ++k) {
      const double on = touching[k];
      force += on * owner_force[k];
      torque += on * owner_torque[k];
    }
    for (std::uint32_t q = partner_start[i]; q < partner_start[i + 1]; ++q) {
      const double on = partner_touching[q];
      force -= on * partner_force[q];
      torque += on * partner_torque[q];
    }
    for (std::uint32_t k = wall_contact_start_[i]; k < wall_contact_start_[i + 1]; ++k) {
      force += wall_force_n_[k];
      torque += wall_torque_n_m_[k];
    }
    f[i] = force;
    t[i] = torque;
    // The closing half kick of the step, v(t+dt) = v(t+dt/2) + a(t+dt) dt/2, fused here to save
    // a parallel loop and its barrier.
    if (kick) {
      v[i] += (half_kick_dt_s * inv_m[i]) * force;
      w[i] += (half_kick_dt_s * inv_i[i]) * torque;
    }
  }
}

void Simulation::compute_forces(double history_dt, double half_kick_dt_s) {
  switch (settings_.rolling_model) {
    case RollingModel::none:
      pair_forces<RollingNone>(history_dt);
      wall_forces<RollingNone>(history_dt);
      break;
    case RollingModel::cdt:
      pair_forces<RollingCdt>(history_dt);
      wall_forces<RollingCdt>(history_dt);
      break;
    case RollingModel::epsd:
      pair_forces<RollingEpsd>(history_dt);
      wall_forces<RollingEpsd>(history_dt);
      break;
    case RollingModel::epsd2:
      pair_forces<RollingEpsd2>(history_dt);
      wall_forces<RollingEpsd2>(history_dt);
      break;
  }
  gather_forces(half_kick_dt_s);
}

double Simulation::contact_elastic_energy_j() const {
  const auto x = particles_.position_m();
  const auto r = particles_.radius_m();
  const auto mat = particles_.material();
  double energy = 0.0;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const std::uint32_t i = pairs_.owner[k], j = pairs_.partner[k];
    const double overlap = r[i] + r[j] - (x[i] - x[j]).norm();
    if (overlap <= 0.0) continue;
    const PairCoefficients& c = pairs_table_(mat[i], mat[j]);
    const double r_eff = r[i] * r[j] / (r[i] + r[j]);
    const double a = std::sqrt(r_eff * overlap);
    energy += 0.4 * (4.0 / 3.0) * c.effective_youngs_pa * a * overlap * overlap;
    energy += 0.5 * 8.0 * c.effective_shear_pa * a * pair_history_[k].shear_m.squaredNorm();
  }
  for (std::size_t k = 0; k < wall_contact_particle_.size(); ++k) {
    const std::uint32_t i = wall_contact_particle_[k], w = wall_contact_wall_[k];
    if (!wall_active_[w]) continue;
    const double overlap = r[i] - (x[i] - walls_[w].closest_point(x[i])).norm();
    if (overlap <= 0.0) continue;
    const PairCoefficients& c = pairs_table_(mat[i], walls_[w].material());
    const double a = std::sqrt(r[i] * overlap);
    energy += 0.4 * (4.0 / 3.0) * c.effective_youngs_pa * a * overlap * overlap;
    energy += 0.5 * 8.0 * c.effective_shear_pa * a * wall_history_[k].shear_m.squaredNorm();
  }
  return energy;
}

}  // namespace scree
