// The contact loops of Simulation: per pair (in parallel, each pair writes only its own slots),
// then a per-particle gather in a fixed order, so results are bitwise identical for any number
// of threads. Sub-models run in a fixed order: geometry -> normal -> tangential -> rolling.
#include <algorithm>
#include <cmath>

#include "contact/cohesion_sjkr.hpp"
#include "contact/normal_hertz.hpp"
#include "contact/pair_block_kernel.hpp"
#include "contact/rolling_resistance.hpp"
#include "contact/tangential_history.hpp"
#include "core/parallel_for.hpp"
#include "simulation.hpp"

namespace scree {

// Particle pairs: the listed pairs are filtered (branch-free) into blocks of touching contacts,
// each block's inputs are gathered into structure-of-arrays form, the vectorised contact law runs
// over the block (contact/pair_block_kernel.hpp: the same arithmetic as the per-contact reference
// functions); the owner's share is added to the owner's sum, the partner's written to its slot.
void Simulation::pair_forces(double history_dt) {
  const std::size_t np = pairs_.size();
  const std::size_t nm = particles_.moving_count();
  const Vec3* x = particles_.position_m().data();
  const double* r = particles_.radius_m().data();
  const double* m = particles_.mass_kg().data();
  const std::uint16_t* mat = particles_.material().data();
  const Vec3* ve = eval_velocity_m_s_.data();
  const Vec3* we = eval_angular_velocity_rad_s_.data();
  const std::uint32_t* owner = pairs_.owner.data();
  const std::uint32_t* partner = pairs_.partner.data();
  const std::uint32_t* partner_slot = pairs_.partner_slot.data();
  std::uint8_t* touching = pair_touching_.data();
  std::uint8_t* partner_touching = partner_touching_.data();
  ContactHistory* history = pair_history_.data();
  const std::uint32_t* owner_start = pairs_.owner_start.data();
  Vec3* owner_force = owner_force_sum_n_.data();
  Vec3* owner_torque = owner_torque_sum_n_m_.data();
  const Vec3 g = settings_.gravity_m_s2;
  const AirDrag& drag = settings_.air_drag;
  const bool drag_on = drag.enabled();
  Vec3* partner_force = partner_force_n_.data();
  Vec3* partner_torque = partner_torque_n_m_.data();
  const PairTable& table = pairs_table_;
  PairKernelOptions options;
  options.history_dt_s = history_dt;
  options.allow_pull = allows_pull(settings_.damping_model);
  options.coulomb = settings_.tangential_coulomb;
  options.frame = settings_.history_frame;
  options.rolling = settings_.rolling_model;

  // Each thread takes the pairs of one contiguous range of owners: every pair's result depends
  // only on its own inputs, and each owner's sum is taken by one thread in pair order, starting
  // from gravity (and drag) as the gather did before, so no result depends on the split.
  // The owner ranges hold equal shares of the listed pairs, not of the owners: grains in the dense
  // tank own many pairs, grains in flight few (an even split by owners left one thread waiting).
  auto owner_at_pair_share = [&](std::size_t share, std::size_t shares) -> std::size_t {
    if (share == 0) return 0;
    if (share == shares) return nm;
    const std::size_t pair = np * share / shares;
    return static_cast<std::size_t>(std::lower_bound(owner_start, owner_start + nm, pair) - owner_start);
  };
  parallel_region(use_team(np, 2 * settings_.parallel_min_items), [&](std::size_t thread, std::size_t threads) {
    const std::size_t first_owner = owner_at_pair_share(thread, threads);
    const std::size_t end_owner = owner_at_pair_share(thread + 1, threads);
    for (std::size_t i = first_owner; i < end_owner; ++i) {
      Vec3 force = m[i] * g;
      // Drag with the same predicted velocity as the dashpots (see simulation.hpp).
      if (drag_on) force += drag.force_n(r[i], ve[i]);
      owner_force[i] = force;
      owner_torque[i] = Vec3::Zero();
    }
    const std::size_t hi = owner_start[end_owner];
    std::size_t next = owner_start[first_owner];
    PairBlock block;
    std::uint32_t pair_of[kPairBlock];
    while (next < hi) {
      // Filter: the next touching pairs, up to one block. Every listed pair is written, but the
      // count only advances for a touching one: no branch on a flag that follows no pattern.
      std::size_t count = 0;
      for (; next < hi && count < kPairBlock; ++next) {
        const std::uint32_t i = owner[next], j = partner[next];
        const Vec3 d = x[i] - x[j];
        const double r_sum = r[i] + r[j];
        const double dist2 = d.squaredNorm();
        const std::uint8_t touch = dist2 < r_sum * r_sum;
        const std::uint8_t was_touching = touching[next];
        touching[next] = touch;
        // The one branch here is taken only when a contact has just opened (rare, so predicted).
        if (was_touching > touch) {
          // The gather skips it by its flag, so its force slots need no writing.
          if (j < nm) partner_touching[partner_slot[next]] = 0;
          history[next] = ContactHistory{};
        }
        pair_of[count] = static_cast<std::uint32_t>(next);
        block.dx[count] = d.x();
        block.dy[count] = d.y();
        block.dz[count] = d.z();
        block.dist2[count] = dist2;
        count += touch;
      }
      if (count == 0) continue;
      for (std::size_t s = 0; s < count; ++s) {  // gather the block's inputs
        const std::uint32_t k = pair_of[s], i = owner[k], j = partner[k];
        const bool fixed = j >= nm;
        block.radius_i_m[s] = r[i];
        block.radius_j_m[s] = r[j];
        block.mass_i_kg[s] = m[i];
        block.mass_j_kg[s] = fixed ? 0.0 : m[j];
        const Vec3 dv = ve[i] - ve[j];
        block.dvx[s] = dv.x();
        block.dvy[s] = dv.y();
        block.dvz[s] = dv.z();
        block.wix[s] = we[i].x();
        block.wiy[s] = we[i].y();
        block.wiz[s] = we[i].z();
        block.wjx[s] = we[j].x();
        block.wjy[s] = we[j].y();
        block.wjz[s] = we[j].z();
        const PairCoefficients& c = table(mat[i], mat[j]);
        block.youngs_pa[s] = c.effective_youngs_pa;
        block.shear_pa[s] = c.effective_shear_pa;
        block.friction[s] = c.friction;
        block.rolling_friction[s] = c.rolling_friction;
        block.damping_factor[s] = c.damping_factor;
        block.tangential_damping_ratio[s] = c.tangential_damping_ratio;
        block.cohesion_j_m3[s] = c.cohesion_energy_density_j_m3;
        const ContactHistory& h = history[k];
        block.sx[s] = h.shear_m.x();
        block.sy[s] = h.shear_m.y();
        block.sz[s] = h.shear_m.z();
        block.mx[s] = h.rolling_torque_n_m.x();
        block.my[s] = h.rolling_torque_n_m.y();
        block.mz[s] = h.rolling_torque_n_m.z();
      }
      block.count = count;
      pair_block_forces(block, options);
      for (std::size_t s = 0; s < count; ++s) {  // scatter the two shares and the history
        const std::uint32_t k = pair_of[s], i = owner[k], j = partner[k];
        const Vec3 force(block.fx[s], block.fy[s], block.fz[s]);
        owner_force[i] += force;
        owner_torque[i] += Vec3(block.tix[s], block.tiy[s], block.tiz[s]);
        if (j < nm) {
          // The partner's share goes to its own contiguous slot (see PairList::partner_slot).
          const std::uint32_t q = partner_slot[k];
          partner_touching[q] = 1;
          partner_force[q] = force;
          partner_torque[q] = Vec3(block.tjx[s], block.tjy[s], block.tjz[s]);
        }
        ContactHistory& h = history[k];
        h.shear_m = Vec3(block.sx[s], block.sy[s], block.sz[s]);
        h.rolling_torque_n_m = Vec3(block.mx[s], block.my[s], block.mz[s]);
      }
    }
  });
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

  parallel_for_static(nw, use_team(nw, settings_.parallel_min_items), [&](std::size_t k) {
    const std::uint32_t i = wall_contact_particle_[k];
    const std::uint32_t w = wall_contact_wall_[k];
    wall_force_n_[k].setZero();
    wall_torque_n_m_[k].setZero();
    if (!wall_active_[w]) return;
    const Wall& wall = walls_[w];
    const Vec3 d = x[i] - wall.closest_point(x[i]);
    const double dist2 = d.squaredNorm();
    if (dist2 >= r[i] * r[i] || dist2 == 0.0) {
      if (wall_touching_[k]) {
        wall_touching_[k] = 0;
        wall_history_[k] = ContactHistory{};
      }
      return;
    }
    wall_touching_[k] = 1;
    const double dist = std::sqrt(dist2);
    const Vec3 n = d / dist;  // from the wall to the particle
    const double overlap = r[i] - dist;
    const double arm = dist;  // the contact point lies on the wall surface
    // The wall translates rigidly (zero for a static wall): only the relative velocity counts.
    const Vec3 v_rel = ve[i] - arm * we[i].cross(n) - wall_velocity_m_s_[w];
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
  });
}

void Simulation::gather_forces(double half_kick_dt_s) {
  const std::size_t nm = particles_.moving_count();
  auto f = particles_.force_n();
  auto t = particles_.torque_n_m();
  const bool kick = half_kick_dt_s > 0.0;
  auto v = particles_.velocity_m_s();
  auto w = particles_.angular_velocity_rad_s();
  const auto inv_m = particles_.inverse_mass_per_kg();
  const auto inv_i = particles_.inverse_inertia_per_kg_m2();
  // Local pointers: the stores to f, t, v, w below would otherwise make the compiler reload
  // every vector's data pointer in the inner loops.
  const Vec3* owner_force = owner_force_sum_n_.data();
  const Vec3* owner_torque = owner_torque_sum_n_m_.data();
  const std::uint32_t* partner_start = pairs_.partner_start.data();
  const std::uint8_t* partner_touching = partner_touching_.data();
  const Vec3* partner_force = partner_force_n_.data();
  const Vec3* partner_torque = partner_torque_n_m_.data();
  parallel_for_static(nm, use_team(nm, settings_.parallel_min_items), [&](std::size_t i) {
    // Gravity, drag and the owner's shares, summed by pair_forces.
    Vec3 force = owner_force[i];
    Vec3 torque = owner_torque[i];
    // Branch-free: about half the listed pairs touch, in no predictable pattern, so a skipped
    // slot costs a mispredicted branch. An open slot adds flag 0 x (its last, finite value; slots
    // are zeroed at each rebuild) = a signed zero, which leaves the sum's value unchanged.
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
  });
}

void Simulation::compute_forces(double history_dt, double half_kick_dt_s) {
  pair_forces(history_dt);
  switch (settings_.rolling_model) {
    case RollingModel::none:
      wall_forces<RollingNone>(history_dt);
      break;
    case RollingModel::cdt:
      wall_forces<RollingCdt>(history_dt);
      break;
    case RollingModel::epsd:
      wall_forces<RollingEpsd>(history_dt);
      break;
    case RollingModel::epsd2:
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
