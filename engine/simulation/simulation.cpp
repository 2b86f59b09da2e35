#include "simulation/simulation.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include <numeric>

#include "core/deterministic_sum.hpp"
#include "core/parallel_for.hpp"
#include "core/reserve_headroom.hpp"
#include "integrate/stable_timestep.hpp"

namespace scree {

FieldErrors SimulationSettings::validate() const {
  FieldErrors errors;
  if (!gravity_m_s2.allFinite()) errors.push_back({"/gravity_m_s2", "must be finite"});
  if (!(time_step_s >= 0.0) || !std::isfinite(time_step_s))
    errors.push_back({"/time_step_s", "must be >= 0 (0 selects the automatic time step)"});
  if (!(rayleigh_fraction > 0.0 && rayleigh_fraction <= kMaxRayleighFraction))
    errors.push_back({"/rayleigh_fraction", "must be in (0, 0.5]"});
  if (!(skin_m >= 0.0) || !std::isfinite(skin_m))
    errors.push_back({"/skin_m", "must be >= 0 (0 selects the automatic skin)"});
  if (sort_every_rebuilds < 0) errors.push_back({"/sort_every_rebuilds", "must be >= 0"});
  if (!(air_drag.air_density_kg_m3 >= 0.0) || !std::isfinite(air_drag.air_density_kg_m3))
    errors.push_back({"/air_drag/air_density_kg_m3", "must be a finite number >= 0 kg/m^3"});
  if (!(air_drag.drag_coefficient >= 0.0) || !std::isfinite(air_drag.drag_coefficient))
    errors.push_back({"/air_drag/drag_coefficient", "must be a finite number >= 0"});
  return errors;
}

Simulation::Simulation(SimulationSettings settings, PairTable table, ParticleStore particles, std::vector<Wall> walls,
                       InputsOnly)
    : settings_(std::move(settings)),
      materials_(table.materials()),
      pairs_table_(std::move(table)),
      particles_(std::move(particles)),
      walls_(std::move(walls)),
      wall_active_(walls_.size(), 1),
      wall_velocity_m_s_(walls_.size(), Vec3::Zero()),
      wall_moved_m_(walls_.size(), 0.0),
      wall_moved_since_index_m_(walls_.size(), 0.0) {
  validate_inputs();
  damping_rates_needed_ = settings_.integrator == Integrator::synchronized_implicit_damping;
  for (const Wall& w : walls_) surface_walls_ = surface_walls_ || w.surface_id != Wall::kNoSurface;
  update_next_removal_time();
}

void Simulation::update_next_removal_time() {
  next_removal_time_s_ = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < walls_.size(); ++k)
    if (wall_active_[k]) next_removal_time_s_ = std::min(next_removal_time_s_, walls_[k].removal_time_s);
}

Simulation::Simulation(SimulationSettings settings, std::vector<Material> materials,
                       const std::vector<std::vector<InteractionParameters>>& interactions, ParticleStore particles,
                       std::vector<Wall> walls)
    : Simulation(settings, PairTable(materials, interactions, settings.damping_model), std::move(particles),
                 std::move(walls), InputsOnly{}) {
  refresh();
}

void Simulation::validate_inputs() {
  FieldErrors errors = settings_.validate();
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const std::string ptr = "/walls/" + std::to_string(w);
    for (auto& e : walls_[w].validate(ptr)) errors.push_back(e);
    if (walls_[w].material() >= materials_.size())
      errors.push_back({ptr + "/material", "names no material (" + std::to_string(materials_.size()) + " defined)"});
  }
  const auto mat = particles_.material();
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (mat[i] >= materials_.size()) {
      errors.push_back({"/particles/" + std::to_string(i) + "/material",
                        "names no material (" + std::to_string(materials_.size()) + " defined)"});
      break;
    }
  }
  throw_if_any(std::move(errors));

  const double rayleigh = min_rayleigh_time_s(particles_, materials_);
  if (settings_.time_step_s > 0.0) {
    if (settings_.time_step_s > kMaxRayleighFraction * rayleigh) {
      throw InvalidInput(
          {{"/time_step_s",
            "time step " + std::to_string(settings_.time_step_s) +
                " s is unstable for these materials: it must be <= " + std::to_string(kMaxRayleighFraction * rayleigh) +
                " s (50% of the smallest Rayleigh time " + std::to_string(rayleigh) + " s)"}});
    }
    dt_s_ = settings_.time_step_s;
  } else {
    dt_s_ = std::isfinite(rayleigh) ? settings_.rayleigh_fraction * rayleigh : 1e-5;
  }
  double r_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < particles_.moving_count(); ++i) r_min = std::min(r_min, particles_.radius_m()[i]);
  skin_m_ = settings_.skin_m > 0.0 ? settings_.skin_m : (std::isfinite(r_min) ? 0.4 * r_min : 1e-3);
}

