#pragma once
// The DEM simulation: owns the particles, walls and contact state, and advances them in time.
//
// Step (synchronised velocity Verlet; Vyas et al. 2024, arXiv:2410.14798, merged in LAMMPS as
// the revised velocity-Verlet of fix nve/sphere): with a(t) = F(t)/m,
//   v(t+dt/2) = v(t) + a(t) dt/2,  x(t+dt) = x(t) + v(t+dt/2) dt          (same for omega)
//   contact forces at x(t+dt) with the predicted full-step velocity v*(t+dt) = v(t) + a(t) dt
//   v(t+dt)   = v(t+dt/2) + a(t+dt) dt/2
// Standard velocity Verlet evaluates the velocity-dependent forces (damping, the tangential
// spring increment) with v(t+dt/2), half a step behind the positions; with static friction and
// size ratios above ~3 that lag makes small grains stick unphysically (Vyas et al.). The
// standard scheme is kept as an option so tests can show the difference, and because it is
// what LIGGGHTS 3.8's fix nve/sphere does (job spec run.integrator = "velocity_verlet").
//
// The synchronised scheme's dashpots are stable only for gamma dt / m < 1, the standard one's
// for < 2 (docs/physics.md, "How far the step can go"). The third scheme,
// synchronized_implicit_damping, predicts v* with each grain's own dashpots taken implicitly:
//   v*(t+dt) = (v(t+dt/2) + a(t) dt/2 + (dt/2) c v*(t)) / (1 + (dt/2) c),
// c = sum over its contacts of gamma / m (for the spin: gamma_t arm^2 / I). a(t) holds
// -c v*(t) (its dashpots at the last evaluation), so this is a(t) with its own dashpots moved to
// the new v*: a backward-Euler step in the grain's own damping, a Jacobi step in the partners'.
// Where v* changes smoothly it is the synchronised prediction to O(dt^2); for one grain against
// fixed partners it is stable far beyond gamma dt / m = 2, for two free grains to about 2.
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "bodies/rigid_bodies.hpp"
#include "contact/contact_history.hpp"
#include "contact/pair_table.hpp"
#include "contact/rolling_resistance.hpp"
#include "core/field_error.hpp"
#include "core/vec3.hpp"
#include "geometry/wall.hpp"
#include "integrate/air_drag.hpp"
#include "neighbor/cell_grid.hpp"
#include "neighbor/pair_list.hpp"
#include "neighbor/wall_index.hpp"
#include "particles/material.hpp"
#include "particles/particle_store.hpp"
#include "simulation/simulation_snapshot.hpp"

namespace scree {

enum class Integrator { synchronized_verlet, standard_verlet, synchronized_implicit_damping };

struct DriftArrays;  // the particle arrays the step's drift reads and writes (simulation.cpp)

// One contact's dashpots as one grain feels them: the normal coefficient gamma_n (N s/m) and the
// tangential one times the squared lever arm, gamma_t arm^2 (N m s), for the implicit predictor.
struct DashpotShare {
  double translation_n_s_m = 0.0;
  double rotation_n_m_s = 0.0;
};

struct SimulationSettings {
  Vec3 gravity_m_s2 = Vec3(0.0, 0.0, -9.81);
  double time_step_s = 0.0;        // 0: automatic, rayleigh_fraction x smallest Rayleigh time
  double rayleigh_fraction = 0.2;  // used when time_step_s == 0; must be in (0, 0.5]
  double skin_m = 0.0;             // Verlet skin; 0: automatic, 0.4 x smallest moving radius
  int sort_every_rebuilds = 16;    // spatial sort of moving particles every N list rebuilds; 0: never
  RollingModel rolling_model = RollingModel::none;
  DampingModel damping_model = DampingModel::exact_no_pull;
  // The tangential Coulomb test and how stored springs follow a turning contact
  // (contact/tangential_history.hpp); uniform for the whole simulation.
  CoulombTest tangential_coulomb = CoulombTest::spring_and_dashpot;
  HistoryFrame history_frame = HistoryFrame::rotate;
  Integrator integrator = Integrator::synchronized_verlet;
  AirDrag air_drag;  // quadratic drag in still air; off (density 0) by default
  // Loops over fewer items (particles; listed pairs: twice this) run on the calling thread: below
  // this an OpenMP fork/join costs more than the work. Results never depend on it (every item is
  // computed independently). Waking a sleeping thread (OMP_WAIT_POLICY=passive, as the server runs
  // jobs) cost ~70 us per parallel region on the 2-vCPU VM of docs/performance.md ("Round 5"),
  // the work of ~5 000 pairs: with 2048 the 336-grain paper case ran 1.6x slower on 2 threads.
  std::size_t parallel_min_items = 8192;

