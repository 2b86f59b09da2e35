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
#include "simulation/simulation.hpp"

namespace scree {

namespace {

// The arrays the pair loop reads and writes, as plain pointers: the stores to forces and
// histories would otherwise make the compiler reload every vector's data pointer in the loops.
struct PairLoopArrays {
  std::size_t moving = 0;
  const Vec3* x = nullptr;    // positions (m)
  const double* r = nullptr;  // radii (m)
  const double* m = nullptr;  // masses (kg)
  const std::uint16_t* mat = nullptr;
  const Vec3* ve = nullptr;  // velocities the forces see (m/s)
  const Vec3* we = nullptr;  // angular velocities the forces see (rad/s)
  const std::uint32_t* owner = nullptr;
  const std::uint32_t* partner = nullptr;
  const std::uint32_t* partner_slot = nullptr;
  std::uint8_t* touching = nullptr;
  std::uint8_t* partner_touching = nullptr;
  ContactHistory* history = nullptr;
  Vec3* owner_force = nullptr;              // N
  Vec3* owner_torque = nullptr;             // N m
  Vec3* partner_force = nullptr;            // N
  Vec3* partner_torque = nullptr;           // N m
  DashpotShare* owner_dashpot = nullptr;    // with the implicit predictor only, else null
  DashpotShare* partner_dashpot = nullptr;  // per partner slot, likewise
  const PairTable* table = nullptr;
};

// Filter: the next touching pairs of [next, end), up to one block; their offsets into `block`,
// their pair indices into `pair_of`. Every listed pair's touching flag is written, but the count
// only advances for a touching one: no branch on a flag that follows no pattern. The one branch
// is taken only when a contact has just opened (rare, so predicted): its history is cleared and
// the gather skips its partner slot by its flag, so its force slots need no writing.
inline std::size_t next_touching_block(const PairLoopArrays& a, std::size_t& next, std::size_t end, PairBlock& block,
                                       std::uint32_t* pair_of) {
  std::size_t count = 0;
  for (; next < end && count < kPairBlock; ++next) {
    const std::uint32_t i = a.owner[next], j = a.partner[next];
    const Vec3 d = a.x[i] - a.x[j];
    const double r_sum = a.r[i] + a.r[j];
    const double dist2 = d.squaredNorm();
    const std::uint8_t touch = dist2 < r_sum * r_sum;
    const std::uint8_t was_touching = a.touching[next];
    a.touching[next] = touch;
    if (was_touching > touch) {
      if (j < a.moving) a.partner_touching[a.partner_slot[next]] = 0;
      a.history[next] = ContactHistory{};
    }
    pair_of[count] = static_cast<std::uint32_t>(next);
    block.dx[count] = d.x();
    block.dy[count] = d.y();
    block.dz[count] = d.z();
    block.dist2[count] = dist2;
    count += touch;
  }
  block.count = count;
  return count;
}

// Gather: the block's per-pair inputs (sizes, masses, velocities, coefficients, history) in
// structure-of-arrays form for the vectorised kernel.
inline void gather_block_inputs(const PairLoopArrays& a, const std::uint32_t* pair_of, PairBlock& block) {
  for (std::size_t s = 0; s < block.count; ++s) {
    const std::uint32_t k = pair_of[s], i = a.owner[k], j = a.partner[k];
    const bool fixed = j >= a.moving;
    block.radius_i_m[s] = a.r[i];
    block.radius_j_m[s] = a.r[j];
    block.mass_i_kg[s] = a.m[i];
    block.mass_j_kg[s] = fixed ? 0.0 : a.m[j];
    const Vec3 dv = a.ve[i] - a.ve[j];
    block.dvx[s] = dv.x();
    block.dvy[s] = dv.y();
    block.dvz[s] = dv.z();
    block.wix[s] = a.we[i].x();
    block.wiy[s] = a.we[i].y();
    block.wiz[s] = a.we[i].z();
    block.wjx[s] = a.we[j].x();
    block.wjy[s] = a.we[j].y();
    block.wjz[s] = a.we[j].z();
    const PairCoefficients& c = (*a.table)(a.mat[i], a.mat[j]);
    block.youngs_pa[s] = c.effective_youngs_pa;
    block.shear_pa[s] = c.effective_shear_pa;
    block.friction[s] = c.friction;
    block.rolling_friction[s] = c.rolling_friction;
    block.damping_factor[s] = c.damping_factor;
    block.tangential_damping_ratio[s] = c.tangential_damping_ratio;
    block.cohesion_j_m3[s] = c.cohesion_energy_density_j_m3;
    const ContactHistory& h = a.history[k];
    block.sx[s] = h.shear_m.x();
    block.sy[s] = h.shear_m.y();
    block.sz[s] = h.shear_m.z();
    block.mx[s] = h.rolling_torque_n_m.x();
    block.my[s] = h.rolling_torque_n_m.y();
    block.mz[s] = h.rolling_torque_n_m.z();
  }
}

// Scatter: the owner's share added to its sum (in pair order), the partner's share written to
// its own contiguous slot (see PairList::partner_slot), the updated history stored. With
// kDashpots (the implicit predictor, simulation.hpp) also the dashpots' shares: gamma_n, and
// gamma_t = gamma_n sqrt(S_t/S_n) times each side's squared lever arm.
template <bool kDashpots>
inline void scatter_block_results(const PairLoopArrays& a, const std::uint32_t* pair_of, const PairBlock& block) {
  for (std::size_t s = 0; s < block.count; ++s) {
    const std::uint32_t k = pair_of[s], i = a.owner[k], j = a.partner[k];
    const Vec3 force(block.fx[s], block.fy[s], block.fz[s]);
    a.owner_force[i] += force;
    a.owner_torque[i] += Vec3(block.tix[s], block.tiy[s], block.tiz[s]);
    [[maybe_unused]] double gamma_n = 0.0, gamma_t = 0.0;
    if constexpr (kDashpots) {
      gamma_n = block.normal_damping_n_s_m[s];
      gamma_t = gamma_n * block.tangential_damping_ratio[s];
      a.owner_dashpot[i].translation_n_s_m += gamma_n;
      a.owner_dashpot[i].rotation_n_m_s += gamma_t * (block.arm_i_m[s] * block.arm_i_m[s]);
    }
    if (j < a.moving) {
      const std::uint32_t q = a.partner_slot[k];
      a.partner_touching[q] = 1;
      a.partner_force[q] = force;
      a.partner_torque[q] = Vec3(block.tjx[s], block.tjy[s], block.tjz[s]);
      if constexpr (kDashpots) a.partner_dashpot[q] = {gamma_n, gamma_t * (block.arm_j_m[s] * block.arm_j_m[s])};
    }
    ContactHistory& h = a.history[k];
    h.shear_m = Vec3(block.sx[s], block.sy[s], block.sz[s]);
    h.rolling_torque_n_m = Vec3(block.mx[s], block.my[s], block.mz[s]);
  }
}

}  // namespace

// Particle pairs: the listed pairs are filtered (branch-free) into blocks of touching contacts,
// each block's inputs are gathered into structure-of-arrays form, the vectorised contact law runs
// over the block (contact/pair_block_kernel.hpp: the same arithmetic as the per-contact reference
// functions); the owner's share is added to the owner's sum, the partner's written to its slot.
void Simulation::pair_forces(double history_dt, std::size_t first_owner, std::size_t end_owner) {
  const std::size_t nm = particles_.moving_count();
  PairLoopArrays a;
  a.moving = nm;
  a.x = particles_.position_m().data();
  a.r = particles_.radius_m().data();
  a.m = particles_.mass_kg().data();
  a.mat = particles_.material().data();
  a.ve = eval_velocity_m_s_.data();
  a.we = eval_angular_velocity_rad_s_.data();
  a.owner = pairs_.owner.data();
  a.partner = pairs_.partner.data();
  a.partner_slot = pairs_.partner_slot.data();
  a.touching = pair_touching_.data();
  a.partner_touching = partner_touching_.data();
  a.history = pair_history_.data();
  a.owner_force = owner_force_sum_n_.data();
  a.owner_torque = owner_torque_sum_n_m_.data();
  a.partner_force = partner_force_n_.data();
  a.partner_torque = partner_torque_n_m_.data();
  a.table = &pairs_table_;
  if (damping_rates_needed_) {
    a.owner_dashpot = owner_dashpot_sum_.data();
    a.partner_dashpot = partner_dashpot_.data();
  }
  const std::uint32_t* owner_start = pairs_.owner_start.data();
  const Vec3 g = settings_.gravity_m_s2;
  const AirDrag& drag = settings_.air_drag;
  const bool drag_on = drag.enabled();
  PairKernelOptions options;
  options.history_dt_s = history_dt;
  options.allow_pull = allows_pull(settings_.damping_model);
  options.coulomb = settings_.tangential_coulomb;
  options.frame = settings_.history_frame;
  options.rolling = settings_.rolling_model;

  // Gravity (and drag) start each owner's sum; its pairs are added in pair order.
  for (std::size_t i = first_owner; i < end_owner; ++i) {
    Vec3 force = a.m[i] * g;
    // Drag with the same predicted velocity as the dashpots (see simulation.hpp).
    if (drag_on) force += drag.force_n(a.r[i], a.ve[i]);
    a.owner_force[i] = force;
    a.owner_torque[i] = Vec3::Zero();
    if (a.owner_dashpot) a.owner_dashpot[i] = DashpotShare{};
  }
  const std::size_t end = owner_start[end_owner];
  std::size_t next = owner_start[first_owner];
  PairBlock block;
  std::uint32_t pair_of[kPairBlock];
  while (next < end) {
    if (next_touching_block(a, next, end, block, pair_of) == 0) continue;
    gather_block_inputs(a, pair_of, block);
    pair_block_forces(block, options);
    if (a.owner_dashpot)
      scatter_block_results<true>(a, pair_of, block);
    else
      scatter_block_results<false>(a, pair_of, block);
  }
}

template <class Rolling>
void Simulation::wall_forces(double history_dt, std::size_t first_particle, std::size_t end_particle) {
  const auto x = particles_.position_m();
  const auto r = particles_.radius_m();
  const auto m = particles_.mass_kg();
  const auto mat = particles_.material();
  const bool pull = allows_pull(settings_.damping_model);
  const Vec3* ve = eval_velocity_m_s_.data();
  const Vec3* we = eval_angular_velocity_rad_s_.data();

  // First pass, per contact: the closest point and whether it touches.
  auto locate = [&](std::size_t k) {
    const std::uint32_t i = wall_contact_particle_[k];
    const std::uint32_t w = wall_contact_wall_[k];
    wall_counts_[k] = 0;
    if (!wall_active_[w]) return;
    // On a mesh most candidates are not within a radius of their face's box: skip them cheaply.
    if (walls_[w].surface_id != Wall::kNoSurface && walls_[w].aabb_distance2(x[i]) >= r[i] * r[i]) return;
    // The feature (face, edge, corner) matters only on a connected surface.
    wall_closest_m_[k] = walls_[w].surface_id == Wall::kNoSurface ? walls_[w].closest_point(x[i])
                                                                  : walls_[w].closest_point(x[i], wall_feature_[k]);
    const double dist2 = (x[i] - wall_closest_m_[k]).squaredNorm();
    wall_counts_[k] = dist2 < r[i] * r[i] && dist2 != 0.0;
  };
  auto wall_contact = [&](std::size_t k) {
    const std::uint32_t i = wall_contact_particle_[k];
    const std::uint32_t w = wall_contact_wall_[k];
    wall_force_n_[k].setZero();
    wall_torque_n_m_[k].setZero();
    if (damping_rates_needed_) wall_dashpot_[k] = DashpotShare{};
    if (!wall_counts_[k]) {
      if (wall_touching_[k]) {
        wall_touching_[k] = 0;
        wall_history_[k] = ContactHistory{};
      }
      return;
    }
    wall_touching_[k] = 1;
    const Wall& wall = walls_[w];
    const Vec3 d = x[i] - wall_closest_m_[k];
    const double dist = std::sqrt(d.squaredNorm());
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
    const Vec3 ft =
        tangential_history_force(h.shear_m, n, vt, history_dt, normal.force_n, normal.contact_radius_m,
                                 normal.damping_n_s_m, c, settings_.tangential_coulomb, settings_.history_frame);
    const Vec3 roll =
        Rolling::compute(h.rolling_torque_n_m, n, we[i], history_dt, normal, r[i], c, settings_.history_frame);
    double force_normal_n = normal.force_n;
    if (c.cohesion_energy_density_j_m3 > 0.0)
      force_normal_n -= sjkr_cohesion_force_n(c.cohesion_energy_density_j_m3, plane_intersection_area_m2(dist, r[i]));
    wall_force_n_[k] = force_normal_n * n + ft;
    wall_torque_n_m_[k] = -arm * n.cross(ft) + roll;
    if (damping_rates_needed_)
      wall_dashpot_[k] = {normal.damping_n_s_m, normal.damping_n_s_m * c.tangential_damping_ratio * (arm * arm)};
  };
  for (std::size_t i = first_particle; i < end_particle; ++i) {
    const std::uint32_t first = wall_contact_start_[i], end = wall_contact_start_[i + 1];
    if (first == end) continue;
    for (std::uint32_t k = first; k < end; ++k) locate(k);
    if (surface_walls_ && end - first > 1) resolve_surface_contacts(first, end);
    for (std::uint32_t k = first; k < end; ++k) wall_contact(k);
  }
}

Vec3 Simulation::force_on_walls_n(std::size_t first_wall, std::size_t end_wall) const {
  Vec3 sum = Vec3::Zero();
  for (std::size_t k = 0; k < wall_contact_wall_.size(); ++k) {
    const std::uint32_t w = wall_contact_wall_[k];
    if (w >= first_wall && w < end_wall) sum -= wall_force_n_[k];  // zero where the contact does not count
  }
  return sum;
}

void Simulation::gather_forces(double half_kick_dt_s, std::size_t first_particle, std::size_t end_particle) {
  if (damping_rates_needed_)
    gather_forces_with<true>(half_kick_dt_s, first_particle, end_particle);
  else
    gather_forces_with<false>(half_kick_dt_s, first_particle, end_particle);
}

template <bool kRates>
void Simulation::gather_forces_with(double half_kick_dt_s, std::size_t first_particle, std::size_t end_particle) {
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
  // The implicit predictor's dashpot rates (simulation.hpp), summed in the forces' order.
  [[maybe_unused]] const DashpotShare* owner_dashpot = owner_dashpot_sum_.data();
  [[maybe_unused]] const DashpotShare* partner_dashpot = partner_dashpot_.data();
  [[maybe_unused]] const DashpotShare* wall_dashpot = wall_dashpot_.data();
  for (std::size_t i = first_particle; i < end_particle; ++i) {
    // Gravity, drag and the owner's shares, summed by pair_forces.
    Vec3 force = owner_force[i];
    Vec3 torque = owner_torque[i];
    [[maybe_unused]] DashpotShare dashpots;
    if constexpr (kRates) dashpots = owner_dashpot[i];
    // Branch-free: about half the listed pairs touch, in no predictable pattern, so a skipped
    // slot costs a mispredicted branch. An open slot adds flag 0 x (its last, finite value; slots
    // are zeroed at each rebuild) = a signed zero, which leaves the sum's value unchanged.
    for (std::uint32_t q = partner_start[i]; q < partner_start[i + 1]; ++q) {
      const double on = partner_touching[q];
      force -= on * partner_force[q];
      torque += on * partner_torque[q];
      if constexpr (kRates) {
        dashpots.translation_n_s_m += on * partner_dashpot[q].translation_n_s_m;
        dashpots.rotation_n_m_s += on * partner_dashpot[q].rotation_n_m_s;
      }
    }
    for (std::uint32_t k = wall_contact_start_[i]; k < wall_contact_start_[i + 1]; ++k) {
      force += wall_force_n_[k];
      torque += wall_torque_n_m_[k];
      if constexpr (kRates) {
        dashpots.translation_n_s_m += wall_dashpot[k].translation_n_s_m;
        dashpots.rotation_n_m_s += wall_dashpot[k].rotation_n_m_s;
      }
    }
    f[i] = force;
    t[i] = torque;
    if constexpr (kRates) {
      damping_rate_per_s_[i] = dashpots.translation_n_s_m * inv_m[i];
      spin_damping_rate_per_s_[i] = dashpots.rotation_n_m_s * inv_i[i];
    }
    // The closing half kick of the step, v(t+dt) = v(t+dt/2) + a(t+dt) dt/2, fused here to save
    // a parallel loop and its barrier.
    if (kick) {
      v[i] += (half_kick_dt_s * inv_m[i]) * force;
      w[i] += (half_kick_dt_s * inv_i[i]) * torque;
    }
  }
}

bool Simulation::step_uses_team() const {
  return use_team(pairs_.size() + particles_.moving_count(), 2 * settings_.parallel_min_items);
}

std::size_t Simulation::thread_first_particle(std::size_t thread, std::size_t threads) const {
  const std::size_t nm = particles_.moving_count();
  if (thread == 0) return 0;
  if (thread >= threads) return nm;
  // Cost of particles [0, i): the pairs they own plus kParticleCost per particle (its drift,
  // gather and wall contacts weigh about as much as two listed pairs). Equal shares of pairs, not
  // of particles: grains in the dense tank own many pairs, grains in flight few. The balance moves
  // only time, never a result.
  constexpr std::size_t kParticleCost = 2;
  const std::uint32_t* owner_start = pairs_.owner_start.data();
  const std::size_t target = (pairs_.size() + kParticleCost * nm) * thread / threads;
  std::size_t lo = 0, hi = nm;  // the first i whose cost reaches the target
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (owner_start[mid] + kParticleCost * mid < target)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

template <class Rolling>
void Simulation::forces_on_thread_with(double history_dt, double half_kick_dt_s, std::size_t thread,
                                       std::size_t threads, bool team) {
  // Each thread computes the pairs its particles own and their wall contacts, waits for the team
  // (the gather reads partner shares written by other threads), and gathers its particles'
  // forces. Every result depends only on its own inputs and each sum is taken in a fixed order,
  // so no result depends on the split or the number of threads.
  // The barrier only on the team's own region: called directly (no team), the stages run one
  // after the other on the calling thread, which may itself be one of an outer team running
  // several simulations at once (calibrate/simulator.cpp); an orphaned barrier there would bind
  // to that outer team.
  const std::size_t first = thread_first_particle(thread, threads);
  const std::size_t end = thread_first_particle(thread + 1, threads);
  pair_forces(history_dt, first, end);
  wall_forces<Rolling>(history_dt, first, end);
  if (team) {
#pragma omp barrier
  }
  gather_forces(half_kick_dt_s, first, end);
}

void Simulation::forces_on_thread(double history_dt, double half_kick_dt_s, std::size_t thread, std::size_t threads,
                                  bool team) {
  switch (settings_.rolling_model) {
    case RollingModel::none:
      forces_on_thread_with<RollingNone>(history_dt, half_kick_dt_s, thread, threads, team);
      break;
    case RollingModel::cdt:
      forces_on_thread_with<RollingCdt>(history_dt, half_kick_dt_s, thread, threads, team);
      break;
    case RollingModel::epsd:
      forces_on_thread_with<RollingEpsd>(history_dt, half_kick_dt_s, thread, threads, team);
      break;
    case RollingModel::epsd2:
      forces_on_thread_with<RollingEpsd2>(history_dt, half_kick_dt_s, thread, threads, team);
      break;
  }
}

void Simulation::compute_forces(double history_dt, double half_kick_dt_s) {
  const bool team = step_uses_team();
  parallel_region(team, [&](std::size_t thread, std::size_t threads) {
    forces_on_thread(history_dt, half_kick_dt_s, thread, threads, team);
  });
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
    // A repeat of another contact on the same surface stores no energy (wall_contact_features.cpp).
    if (walls_[w].surface_id != Wall::kNoSurface && !wall_touching_[k]) continue;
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