void Simulation::refresh(bool histories_collected) {
  const std::size_t n = particles_.size();
  const std::size_t nm = particles_.moving_count();
  eval_velocity_m_s_.assign(n, Vec3::Zero());
  eval_angular_velocity_rad_s_.assign(n, Vec3::Zero());
  damping_rate_per_s_.assign(n, 0.0);
  spin_damping_rate_per_s_.assign(n, 0.0);
  const auto v = particles_.velocity_m_s();
  const auto w = particles_.angular_velocity_rad_s();
  for (std::size_t i = 0; i < nm; ++i) {
    eval_velocity_m_s_[i] = v[i];
    eval_angular_velocity_rad_s_[i] = w[i];
  }
  index_fixed_particles({particles_.position_m(), particles_.radius_m(), nm, skin_m_, settings_.parallel_min_items},
                        fixed_index_);
  fixed_index_moving_radius_m_ = -1.0;  // built for these grains: a replacement builds it again
  rebuild_neighbors(histories_collected);
  compute_forces(0.0);
  if (!bodies_.empty()) gather_body_forces(0.0);
}

void Simulation::set_integrator(Integrator integrator) {
  settings_.integrator = integrator;
  if (integrator != Integrator::synchronized_implicit_damping || damping_rates_needed_) return;
  damping_rates_needed_ = true;
  const std::size_t n = particles_.size();
  damping_rate_per_s_.assign(n, 0.0);
  spin_damping_rate_per_s_.assign(n, 0.0);
  owner_dashpot_sum_.assign(particles_.moving_count(), DashpotShare{});
  assign_with_headroom(partner_dashpot_, pairs_.partner_pairs.size(), DashpotShare{});
  assign_with_headroom(wall_dashpot_, wall_contact_particle_.size(), DashpotShare{});
}

void Simulation::run_steps(std::size_t steps) {
  for (std::size_t s = 0; s < steps; ++s) step();
}

void Simulation::run_until(double t_s) {
  while (time_s_ < t_s - 1e-12 * dt_s_) step();
}

// The arrays of the drift as plain pointers.
struct DriftArrays {
  Vec3* x;                          // positions (m)
  Vec3* v;                          // velocities (m/s)
  Vec3* w;                          // angular velocities (rad/s)
  const Vec3* f;                    // forces (N)
  const Vec3* t;                    // torques (N m)
  const double* inv_m;              // 1/kg
  const double* inv_i;              // 1/(kg m^2)
  Vec3* eval_v;                     // velocities the next forces see (m/s)
  Vec3* eval_w;                     // angular velocities the next forces see (rad/s)
  const Vec3* position_at_build;    // positions at the last list build (m)
  const double* damping_rate;       // own dashpot rate, sum gamma / m (1/s): implicit predictor
  const double* spin_damping_rate;  // own sum gamma_t arm^2 / I (1/s)
};

namespace {

DriftArrays drift_arrays(ParticleStore& p, std::vector<Vec3>& eval_v, std::vector<Vec3>& eval_w,
                         const std::vector<Vec3>& position_at_build, const std::vector<double>& damping_rate,
                         const std::vector<double>& spin_damping_rate) {
  return {p.position_m().data(),
          p.velocity_m_s().data(),
          p.angular_velocity_rad_s().data(),
          p.force_n().data(),
          p.torque_n_m().data(),
          p.inverse_mass_per_kg().data(),
          p.inverse_inertia_per_kg_m2().data(),
          eval_v.data(),
          eval_w.data(),
          position_at_build.data(),
          damping_rate.data(),
          spin_damping_rate.data()};
}

// Half kick and drift of particles [begin, end) (velocity Verlet, Allen & Tildesley 2017,
// "Computer Simulation of Liquids", 2nd ed., sec. 3.2.1); true when one of them has moved more
// than half the skin since the list was built. Takes everything by value: as a lambda capturing
// the step's scalars and spans by reference, every store to a double forced the compiler to
// reload them, and the drift took 32 % more time (perf samples on the Phi_L 0 % flow, one thread).
//
// The velocity the next forces see: v(t+dt/2) (standard Verlet), v(t+dt/2) + a dt/2
// (synchronised), or with the particle's own dashpots implicit (simulation.hpp): v* =
// (v(t+dt/2) + a dt/2 + (dt/2) c v*_old) / (1 + (dt/2) c), c its dashpot rate of the last evaluation.
template <Integrator kScheme>
bool drift_range(DriftArrays a, std::size_t begin, std::size_t end, double dt, double limit2) {
  const double half = 0.5 * dt;
  bool any = false;
  for (std::size_t i = begin; i < end; ++i) {
    const Vec3 dv = (half * a.inv_m[i]) * a.f[i];
    const Vec3 dw = (half * a.inv_i[i]) * a.t[i];
    a.v[i] += dv;
    a.w[i] += dw;
    a.x[i] += dt * a.v[i];
    if constexpr (kScheme == Integrator::standard_verlet) {
      a.eval_v[i] = a.v[i];
      a.eval_w[i] = a.w[i];
    } else if constexpr (kScheme == Integrator::synchronized_verlet) {
      a.eval_v[i] = a.v[i] + dv;
      a.eval_w[i] = a.w[i] + dw;
    } else {
      const double cv = half * a.damping_rate[i], cw = half * a.spin_damping_rate[i];
      a.eval_v[i] = (a.v[i] + dv + cv * a.eval_v[i]) / (1.0 + cv);
      a.eval_w[i] = (a.w[i] + dw + cw * a.eval_w[i]) / (1.0 + cw);
    }
    if ((a.x[i] - a.position_at_build[i]).squaredNorm() > limit2) any = true;
  }
  return any;
}

bool drift(const DriftArrays& a, std::size_t begin, std::size_t end, double dt, Integrator integrator, double limit2) {
  switch (integrator) {
    case Integrator::standard_verlet:
      return drift_range<Integrator::standard_verlet>(a, begin, end, dt, limit2);
    case Integrator::synchronized_implicit_damping:
      return drift_range<Integrator::synchronized_implicit_damping>(a, begin, end, dt, limit2);
    case Integrator::synchronized_verlet:
      break;
  }
  return drift_range<Integrator::synchronized_verlet>(a, begin, end, dt, limit2);
}

}  // namespace