  FieldErrors validate() const;
};

struct Diagnostics {
  double time_s = 0.0;
  std::size_t moving_particles = 0;  // grains: a rigid body (clump) counts once, its contact points each
  double kinetic_energy_translational_j = 0.0;
  double kinetic_energy_rotational_j = 0.0;
  double kinetic_energy_total_j() const { return kinetic_energy_translational_j + kinetic_energy_rotational_j; }
  double kinetic_energy_mean_j() const {
    return moving_particles ? kinetic_energy_total_j() / static_cast<double>(moving_particles) : 0.0;
  }
  std::size_t contacts_moving_moving = 0;  // touching pairs of two moving particles
  std::size_t contacts_moving_fixed = 0;   // touching pairs of a moving and a fixed particle
  std::size_t contacts_moving_wall = 0;    // touching particle-wall contacts
  // Mean contacts per moving particle among moving particles only (grain-grain).
  double coordination_moving() const {
    return moving_particles ? 2.0 * static_cast<double>(contacts_moving_moving) / static_cast<double>(moving_particles)
                            : 0.0;
  }
  // Mean contacts per moving particle counting fixed particles and walls too.
  double coordination_all() const {
    return moving_particles ? (2.0 * static_cast<double>(contacts_moving_moving) +
                               static_cast<double>(contacts_moving_fixed + contacts_moving_wall)) /
                                  static_cast<double>(moving_particles)
                            : 0.0;
  }
};

struct MemoryUsage {
  std::size_t particle_bytes = 0;  // store, integrator arrays, cell grids, sort scratch
  std::size_t contact_bytes = 0;   // pair lists, histories, per-pair results, rebuild snapshots
  std::size_t pairs = 0;
};

class Simulation {
 public:
  // interactions[a][b] (a <= b read) are the contact parameters of materials a and b.
  // Throws InvalidInput on bad settings, materials, walls, particles or an unstable time step.
  Simulation(SimulationSettings settings, std::vector<Material> materials,
             const std::vector<std::vector<InteractionParameters>>& interactions, ParticleStore particles,
             std::vector<Wall> walls);
  // Continues a run from snapshot(): the same settings, materials, interactions and walls as the
  // simulation that took it give bitwise the steps it would have taken. Throws InvalidInput when
  // the snapshot does not fit them (wall count, time step, particle arrays).
  Simulation(SimulationSettings settings, std::vector<Material> materials,
             const std::vector<std::vector<InteractionParameters>>& interactions, SimulationSnapshot snapshot,
             std::vector<Wall> walls);
  // The same from a contact table already built for these materials and settings.damping_model
  // (building one solves for every pair's damping: a rank rebuilding its simulation at each
  // exchange of particles keeps its table; engine/distributed).
  Simulation(SimulationSettings settings, PairTable table, SimulationSnapshot snapshot, std::vector<Wall> walls);

  // The whole state between two steps (see simulation_snapshot.hpp), rigid bodies included.
  SimulationSnapshot snapshot() const;