void Simulation::step() {
  const double dt = dt_s_;
  const double half = 0.5 * dt;
  // Rigid bodies predict with the synchronised scheme under either synchronised integrator.
  const bool synchronized = settings_.integrator != Integrator::standard_verlet;
  // The drift also checks the Verlet-list displacement (one parallel loop, one barrier, instead
  // of a second pass over the positions).
  const double limit2 = 0.25 * skin_m_ * skin_m_;
  const DriftArrays arrays = drift_arrays(particles_, eval_velocity_m_s_, eval_angular_velocity_rad_s_,
                                          position_at_build_m_, damping_rate_per_s_, spin_damping_rate_per_s_);
  // The walls first: the drift reads no wall, so they may move (and go) before it as well as
  // after, and the step needs the rebuild decision before its forces.
  const bool walls_rebuild = advance_clock_and_walls(dt);
  if (!bodies_.empty()) {
    step_with_bodies(arrays, synchronized, limit2, walls_rebuild);
    return;
  }
  // One parallel region per step: the drift, a barrier, the forces. When a grain has moved far
  // enough (or a wall has), the region ends after the drift, the lists are rebuilt, and the
  // forces run in a region of their own. Every thread reads the flag after the barrier (which
  // orders the drift's stores before it), so all of them take the same branch.
  const bool team = step_uses_team();
  std::atomic<bool> moved_far{false};
  parallel_region(team, [&](std::size_t thread, std::size_t threads) {
    const std::size_t begin = thread_first_particle(thread, threads);
    const std::size_t end = thread_first_particle(thread + 1, threads);
    if (drift(arrays, begin, end, dt, settings_.integrator, limit2)) moved_far.store(true, std::memory_order_relaxed);
    if (team) {
#pragma omp barrier
    }
    if (walls_rebuild || moved_far.load(std::memory_order_relaxed)) return;
    forces_on_thread(dt, half, thread, threads, team);
  });
  if (walls_rebuild || moved_far.load(std::memory_order_relaxed)) {
    rebuild_neighbors();
    compute_forces(dt, half);
  }
}

void Simulation::step_with_bodies(const DriftArrays& arrays, bool synchronized, double limit2_m2, bool walls_rebuild) {
  // The same scheme as step() for every particle, in separate regions: the particles' drift (the
  // members' is left to their bodies), the bodies' kick, drift and rotation with their members
  // placed, the forces with the particles' closing half kick, the bodies' gather and closing kick.
  const double dt = dt_s_, half = 0.5 * dt_s_, limit2 = limit2_m2;
  std::atomic<bool> moved_far{false};
  parallel_region(step_uses_team(), [&](std::size_t thread, std::size_t threads) {
    bool any = false;
    for (std::size_t i = thread_first_particle(thread, threads); i < thread_first_particle(thread + 1, threads); ++i)
      if (body_of_particle_[i] == kNoBody) any = drift(arrays, i, i + 1, dt, settings_.integrator, limit2) || any;
    if (any) moved_far.store(true, std::memory_order_relaxed);
  });
  const bool members_far = kick_and_drift_bodies(dt, synchronized, limit2);
  if (walls_rebuild || members_far || moved_far.load(std::memory_order_relaxed)) rebuild_neighbors();
  compute_forces(dt, half);
  gather_body_forces(half);
}

bool Simulation::advance_clock_and_walls(double dt_s) {
  time_s_ += dt_s;
  ++steps_;
  if (time_s_ >= next_removal_time_s_) {
    for (std::size_t k = 0; k < walls_.size(); ++k)
      if (wall_active_[k] && time_s_ >= walls_[k].removal_time_s) remove_wall(k);
    update_next_removal_time();
  }
  return walls_moving_ && move_walls(dt_s);
}