  // Joins moving particles into rigid bodies (clumps; bodies/rigid_bodies.hpp) from now on. Each
  // member keeps its radius and material for contacts, gets its share of the body's mass (by its
  // sphere's volume) for its weight and its contacts' damping, and moves with the body; members
  // of one body never touch each other. The body's force is its weight plus its members'
  // contact (and drag) forces, its torque their moments about its centre of mass plus their
  // contact torques (Favier et al. 1999, Eng. Comput. 16, 467; the gather of LAMMPS fix rigid).
  // Translation by velocity Verlet, rotation by the DLM splitting (bodies/rigid_body_motion.hpp),
  // with the same predicted velocities for the forces as particles (Integrator). Throws
  // InvalidInput (pointers /bodies/<b>/...) on a member that is no moving particle or is in two
  // bodies, a mass or inertia not finite and > 0, or a state that is not finite.
  void attach_rigid_bodies(std::vector<RigidBodyInit> bodies);
  const RigidBodies& rigid_bodies() const { return bodies_; }
  // Grains: the moving particles that are no member of a body, plus the bodies.
  std::size_t grain_count() const;
  // Per moving particle: the body it is a member of, or kNoBody.
  static constexpr std::uint32_t kNoBody = 0xffffffffu;
  std::span<const std::uint32_t> body_of_particle() const { return body_of_particle_; }

  void step();
  void run_steps(std::size_t steps);
  // Advances until time_s() >= t (whole steps).
  void run_until(double t_s);

  double time_s() const { return time_s_; }
  double time_step_s() const { return dt_s_; }
  double skin_m() const { return skin_m_; }
  std::uint64_t steps_taken() const { return steps_; }
  std::uint64_t neighbor_rebuilds() const { return rebuilds_; }
  const SimulationSettings& settings() const { return settings_; }
  // The scheme of the steps from now on (the scenario settles a tank with one and flows with
  // another; positions, velocities and contact history carry over as they are).
  // Switching to synchronized_implicit_damping on a simulation built with another scheme: its
  // first step predicts with zero dashpot rates (the synchronised prediction); the rates follow
  // from that step's forces on.
  void set_integrator(Integrator integrator);
  const PairTable& pair_table() const { return pairs_table_; }

  const ParticleStore& particles() const { return particles_; }
  const std::vector<Wall>& walls() const { return walls_; }
  bool wall_active(std::size_t w) const { return wall_active_[w] != 0; }
  // The force the moving particles exert on the walls [first_wall, end_wall) at the last force
  // evaluation (N): minus the sum of those walls' contact forces on the particles (Newton's third
  // law), summed in contact order, so it does not depend on the thread count.
  Vec3 force_on_walls_n(std::size_t first_wall, std::size_t end_wall) const;
  // Removes a wall now (e.g. opens a gate); its contacts and their history end.
  void remove_wall(std::size_t w);
  // Moves wall w rigidly at this velocity from the next step on (zero: it stops).
  void set_wall_velocity(std::size_t w, const Vec3& velocity_m_s);
  const Vec3& wall_velocity_m_s(std::size_t w) const { return wall_velocity_m_s_[w]; }

  // Removes the moving particles whose flag is set; returns how many. History of the others is
  // kept. A flagged member of a rigid body removes its whole body.
  std::size_t remove_moving(std::span<const std::uint8_t> flags);
  // Sets every moving particle's velocity and spin to zero (e.g. after settling).
  void zero_velocities();
  // Rebuilds the lists and recomputes the forces at the current state with no history increment,
  // as after a removal (remove_moving) or zero_velocities: a rank that removed none of the grains
  // the whole simulation lost (engine/distributed).
  void refresh_forces() { refresh(); }
  // Replaces the moving particles with `moving` (its moving block only) and the touching
  // contacts with these, keeping the fixed particles, walls and clock; the lists are built at the
  // new positions. A rank's new owned and ghost particles after an exchange (engine/distributed).
  // Throws InvalidInput on bad arrays, or when the simulation holds rigid bodies.
  // The implicit predictor's state (eval and dashpot-rate arrays of `moving`, when they hold one
  // entry per particle of its moving block) carries over; without them it starts afresh.
  void replace_moving_particles(const SimulationSnapshot& moving);
  // The moving particles, their contacts, the clock and the walls of `s`, whose particles are a
  // moving block only (moving_count == size), keeping this simulation's fixed particles: a copy
  // kept up to date with a simulation stepped elsewhere (rank 0's view of a run over MPI ranks).
  void restore_moving_state(const SimulationSnapshot& s);
  // Overwrites moving particle i's whole state between two steps with another copy's: a ghost
  // updated from the rank that owns it (engine/distributed). Lists and histories stay as they are.
  void overwrite_moving_state(std::size_t i, const Vec3& position_m, const Vec3& velocity_m_s,
                              const Vec3& angular_velocity_rad_s, const Vec3& force_n, const Vec3& torque_n_m);
  // What the next step's prediction starts from besides the state (simulation.hpp, the implicit
  // predictor): the velocities the last forces saw and the particle's own dashpot rates (zero
  // unless the scheme is synchronized_implicit_damping). A ghost takes its owner's.
  struct PredictorState {
    Vec3 eval_velocity_m_s = Vec3::Zero(), eval_angular_velocity_rad_s = Vec3::Zero();
    double damping_rate_per_s = 0.0, spin_damping_rate_per_s = 0.0;
  };
  PredictorState predictor_state(std::size_t i) const;
  void overwrite_predictor_state(std::size_t i, const PredictorState& state);

  Diagnostics diagnostics() const;
  // flags[i] = 1 for each moving particle i touching a particle or wall (size: moving_count()).
  void contact_flags(std::vector<std::uint8_t>& flags) const;
  // Elastic energy stored in normal and tangential springs of touching contacts (J).
  double contact_elastic_energy_j() const;
  // Gravitational potential energy of moving particles relative to the origin (J).
  double potential_energy_j() const;
  MemoryUsage memory_usage() const;

  // The current pair list (for tests and observers).
  const PairList& pair_list() const { return pairs_; }
  // The histories of touching particle pairs, keyed by particle ids (for tests).
  HistorySnapshot touching_pair_histories() const;