void Simulation::spatial_sort() {
  const std::size_t nm = particles_.moving_count();
  if (nm < 2) return;
  const auto x = particles_.position_m();
  const auto r = particles_.radius_m();
  const double r_min = *std::min_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(nm));
  sort_grid_.build(x.subspan(0, nm), 2.0 * r_min + skin_m_, 2 * nm + 64);
  // The grid's counting sort is stable: its cell order is the stable sort of the particles by cell.
  const std::span<const std::uint32_t> order = sort_grid_.points_in_cell_order();
  // Integrator scratch follows the particles.
  sort_scratch_.resize(nm);
  for (std::vector<Vec3>* v : {&eval_velocity_m_s_, &eval_angular_velocity_rad_s_}) {
    for (std::size_t k = 0; k < nm; ++k) sort_scratch_[k] = (*v)[order[k]];
    std::copy(sort_scratch_.begin(), sort_scratch_.end(), v->begin());
  }
  if (damping_rates_needed_) {
    for (std::vector<double>* v : {&damping_rate_per_s_, &spin_damping_rate_per_s_}) {
      for (std::size_t k = 0; k < nm; ++k) sort_scratch_[k].x() = (*v)[order[k]];
      for (std::size_t k = 0; k < nm; ++k) (*v)[k] = sort_scratch_[k].x();
    }
  }
  particles_.permute_moving(order);
  if (!bodies_.empty()) index_body_members();
}

void Simulation::collect_pair_histories(HistorySnapshot& snap) const {
  snap.clear();
  const auto id = particles_.id();
  for (std::size_t k = 0; k < pairs_.size(); ++k)
    if (pair_touching_[k]) snap.add(particle_pair_key(id[pairs_.owner[k]], id[pairs_.partner[k]]), pair_history_[k]);
  snap.finish();
}

HistorySnapshot Simulation::touching_pair_histories() const {
  HistorySnapshot snap;
  collect_pair_histories(snap);
  return snap;
}

void Simulation::collect_wall_histories(HistorySnapshot& snap) const {
  snap.clear();
  const auto id = particles_.id();
  for (std::size_t k = 0; k < wall_contact_particle_.size(); ++k)
    if (wall_touching_[k]) snap.add({id[wall_contact_particle_[k]], wall_contact_wall_[k]}, wall_history_[k]);
  snap.finish();
}

void Simulation::rebuild_neighbors(bool histories_collected) {
  // 1. Keep the history of touching contacts, keyed by persistent ids (in buffers kept between
  //    rebuilds: no allocation once they have grown).
  if (!histories_collected) {
    collect_pair_histories(pair_snapshot_);
    collect_wall_histories(wall_snapshot_);
  }
  // 2. Reorder for locality now and then (ids keep the history valid).
  if (settings_.sort_every_rebuilds > 0 && rebuilds_ % static_cast<std::uint64_t>(settings_.sort_every_rebuilds) == 0)
    spatial_sort();
  // 3. The lists at the current positions, and the histories of the contacts that touched.
  const auto x = particles_.position_m();
  build_lists(x);
  attach_histories(pair_snapshot_, wall_snapshot_);
  position_at_build_m_.assign(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(particles_.moving_count()));
  ++rebuilds_;
}

void Simulation::build_lists(std::span<const Vec3> x) {
  // Particle pairs.
  const std::size_t nm = particles_.moving_count();
  PairSearchInput in{x, particles_.radius_m(), nm, skin_m_, settings_.parallel_min_items};
  build_pair_list(in, fixed_index_, grid_, pairs_);
  if (!bodies_.empty()) {
    const std::uint32_t* body = body_of_particle_.data();
    drop_pairs(pairs_, nm,
               [&](std::uint32_t i, std::uint32_t j) { return j < nm && body[i] != kNoBody && body[i] == body[j]; });
  }
  const std::size_t np = pairs_.size();
  assign_with_headroom(pair_history_, np, ContactHistory{});
  assign_with_headroom(pair_touching_, np, std::uint8_t{0});
  owner_force_sum_n_.resize(nm);
  owner_torque_sum_n_m_.resize(nm);
  // Zeroed, not just sized: the gather multiplies open slots by 0 (contact_forces.cpp).
  const std::size_t n_partner_slots = pairs_.partner_pairs.size();
  assign_with_headroom(partner_touching_, n_partner_slots, std::uint8_t{0});
  assign_with_headroom(partner_force_n_, n_partner_slots, Vec3(Vec3::Zero()));
  assign_with_headroom(partner_torque_n_m_, n_partner_slots, Vec3(Vec3::Zero()));
  if (damping_rates_needed_) {
    owner_dashpot_sum_.resize(nm);
    assign_with_headroom(partner_dashpot_, n_partner_slots, DashpotShare{});
  }

  // Wall candidates: walls within r + skin of each moving particle, in increasing wall order.
  std::fill(wall_moved_m_.begin(), wall_moved_m_.end(), 0.0);
  const auto r = particles_.radius_m();
  wall_contact_start_.assign(nm + 1, 0);
  wall_contact_particle_.clear();
  wall_contact_wall_.clear();
  const bool indexed = walls_.size() >= kWallIndexMinWalls;
  if (indexed) {
    double reach_max_m = 0.0;
    for (std::size_t i = 0; i < nm; ++i) reach_max_m = std::max(reach_max_m, r[i] + skin_m_);
    // Built with a margin of half the reach, the index stays valid until a wall has moved that far
    // (a lifted cylinder is indexed again every few list builds, not at each).
    if (reach_max_m + wall_index_moved_m_ > wall_index_reach_m_) {
      wall_index_reach_m_ = 1.5 * reach_max_m;
      wall_index_.build(walls_, wall_index_reach_m_);
      wall_index_moved_m_ = 0.0;
      std::fill(wall_moved_since_index_m_.begin(), wall_moved_since_index_m_.end(), 0.0);
    }
  }
  auto consider = [&](std::size_t i, std::size_t k, double reach) {
    if (!wall_active_[k]) return;
    const Wall& wall = walls_[k];
    if ((x[i].array() < wall.aabb_min().array() - reach).any() ||
        (x[i].array() > wall.aabb_max().array() + reach).any())
      return;
    if ((x[i] - wall.closest_point(x[i])).squaredNorm() < reach * reach) {
      wall_contact_particle_.push_back(static_cast<std::uint32_t>(i));
      wall_contact_wall_.push_back(static_cast<std::uint32_t>(k));
    }
  };
  for (std::size_t i = 0; i < nm; ++i) {
    const double reach = r[i] + skin_m_;
    if (indexed) {
      for (const std::uint32_t k : wall_index_.candidates(x[i])) consider(i, k, reach);
    } else {
      for (std::size_t k = 0; k < walls_.size(); ++k) consider(i, k, reach);
    }
    wall_contact_start_[i + 1] = static_cast<std::uint32_t>(wall_contact_particle_.size());
  }
  const std::size_t nw = wall_contact_particle_.size();
  for (auto* v : {&wall_force_n_, &wall_torque_n_m_, &wall_closest_m_}) {
    reserve_headroom(*v, nw);
    v->resize(nw);
  }
  if (damping_rates_needed_) assign_with_headroom(wall_dashpot_, nw, DashpotShare{});
  reserve_headroom(wall_feature_, nw);
  wall_feature_.resize(nw);
  assign_with_headroom(wall_counts_, nw, std::uint8_t{0});
  assign_with_headroom(wall_history_, nw, ContactHistory{});
  assign_with_headroom(wall_touching_, nw, std::uint8_t{0});
}