 private:
  // The members set from the inputs and the inputs validated (time step and skin chosen); what
  // the public constructors share before each sets up its own state.
  struct InputsOnly {};
  Simulation(SimulationSettings settings, PairTable table, ParticleStore particles, std::vector<Wall> walls,
             InputsOnly);
  void validate_inputs();
  // The steps of a simulation with rigid bodies (simulation_bodies.cpp): the particles' drift,
  // the bodies' kick, drift and rotation with their members placed, the forces, the bodies'
  // gather and closing kick.
  // The rest of step() once the clock and walls have advanced (arrays: the drift's, simulation.cpp).
  void step_with_bodies(const DriftArrays& arrays, bool synchronized, double limit2_m2, bool walls_rebuild);
  // Body half kick, drift and free rotation, then the members' positions and velocities (and the
  // velocities the next forces see); true when a member has moved more than half the skin.
  bool kick_and_drift_bodies(double dt_s, bool synchronized, double limit2_m2);
  // The bodies' forces and torques from their members' (gather_forces must have run); with
  // half_kick_dt_s > 0 also their closing half kick, and their members' velocities after it.
  void gather_body_forces(double half_kick_dt_s);
  // index_of_id_: the store index of each moving particle's id (kNoBody where none).
  void index_moving_ids();
  // The members' store indices and body_of_particle_, after the store has been reordered.
  void index_body_members();
  // Removes the bodies of the flagged members and flags all their members (flags: per moving particle).
  void remove_flagged_bodies(std::vector<std::uint8_t>& flags);
  // histories_collected: pair_snapshot_ and wall_snapshot_ already hold the touching contacts'
  // histories (taken before the store changed: a removal shifts the indices the lists hold).
  void rebuild_neighbors(bool histories_collected = false);
  // Translates the moving walls by their velocity x dt; true when one has moved far enough since
  // the last build that the wall candidates must be found again.
  bool move_walls(double dt_s);
  // The pair list and wall candidates of the particles at `positions` (store order); every
  // contact starts untouched with a zero history.
  void build_lists(std::span<const Vec3> positions);
  // Histories (and touching flags) of the contacts that were touching, found by their keys.
  void attach_histories(const HistorySnapshot& pairs, const HistorySnapshot& walls);
  void collect_wall_histories(HistorySnapshot& snap) const;
  // Forces at the current positions; with half_kick_dt_s > 0 also the closing half kick of a step.
  void compute_forces(double history_dt_s, double half_kick_dt_s = 0.0);
  // The forces' part of one thread of the team (`team`: whether there is a team; thread of
  // threads): the three stages over its moving particles [first, end) — the pairs they own
  // (vectorised kernel, all models), their wall contacts, a team barrier, the gather of their sums.
  void forces_on_thread(double history_dt_s, double half_kick_dt_s, std::size_t thread, std::size_t threads, bool team);
  template <class Rolling>
  void forces_on_thread_with(double history_dt_s, double half_kick_dt_s, std::size_t thread, std::size_t threads,
                             bool team);
  // Advances the clock by dt and the walls with it (removals due by the new time, motion);
  // true when a wall has moved far enough that the lists must be rebuilt.
  bool advance_clock_and_walls(double dt_s);
  void pair_forces(double history_dt_s, std::size_t first_owner, std::size_t end_owner);
  template <class Rolling>
  void wall_forces(double history_dt_s, std::size_t first_particle, std::size_t end_particle);
  // Wall contacts [first, end) of one particle on a connected surface: a contact that repeats
  // another (the same shared edge or corner, or an edge or corner of a face it touches) stops
  // counting, and a contact that starts counting takes over the history of one on the same
  // surface that has just stopped (a grain sliding from one triangle onto the next).
  void resolve_surface_contacts(std::uint32_t first, std::uint32_t end);
  void update_next_removal_time();
  void gather_forces(double half_kick_dt_s, std::size_t first_particle, std::size_t end_particle);
  template <bool kRates>  // kRates: also the implicit predictor's dashpot rates
  void gather_forces_with(double half_kick_dt_s, std::size_t first_particle, std::size_t end_particle);
  // Every per-step loop over the moving particles (the drift and the three stages of the forces)
  // splits them the same way: thread t of `threads` takes the contiguous particles
  // [thread_first_particle(t), thread_first_particle(t + 1)), balanced on the listed pairs they
  // own plus a per-particle share.
  std::size_t thread_first_particle(std::size_t thread, std::size_t threads) const;
  bool step_uses_team() const;  // whether the per-step loops run on the team (all or none)
  // Rebuild and recompute forces at the current state, no history increment (histories_collected:
  // as rebuild_neighbors).
  void refresh(bool histories_collected = false);
  void spatial_sort();
  void collect_pair_histories(HistorySnapshot& snap) const;  // touching pairs' histories, by ids

  SimulationSettings settings_;
  std::vector<Material> materials_;
  PairTable pairs_table_;
  ParticleStore particles_;
  std::vector<Wall> walls_;
  std::vector<std::uint8_t> wall_active_;
  std::vector<Vec3> wall_velocity_m_s_;  // rigid translation of each wall (m/s)
  std::vector<double> wall_moved_m_;     // distance each wall moved since the last list build (m)
  bool walls_moving_ = false;            // any active wall with a non-zero velocity
  bool surface_walls_ = false;           // any wall of a connected surface (Wall::surface_id)
  double next_removal_time_s_ = std::numeric_limits<double>::infinity();  // earliest pending removal
  // Many walls (a mesh): the wall candidates come from a spatial index, rebuilt when a wall has
  // moved or the reach has grown; few walls: every wall is tested.
  static constexpr std::size_t kWallIndexMinWalls = 32;
  WallIndex wall_index_;
  double wall_index_reach_m_ = -1.0;  // the reach the index was built for (< 0: not built)
  double wall_index_moved_m_ = 0.0;   // farthest any wall has moved since the index was built
  std::vector<double> wall_moved_since_index_m_;

  double dt_s_ = 0.0;
  double skin_m_ = 0.0;
  double time_s_ = 0.0;
  std::uint64_t steps_ = 0;
  std::uint64_t rebuilds_ = 0;

  // Integrator state: velocities used by the force evaluation (all particles; zero when fixed).
  std::vector<Vec3> eval_velocity_m_s_, eval_angular_velocity_rad_s_;
  // synchronized_implicit_damping: each moving particle's own dashpot rates from the last force
  // evaluation, sum gamma / m and sum gamma_t arm^2 / I (1/s), written by gather_forces once the
  // scheme has been set (from then on, so a settling phase with another scheme keeps them fresh).
  bool damping_rates_needed_ = false;
  std::vector<double> damping_rate_per_s_, spin_damping_rate_per_s_;
  std::vector<Vec3> position_at_build_m_;

  // Particle-particle contacts.
  CellGrid grid_;
  FixedParticleIndex fixed_index_;  // rebuilt by refresh(): fixed particles never move
  // The largest moving radius fixed_index_ was last built for by replace_moving_particles (m; the
  // other builds reset it).
  double fixed_index_moving_radius_m_ = -1.0;
  PairList pairs_;
  std::vector<ContactHistory> pair_history_;
  std::vector<std::uint8_t> pair_touching_;
  // Per moving particle: gravity (+ drag) plus the owner's shares of its pairs, summed by the
  // pair loop in pair order (each owner's pairs are on one thread); the gather adds the rest.
  std::vector<Vec3> owner_force_sum_n_, owner_torque_sum_n_m_;
  // The partner's share of each moving-moving pair, in partner order (slot q of PairList::
  // partner_pairs): the gather reads it contiguously instead of jumping through the pair list.
  std::vector<std::uint8_t> partner_touching_;
  std::vector<Vec3> partner_force_n_, partner_torque_n_m_;
  // With damping_rates_needed_: the owners' and the partners' dashpot shares, as the forces.
  std::vector<DashpotShare> owner_dashpot_sum_, partner_dashpot_;

  // Particle-wall contacts, grouped by particle.
  std::vector<std::uint32_t> wall_contact_start_, wall_contact_particle_, wall_contact_wall_;
  std::vector<ContactHistory> wall_history_;
  std::vector<std::uint8_t> wall_touching_;
  std::vector<Vec3> wall_force_n_, wall_torque_n_m_;
  std::vector<DashpotShare> wall_dashpot_;
  // Per wall contact, written by the first pass of wall_forces: the wall's closest point (m), its
  // feature, and whether the contact counts this evaluation (touching, and not a repeat of
  // another contact on the same surface).
  std::vector<Vec3> wall_closest_m_;
  std::vector<WallFeature> wall_feature_;
  std::vector<std::uint8_t> wall_counts_;

  // Rigid bodies (clumps) and, per moving particle, the body it belongs to (kNoBody: none).
  RigidBodies bodies_;
  std::vector<std::uint32_t> body_of_particle_;
  std::vector<std::uint32_t> index_of_id_;  // scratch of index_body_members: store index by id
  std::vector<std::uint8_t> body_flags_;    // scratch of remove_moving with bodies

  // Scratch of rebuild_neighbors and spatial_sort, kept between rebuilds so that a step
  // allocates nothing once the arrays have grown to the run's size.
  HistorySnapshot pair_snapshot_, wall_snapshot_;
  CellGrid sort_grid_;
  std::vector<Vec3> sort_scratch_;
};

}  // namespace scree