void Simulation::attach_histories(const HistorySnapshot& pair_snapshot, const HistorySnapshot& wall_snapshot) {
  // A contact that touched keeps its touching flag with its history: if it has opened by the next
  // force evaluation, that evaluation sees it open and clears the history (contact_forces.cpp).
  const auto id = particles_.id();
  parallel_for_static(pairs_.size(), use_team(pairs_.size(), settings_.parallel_min_items), [&](std::size_t k) {
    if (const ContactHistory* h = pair_snapshot.lookup(particle_pair_key(id[pairs_.owner[k]], id[pairs_.partner[k]]))) {
      pair_history_[k] = *h;
      pair_touching_[k] = 1;
    }
  });
  for (std::size_t k = 0; k < wall_contact_particle_.size(); ++k) {
    if (const ContactHistory* h = wall_snapshot.lookup({id[wall_contact_particle_[k]], wall_contact_wall_[k]})) {
      wall_history_[k] = *h;
      wall_touching_[k] = 1;
    }
  }
}

SimulationSnapshot Simulation::snapshot() const {
  SimulationSnapshot s;
  s.time_s = time_s_;
  s.time_step_s = dt_s_;
  s.skin_m = skin_m_;
  s.steps = steps_;
  s.rebuilds = rebuilds_;
  s.particles = particles_.arrays();
  s.position_at_build_m = position_at_build_m_;
  s.wall_active = wall_active_;
  for (const Wall& w : walls_)
    for (const Vec3& v : w.vertex_slots()) s.wall_vertices_m.push_back(v);
  s.wall_velocity_m_s = wall_velocity_m_s_;
  s.wall_moved_m = wall_moved_m_;
  HistorySnapshot pairs, walls;
  collect_pair_histories(pairs);
  collect_wall_histories(walls);
  pairs.for_each([&](const ContactKey& k, const ContactHistory& h) { s.pair_contacts.push_back({k, h}); });
  walls.for_each([&](const ContactKey& k, const ContactHistory& h) { s.wall_contacts.push_back({k, h}); });
  s.bodies = bodies_;
  s.eval_velocity_m_s = eval_velocity_m_s_;
  s.eval_angular_velocity_rad_s = eval_angular_velocity_rad_s_;
  s.damping_rate_per_s = damping_rate_per_s_;
  s.spin_damping_rate_per_s = spin_damping_rate_per_s_;
  return s;
}

Simulation::Simulation(SimulationSettings settings, std::vector<Material> materials,
                       const std::vector<std::vector<InteractionParameters>>& interactions, SimulationSnapshot snap,
                       std::vector<Wall> walls)
    : Simulation(settings, PairTable(materials, interactions, settings.damping_model), std::move(snap),
                 std::move(walls)) {}

Simulation::Simulation(SimulationSettings settings, PairTable table, SimulationSnapshot snap, std::vector<Wall> walls)
    : Simulation(std::move(settings), std::move(table), ParticleStore::from_arrays(std::move(snap.particles)),
                 std::move(walls), InputsOnly{}) {
  FieldErrors errors;
  if (snap.wall_active.size() != walls_.size() || snap.wall_vertices_m.size() != 4 * walls_.size() ||
      snap.wall_velocity_m_s.size() != walls_.size() || snap.wall_moved_m.size() != walls_.size())
    errors.push_back({"/walls", "the snapshot has " + std::to_string(snap.wall_active.size()) + " walls, the run " +
                                    std::to_string(walls_.size())});
  if (settings_.time_step_s > 0.0 && settings_.time_step_s != snap.time_step_s)
    errors.push_back({"/time_step_s", "the snapshot's time step differs from the settings'"});
  if (snap.position_at_build_m.size() != particles_.moving_count())
    errors.push_back({"/particles", "the snapshot's build positions do not match its moving particles"});
  throw_if_any(std::move(errors));
  // The run's own dt and skin: particles removed since the start may have changed what the
  // automatic choice would give now.
  dt_s_ = snap.time_step_s;
  skin_m_ = snap.skin_m;
  time_s_ = snap.time_s;
  steps_ = snap.steps;
  rebuilds_ = snap.rebuilds;
  wall_active_ = std::move(snap.wall_active);
  update_next_removal_time();
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    walls_[w].place_vertex_slots({snap.wall_vertices_m[4 * w], snap.wall_vertices_m[4 * w + 1],
                                  snap.wall_vertices_m[4 * w + 2], snap.wall_vertices_m[4 * w + 3]});
    set_wall_velocity(w, snap.wall_velocity_m_s[w]);
  }
  bodies_ = std::move(snap.bodies);
  if (!bodies_.empty()) index_body_members();
  const std::size_t n = particles_.size();
  eval_velocity_m_s_.assign(n, Vec3::Zero());
  eval_angular_velocity_rad_s_.assign(n, Vec3::Zero());
  damping_rate_per_s_.assign(n, 0.0);
  spin_damping_rate_per_s_.assign(n, 0.0);
  if (snap.eval_velocity_m_s.size() == n) {  // sizes checked together by read_snapshot
    eval_velocity_m_s_ = std::move(snap.eval_velocity_m_s);
    eval_angular_velocity_rad_s_ = std::move(snap.eval_angular_velocity_rad_s);
  }
  if (snap.damping_rate_per_s.size() == n) {
    damping_rate_per_s_ = std::move(snap.damping_rate_per_s);
    spin_damping_rate_per_s_ = std::move(snap.spin_damping_rate_per_s);
  }
  index_fixed_particles({particles_.position_m(), particles_.radius_m(), particles_.moving_count(), skin_m_,
                         settings_.parallel_min_items},
                        fixed_index_);
  fixed_index_moving_radius_m_ = -1.0;
  // The list of the last build, from the positions it was built at (fixed particles never move).
  std::vector<Vec3> at_build(particles_.position_m().begin(), particles_.position_m().end());
  std::copy(snap.position_at_build_m.begin(), snap.position_at_build_m.end(), at_build.begin());
  build_lists(at_build);
  for (const ContactState& c : snap.pair_contacts) pair_snapshot_.add(c.key, c.history);
  for (const ContactState& c : snap.wall_contacts) wall_snapshot_.add(c.key, c.history);
  pair_snapshot_.finish();
  wall_snapshot_.finish();
  attach_histories(pair_snapshot_, wall_snapshot_);
  position_at_build_m_ = std::move(snap.position_at_build_m);
  wall_moved_m_ = std::move(snap.wall_moved_m);  // after build_lists, which zeroes it
}

void Simulation::set_wall_velocity(std::size_t w, const Vec3& velocity_m_s) {
  wall_velocity_m_s_.at(w) = velocity_m_s;
  walls_moving_ = false;
  for (std::size_t k = 0; k < walls_.size(); ++k)
    if (wall_active_[k] && wall_velocity_m_s_[k] != Vec3::Zero()) walls_moving_ = true;
}

bool Simulation::move_walls(double dt_s) {
  // A wall may approach a particle by at most skin/2 between builds, as a particle may: together
  // they close at most the skin, so no contact is missed.
  bool rebuild = false;
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    if (!wall_active_[k] || wall_velocity_m_s_[k] == Vec3::Zero()) continue;
    const Vec3 d = dt_s * wall_velocity_m_s_[k];
    walls_[k].translate(d);
    wall_moved_m_[k] += d.norm();
    wall_index_moved_m_ = std::max(wall_index_moved_m_, wall_moved_since_index_m_[k] += d.norm());
    rebuild = rebuild || wall_moved_m_[k] > 0.5 * skin_m_;
  }
  return rebuild;
}

void Simulation::remove_wall(std::size_t w) {
  if (!wall_active_.at(w)) return;
  wall_active_[w] = 0;
  for (std::size_t k = 0; k < wall_contact_wall_.size(); ++k) {
    if (wall_contact_wall_[k] == w) {
      wall_touching_[k] = 0;
      wall_history_[k] = ContactHistory{};
    }
  }
  set_wall_velocity(w, wall_velocity_m_s_[w]);  // recounts the moving walls
}

std::size_t Simulation::remove_moving(std::span<const std::uint8_t> flags) {
  // Velocities are at full step here; forces are recomputed for the remaining particles. The
  // touching contacts' histories are taken by ids first: the lists hold store indices, which the
  // removal shifts (taken after it, a contact's history went to whichever pair's shifted indices
  // named its ids).
  collect_pair_histories(pair_snapshot_);
  collect_wall_histories(wall_snapshot_);
  if (bodies_.empty()) {
    const std::size_t removed = particles_.remove_moving(flags);
    if (removed > 0) refresh(true);
    return removed;
  }
  body_flags_.assign(flags.begin(), flags.end());
  remove_flagged_bodies(body_flags_);
  const std::size_t removed = particles_.remove_moving(body_flags_);
  index_body_members();
  if (removed > 0) refresh(true);
  return removed;
}

void Simulation::zero_velocities() {
  auto v = particles_.velocity_m_s();
  auto w = particles_.angular_velocity_rad_s();
  for (std::size_t i = 0; i < particles_.moving_count(); ++i) {
    v[i].setZero();
    w[i].setZero();
  }
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    bodies_.velocity_m_s[b].setZero();
    bodies_.angular_momentum_kg_m2_s[b].setZero();
  }
  refresh();
}

void Simulation::replace_moving_particles(const SimulationSnapshot& s) {
  if (!bodies_.empty())
    throw InvalidInput(FieldErrors{{"/bodies", "the moving particles of rigid bodies cannot be replaced"}});
  particles_.replace_moving(s.particles);
  const std::size_t n = particles_.size(), nm = particles_.moving_count();
  eval_velocity_m_s_.assign(n, Vec3::Zero());
  eval_angular_velocity_rad_s_.assign(n, Vec3::Zero());
  damping_rate_per_s_.assign(n, 0.0);
  spin_damping_rate_per_s_.assign(n, 0.0);
  const auto copy_moving = [nm](const auto& from, auto& to) {
    if (from.size() >= nm) std::copy(from.begin(), from.begin() + static_cast<std::ptrdiff_t>(nm), to.begin());
  };
  if (s.eval_velocity_m_s.size() == s.particles.id.size() && s.damping_rate_per_s.size() == s.particles.id.size()) {
    copy_moving(s.eval_velocity_m_s, eval_velocity_m_s_);
    copy_moving(s.eval_angular_velocity_rad_s, eval_angular_velocity_rad_s_);
    copy_moving(s.damping_rate_per_s, damping_rate_per_s_);
    copy_moving(s.spin_damping_rate_per_s, spin_damping_rate_per_s_);
  }
  const std::vector<ContactState>& pair_contacts = s.pair_contacts;
  const std::vector<ContactState>& wall_contacts = s.wall_contacts;
  // The fixed index's cells are as large as the longest reach of a moving particle: built again
  // only when a larger grain has arrived (the fixed particles are the same).
  const auto radii = particles_.radius_m();
  const double r_max = nm ? *std::max_element(radii.begin(), radii.begin() + static_cast<std::ptrdiff_t>(nm)) : 0.0;
  if (r_max > fixed_index_moving_radius_m_) {
    index_fixed_particles({particles_.position_m(), radii, nm, skin_m_, settings_.parallel_min_items}, fixed_index_);
    fixed_index_moving_radius_m_ = r_max;
  }
  const auto x = particles_.position_m();
  build_lists(x);
  pair_snapshot_.clear();
  wall_snapshot_.clear();
  for (const ContactState& c : pair_contacts) pair_snapshot_.add(c.key, c.history);
  for (const ContactState& c : wall_contacts) wall_snapshot_.add(c.key, c.history);
  pair_snapshot_.finish();
  wall_snapshot_.finish();
  attach_histories(pair_snapshot_, wall_snapshot_);
  position_at_build_m_.assign(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(nm));
}

void Simulation::restore_moving_state(const SimulationSnapshot& s) {
  if (s.wall_active.size() != walls_.size() || s.wall_vertices_m.size() != 4 * walls_.size() ||
      s.wall_velocity_m_s.size() != walls_.size() || s.wall_moved_m.size() != walls_.size())
    throw InvalidInput(FieldErrors{{"/walls", "the state has " + std::to_string(s.wall_active.size()) +
                                                  " walls, this simulation " + std::to_string(walls_.size())}});
  // The walls first: the lists below are built against them.
  wall_active_ = s.wall_active;
  update_next_removal_time();
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    walls_[w].place_vertex_slots({s.wall_vertices_m[4 * w], s.wall_vertices_m[4 * w + 1], s.wall_vertices_m[4 * w + 2],
                                  s.wall_vertices_m[4 * w + 3]});
    set_wall_velocity(w, s.wall_velocity_m_s[w]);
  }
  replace_moving_particles(s);
  wall_moved_m_ = s.wall_moved_m;  // after the lists, which zero it
  time_s_ = s.time_s;
  steps_ = s.steps;
  rebuilds_ = s.rebuilds;
}

void Simulation::overwrite_moving_state(std::size_t i, const Vec3& position_m, const Vec3& velocity_m_s,
                                        const Vec3& angular_velocity_rad_s, const Vec3& force_n,
                                        const Vec3& torque_n_m) {
  particles_.position_m()[i] = position_m;
  particles_.velocity_m_s()[i] = velocity_m_s;
  particles_.angular_velocity_rad_s()[i] = angular_velocity_rad_s;
  particles_.force_n()[i] = force_n;
  particles_.torque_n_m()[i] = torque_n_m;
}

Simulation::PredictorState Simulation::predictor_state(std::size_t i) const {
  PredictorState s;
  s.eval_velocity_m_s = eval_velocity_m_s_[i];
  s.eval_angular_velocity_rad_s = eval_angular_velocity_rad_s_[i];
  if (damping_rates_needed_) {
    s.damping_rate_per_s = damping_rate_per_s_[i];
    s.spin_damping_rate_per_s = spin_damping_rate_per_s_[i];
  }
  return s;
}

void Simulation::overwrite_predictor_state(std::size_t i, const PredictorState& s) {
  eval_velocity_m_s_[i] = s.eval_velocity_m_s;
  eval_angular_velocity_rad_s_[i] = s.eval_angular_velocity_rad_s;
  if (damping_rates_needed_) {
    damping_rate_per_s_[i] = s.damping_rate_per_s;
    spin_damping_rate_per_s_[i] = s.spin_damping_rate_per_s;
  }
}

Diagnostics Simulation::diagnostics() const {
  Diagnostics d;
  const std::size_t nm = particles_.moving_count();
  const auto v = particles_.velocity_m_s();
  const auto w = particles_.angular_velocity_rad_s();
  const auto m = particles_.mass_kg();
  const auto inertia = particles_.inertia_kg_m2();
  d.time_s = time_s_;
  d.moving_particles = grain_count();  // a clump counts once
  // A member of a rigid body has no energy of its own: its body's counts (members have zero inertia).
  const bool bodies = !bodies_.empty();
  d.kinetic_energy_translational_j = deterministic_sum(nm, [&](std::size_t i) {
    return bodies && body_of_particle_[i] != kNoBody ? 0.0 : 0.5 * m[i] * v[i].squaredNorm();
  });
  d.kinetic_energy_rotational_j =
      deterministic_sum(nm, [&](std::size_t i) { return 0.5 * inertia[i] * w[i].squaredNorm(); });
  if (bodies) {
    d.kinetic_energy_translational_j +=
        deterministic_sum(bodies_.size(), [&](std::size_t b) { return bodies_.translational_energy_j(b); });
    d.kinetic_energy_rotational_j +=
        deterministic_sum(bodies_.size(), [&](std::size_t b) { return bodies_.rotational_energy_j(b); });
  }
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (!pair_touching_[k]) continue;
    if (pairs_.partner[k] < nm)
      ++d.contacts_moving_moving;
    else
      ++d.contacts_moving_fixed;
  }
  for (std::uint8_t touching : wall_touching_) d.contacts_moving_wall += touching;
  return d;
}

void Simulation::contact_flags(std::vector<std::uint8_t>& flags) const {
  const std::size_t nm = particles_.moving_count();
  flags.assign(nm, 0);
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (!pair_touching_[k]) continue;
    flags[pairs_.owner[k]] = 1;
    if (pairs_.partner[k] < nm) flags[pairs_.partner[k]] = 1;
  }
  for (std::size_t k = 0; k < wall_contact_particle_.size(); ++k)
    if (wall_touching_[k]) flags[wall_contact_particle_[k]] = 1;
}

double Simulation::potential_energy_j() const {
  const auto x = particles_.position_m();
  const auto m = particles_.mass_kg();
  const Vec3 g = settings_.gravity_m_s2;
  // A rigid body's weight acts at its centre of mass, not at its members' centres.
  const bool bodies = !bodies_.empty();
  double energy = deterministic_sum(particles_.moving_count(), [&](std::size_t i) {
    return bodies && body_of_particle_[i] != kNoBody ? 0.0 : -m[i] * g.dot(x[i]);
  });
  if (bodies)
    energy += deterministic_sum(
        bodies_.size(), [&](std::size_t b) { return -bodies_.mass_kg[b] * g.dot(bodies_.center_of_mass_m[b]); });
  return energy;
}

MemoryUsage Simulation::memory_usage() const {
  MemoryUsage u;
  const std::size_t n = particles_.size();
  u.particle_bytes =
      particles_.bytes_per_particle() * n +
      (eval_velocity_m_s_.capacity() + eval_angular_velocity_rad_s_.capacity() + position_at_build_m_.capacity() +
       owner_force_sum_n_.capacity() + owner_torque_sum_n_m_.capacity() + sort_scratch_.capacity()) *
          sizeof(Vec3) +
      grid_.capacity_bytes() + sort_grid_.capacity_bytes();
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(typename std::decay_t<decltype(v)>::value_type); };
  u.contact_bytes = bytes(pairs_.owner) + bytes(pairs_.partner) + bytes(pairs_.owner_start) +
                    bytes(pairs_.partner_start) + bytes(pairs_.partner_pairs) + bytes(pairs_.partner_slot) +
                    bytes(pair_history_) + bytes(pair_touching_) + bytes(partner_touching_) + bytes(partner_force_n_) +
                    bytes(partner_torque_n_m_) + bytes(wall_contact_start_) + bytes(wall_contact_particle_) +
                    bytes(wall_contact_wall_) + bytes(wall_history_) + bytes(wall_touching_) + bytes(wall_force_n_) +
                    bytes(wall_torque_n_m_) + bytes(pairs_.partner_fill) + pair_snapshot_.capacity_bytes() +
                    wall_snapshot_.capacity_bytes();
  u.pairs = pairs_.size();
  return u;
}

}  // namespace scree
