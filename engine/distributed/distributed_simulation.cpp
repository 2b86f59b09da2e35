#include "distributed/distributed_simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "distributed/particle_records.hpp"

namespace scree {

namespace {

// position, velocity, spin, force, torque; the predictor's eval velocity and spin, its two rates
constexpr std::size_t kDoublesPerGhost = 23;
constexpr std::uint32_t kGone = 0xffffffffu;  // a removed particle's new index
constexpr std::size_t kBalanceBins = 1024;
// Skins a particle may move between two exchanges. Larger: fewer exchanges (each costs several
// list builds), more ghosts. 2 on the paper's tank: an exchange every ~4 list rebuilds, the
// ghost layer 2.6 r_max + 5 skins.
constexpr double kExchangeSkins = 2.0;
// A moving particle's own work (drift, gather, wall contacts) in listed pairs' worth, as the
// threads' split counts it (Simulation::thread_first_particle).
constexpr std::uint64_t kParticleWork = 2;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Everything of a snapshot but its particles and contacts.
SimulationSnapshot header_of(const SimulationSnapshot& s) {
  SimulationSnapshot h;
  h.time_s = s.time_s;
  h.time_step_s = s.time_step_s;
  h.skin_m = s.skin_m;
  h.steps = s.steps;
  h.rebuilds = s.rebuilds;
  h.particles.next_id = s.particles.next_id;
  h.wall_active = s.wall_active;
  h.wall_vertices_m = s.wall_vertices_m;
  h.wall_velocity_m_s = s.wall_velocity_m_s;
  h.wall_moved_m = s.wall_moved_m;
  return h;
}

std::string write_header(const SimulationSnapshot& s) {
  ArchiveWriter w;
  w.value(s.time_s);
  w.value(s.time_step_s);
  w.value(s.skin_m);
  w.value(s.steps);
  w.value(s.rebuilds);
  w.value(s.particles.next_id);
  w.vector(s.wall_active);
  write_vec3s(w, s.wall_vertices_m);
  write_vec3s(w, s.wall_velocity_m_s);
  w.vector(s.wall_moved_m);
  return w.take();
}

SimulationSnapshot read_header(const std::string& bytes) {
  ArchiveReader in(bytes, "the simulation's header from rank 0");
  SimulationSnapshot s;
  constexpr std::uint64_t kMaxWalls = std::uint64_t{1} << 32;
  s.time_s = in.value<double>();
  s.time_step_s = in.value<double>();
  s.skin_m = in.value<double>();
  s.steps = in.value<std::uint64_t>();
  s.rebuilds = in.value<std::uint64_t>();
  s.particles.next_id = in.value<ParticleId>();
  s.wall_active = in.vector<std::uint8_t>(kMaxWalls);
  s.wall_vertices_m = read_vec3s(in, 4 * kMaxWalls);
  s.wall_velocity_m_s = read_vec3s(in, kMaxWalls);
  s.wall_moved_m = in.vector<double>(kMaxWalls);
  return s;
}

// Local store indices by particle id.
class IndexById {
 public:
  explicit IndexById(const std::vector<ParticleId>& ids) {
    entries_.reserve(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) entries_.push_back({ids[i], static_cast<std::uint32_t>(i)});
    std::sort(entries_.begin(), entries_.end());
  }
  std::uint32_t operator()(ParticleId id) const {
    const auto it = std::lower_bound(entries_.begin(), entries_.end(), std::pair<ParticleId, std::uint32_t>{id, 0});
    return it != entries_.end() && it->first == id ? it->second : std::numeric_limits<std::uint32_t>::max();
  }

 private:
  std::vector<std::pair<ParticleId, std::uint32_t>> entries_;
};

// The wall contacts of particle `id` in a snapshot's (sorted) wall contacts.
std::pair<const ContactState*, std::size_t> wall_contacts_of(const std::vector<ContactState>& sorted, ParticleId id) {
  const auto first = std::lower_bound(sorted.begin(), sorted.end(), id,
                                      [](const ContactState& c, ParticleId v) { return c.key.a < v; });
  auto last = first;
  while (last != sorted.end() && last->key.a == id) ++last;
  return {sorted.data() + (first - sorted.begin()), static_cast<std::size_t>(last - first)};
}

// Received particles in the one-process order (each block by key: moving, then fixed), their
// per-particle bookkeeping, their wall contacts, and the touching pairs once each, on top of a
// snapshot's clock and walls.
struct Assembled {
  SimulationSnapshot snapshot;
  std::vector<std::uint64_t> key;
  std::vector<std::uint8_t> owned;
  std::vector<int> owner_rank;
};

void append_block(const RecordMessage& in, bool fixed, Assembled& out) {
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < in.particles.size(); ++k)
    if ((in.particles[k].fixed != 0) == fixed) order.push_back(k);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return in.particles[a].key < in.particles[b].key; });
  ParticleArrays& p = out.snapshot.particles;
  for (const std::size_t k : order) {
    const ParticleRecord& r = in.particles[k];
    append_to_snapshot(r, out.snapshot);
    if (!fixed) ++p.moving_count;
    out.key.push_back(r.key);
    out.owned.push_back(r.owned);
    out.owner_rank.push_back(r.owner_rank);
    for (std::size_t c = in.wall_first[k]; c < in.wall_first[k] + r.wall_contacts; ++c)
      out.snapshot.wall_contacts.push_back(contact_state(in.wall_contacts[c]));
  }
}

// with_fixed false: the moving block only (the fixed particles stay where they are).
Assembled assemble(const RecordMessage& in, const SimulationSnapshot& header, bool with_fixed) {
  Assembled out;
  out.snapshot = header_of(header);
  append_block(in, false, out);
  if (with_fixed) append_block(in, true, out);
  const ParticleArrays& p = out.snapshot.particles;
  out.snapshot.position_at_build_m.assign(p.position_m.begin(),
                                          p.position_m.begin() + static_cast<std::ptrdiff_t>(p.moving_count));
  std::sort(out.snapshot.wall_contacts.begin(), out.snapshot.wall_contacts.end(),
            [](const ContactState& a, const ContactState& b) { return a.key < b.key; });
  std::vector<ContactState>& pairs = out.snapshot.pair_contacts;
  for (const ContactRecord& c : in.pair_contacts) pairs.push_back(contact_state(c));
  // A pair between two ranks arrives from both; both copies are the same bits.
  std::sort(pairs.begin(), pairs.end(), [](const ContactState& a, const ContactState& b) { return a.key < b.key; });
  pairs.erase(std::unique(pairs.begin(), pairs.end(),
                          [](const ContactState& a, const ContactState& b) { return a.key == b.key; }),
              pairs.end());
  return out;
}

}  // namespace

DistributedSimulation::DistributedSimulation(const Communicator& comm, SimulationSettings settings,
                                             const std::vector<Material>& materials,
                                             const std::vector<std::vector<InteractionParameters>>& interactions,
                                             const SimulationSnapshot& whole, std::vector<Wall> walls)
    : DistributedSimulation(comm, settings, PairTable(materials, interactions, settings.damping_model), whole,
                            std::move(walls)) {}

DistributedSimulation::DistributedSimulation(const Communicator& comm, SimulationSettings settings, PairTable table,
                                             const SimulationSnapshot& whole, std::vector<Wall> walls)
    : comm_(comm),
      settings_(std::move(settings)),
      table_(std::move(table)),
      walls_(std::move(walls)),
      bricks_(comm.size()) {
  if (comm_.rank() == 0) {
    const std::size_t n = whole.particles.id.size(), nm = whole.particles.moving_count;
    std::vector<std::uint64_t> key(n);
    for (std::size_t i = 0; i < n; ++i) key[i] = i < nm ? i : i - nm;
    start(whole, key);
  } else {
    start(SimulationSnapshot{}, {});
  }
}

DistributedSimulation::DistributedSimulation(const Communicator& comm, SimulationSettings settings, PairTable table,
                                             const SimulationSnapshot& part, const std::vector<std::uint64_t>& keys,
                                             std::vector<Wall> walls, FromParts)
    : comm_(comm),
      settings_(std::move(settings)),
      table_(std::move(table)),
      walls_(std::move(walls)),
      bricks_(comm.size()) {
  start(part, keys);
}

void DistributedSimulation::start(const SimulationSnapshot& part, const std::vector<std::uint64_t>& keys) {
  // The snapshots carry the run's time step and skin; the spatial sort's order would depend on
  // the whole store.
  settings_.time_step_s = 0.0;
  settings_.skin_m = 0.0;
  settings_.sort_every_rebuilds = 0;
  if (comm_.any(!part.bodies.empty()))
    throw InvalidInput(FieldErrors{{"/bodies", "rigid bodies (clumps) cannot yet be run over several ranks"}});
  const ParticleArrays& p = part.particles;
  double r_moving = 0.0, r_fixed = 0.0;
  for (std::size_t i = 0; i < p.radius_m.size(); ++i) {
    if (i < p.moving_count)
      r_moving = std::max(r_moving, p.radius_m[i]);
    else
      r_fixed = std::max(r_fixed, p.radius_m[i]);
  }
  r_moving = comm_.max(r_moving);
  r_fixed = comm_.max(r_fixed);
  const double next_id = comm_.max(static_cast<double>(p.next_id));
  // The clock, time step, skin and walls are rank 0's; the ghost width covers the largest grains.
  std::string header;
  if (comm_.rank() == 0) header = write_header(part);
  SimulationSnapshot base = read_header(comm_.broadcast(header));
  base.particles.next_id = static_cast<ParticleId>(next_id);
  // Exchanges when a particle has moved D = kExchangeSkins skins; in between, each rank's own
  // simulation rebuilds its lists as one process would (at half a skin). A particle that is on
  // no rank near p at an exchange is farther than r_p + r_q + skin + 2 D from every particle p
  // the rank owns, so before the next exchange (both moved less than D) it is not even within
  // list reach of one: the ghost width r_max + max(r_max, r_max fixed) + skin + 2 D.
  exchange_distance_m_ = kExchangeSkins * base.skin_m;
  ghost_width_m_ = r_moving + std::max(r_moving, r_fixed) + base.skin_m + 2.0 * exchange_distance_m_;
  SimulationSnapshot mine = base;
  mine.particles = p;
  mine.particles.next_id = base.particles.next_id;
  mine.pair_contacts = part.pair_contacts;
  mine.wall_contacts = part.wall_contacts;
  const std::size_t n = p.id.size();
  redistribute(mine, keys, std::vector<std::uint8_t>(n, 1), std::vector<int>(n, comm_.rank()), true);
}

void DistributedSimulation::rebalance(const SimulationSnapshot& local, const std::vector<std::uint8_t>& owned) {
  // Cuts at equal shares of the work of the moving particles (work_: their listed pairs and a
  // share per particle; fixed particles only take part in pairs), or of the fixed ones while
  // nothing moves.
  const ParticleArrays& p = local.particles;
  const std::size_t nm = p.moving_count;
  std::uint64_t owned_moving = 0;
  for (std::size_t i = 0; i < nm; ++i) owned_moving += owned[i];
  const bool by_fixed = comm_.sum(owned_moving) == 0;
  const std::size_t first = by_fixed ? nm : 0, end = by_fixed ? p.id.size() : nm;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = first; i < end; ++i) {
    if (!owned[i]) continue;
    lo = std::min(lo, p.position_m[i].x());
    hi = std::max(hi, p.position_m[i].x());
  }
  lo = comm_.min(lo);
  hi = comm_.max(hi);
  if (!(hi >= lo)) return;  // no particle at all
  const double width = std::max((hi - lo) / static_cast<double>(kBalanceBins), 1e-9);
  std::vector<std::uint64_t> weight(kBalanceBins, 0);
  for (std::size_t i = first; i < end; ++i) {
    if (!owned[i]) continue;
    const double b = std::floor((p.position_m[i].x() - lo) / width);
    weight[static_cast<std::size_t>(std::clamp(b, 0.0, static_cast<double>(kBalanceBins - 1)))] +=
        by_fixed ? 1 : work_of(i);
  }
  comm_.sum_in_place(weight);
  bricks_.balance(weight, lo, width);
}

bool DistributedSimulation::rebalance_if_uneven(const SimulationSnapshot& local,
                                                const std::vector<std::uint8_t>& owned) {
  std::uint64_t mine = 0;
  for (std::size_t i = 0; i < local.particles.moving_count; ++i)
    if (owned[i]) mine += work_of(i);
  const double most = comm_.max(static_cast<double>(mine));
  const double mean = static_cast<double>(comm_.sum(mine)) / comm_.size();
  // Within 5 % of the mean the cuts stay, and so do the fixed particles.
  if (most <= 1.05 * mean) return false;
  rebalance(local, owned);
  return true;
}

void DistributedSimulation::redistribute(const SimulationSnapshot& local, const std::vector<std::uint64_t>& key,
                                         const std::vector<std::uint8_t>& owned, const std::vector<int>& owner_rank,
                                         bool initial) {
  const auto start = std::chrono::steady_clock::now();
  if (initial) rebalance(local, owned);
  // With the cuts unchanged every rank keeps the fixed particles it holds: only moving ones go.
  const bool moving_only = !initial && !rebalance_if_uneven(local, owned);
  const ParticleArrays& p = local.particles;
  const std::size_t n = p.id.size(), nm = p.moving_count;
  const auto ranks = static_cast<std::size_t>(comm_.size());
  std::vector<RecordWriter> out(ranks);
  for (std::size_t i = 0; i < (moving_only ? nm : n); ++i) {
    if (!owned[i]) continue;
    const double x = p.position_m[i].x();
    const auto [first, last] = bricks_.holders(x, ghost_width_m_);
    ParticleRecord record = particle_record(local, i, key[i]);
    record.owner_rank = bricks_.owner(x);
    const auto [walls, wall_count] = wall_contacts_of(local.wall_contacts, p.id[i]);
    for (int r = first; r <= last; ++r) {
      record.owned = r == record.owner_rank;
      out[static_cast<std::size_t>(r)].particle(record, walls, wall_count);
    }
  }
  // A touching pair's history goes with it wherever both its particles go; a rank sends the
  // pairs of the particles it owns (ghost-ghost pairs may have started before both were here).
  const IndexById index_of(p.id);
  for (const ContactState& c : local.pair_contacts) {
    const std::uint32_t a = index_of(c.key.a), b = index_of(c.key.b);
    if (!owned[a] && !owned[b]) continue;
    const auto ha = bricks_.holders(p.position_m[a].x(), ghost_width_m_);
    const auto hb = bricks_.holders(p.position_m[b].x(), ghost_width_m_);
    const ContactRecord record = contact_record(c);
    for (int r = std::max(ha.first, hb.first); r <= std::min(ha.second, hb.second); ++r)
      out[static_cast<std::size_t>(r)].pair(record);
  }
  std::vector<std::string> messages(ranks);
  for (std::size_t r = 0; r < ranks; ++r) {
    messages[r] = out[r].take();
    if (static_cast<int>(r) != comm_.rank()) stats_.exchange_bytes += messages[r].size();
  }
  received_.clear();
  for (const std::string& m : comm_.all_to_all(messages)) read_records(m, received_);
  Assembled a = assemble(received_, local, !moving_only);
  if (moving_only) {
    // The fixed block's bookkeeping follows the new moving block.
    for (std::size_t i = nm; i < n; ++i) {
      a.key.push_back(key[i]);
      a.owned.push_back(owned[i]);
      a.owner_rank.push_back(owner_rank[i]);
    }
    local_->replace_moving_particles(a.snapshot);
  } else {
    ++stats_.rebalances;
    local_.reset();
    local_.emplace(settings_, table_, std::move(a.snapshot), walls_);
  }
  key_ = std::move(a.key);
  owned_ = std::move(a.owned);
  owner_rank_ = std::move(a.owner_rank);
  const auto x = local_->particles().position_m();
  position_at_exchange_m_.assign(x.begin(),
                                 x.begin() + static_cast<std::ptrdiff_t>(local_->particles().moving_count()));
  plan_ghost_updates();
  ++stats_.exchanges;
  stats_.exchange_seconds += seconds_since(start);
}

void DistributedSimulation::plan_ghost_updates() {
  const auto ranks = static_cast<std::size_t>(comm_.size());
  const std::size_t nm = local_->particles().moving_count();
  const auto x = local_->particles().position_m();
  std::vector<std::vector<std::uint32_t>> to(ranks), from(ranks);
  for (std::size_t i = 0; i < nm; ++i) {
    if (!owned_[i]) {
      from[static_cast<std::size_t>(owner_rank_[i])].push_back(static_cast<std::uint32_t>(i));
      continue;
    }
    const auto [first, last] = bricks_.holders(x[i].x(), ghost_width_m_);
    for (int r = first; r <= last; ++r)
      if (r != comm_.rank()) to[static_cast<std::size_t>(r)].push_back(static_cast<std::uint32_t>(i));
  }
  auto flatten = [&](const std::vector<std::vector<std::uint32_t>>& lists, std::vector<std::uint32_t>& index,
                     std::vector<int>& counts, std::vector<int>& offsets, std::vector<double>& buffer) {
    index.clear();
    counts.assign(ranks, 0);
    offsets.assign(ranks, 0);
    for (std::size_t r = 0; r < ranks; ++r) {
      offsets[r] = static_cast<int>(index.size() * kDoublesPerGhost);
      counts[r] = static_cast<int>(lists[r].size() * kDoublesPerGhost);
      index.insert(index.end(), lists[r].begin(), lists[r].end());
    }
    buffer.resize(index.size() * kDoublesPerGhost);
  };
  flatten(to, send_index_, send_counts_, send_offsets_, send_buffer_);
  flatten(from, receive_index_, receive_counts_, receive_offsets_, receive_buffer_);
}

void DistributedSimulation::update_ghosts() {
  const auto start = std::chrono::steady_clock::now();
  const ParticleStore& p = local_->particles();
  const auto x = p.position_m();
  const auto v = p.velocity_m_s();
  const auto w = p.angular_velocity_rad_s();
  const auto f = p.force_n();
  const auto t = p.torque_n_m();
  double* out = send_buffer_.data();
  for (const std::uint32_t i : send_index_) {
    const Simulation::PredictorState predictor = local_->predictor_state(i);
    for (const Vec3* field :
         {&x[i], &v[i], &w[i], &f[i], &t[i], &predictor.eval_velocity_m_s, &predictor.eval_angular_velocity_rad_s}) {
      *out++ = field->x();
      *out++ = field->y();
      *out++ = field->z();
    }
    *out++ = predictor.damping_rate_per_s;
    *out++ = predictor.spin_damping_rate_per_s;
  }
  comm_.neighbour_exchange(send_buffer_, send_counts_, send_offsets_, receive_buffer_, receive_counts_,
                           receive_offsets_);
  const double* in = receive_buffer_.data();
  for (const std::uint32_t i : receive_index_) {
    const Vec3 xi(in[0], in[1], in[2]), vi(in[3], in[4], in[5]), wi(in[6], in[7], in[8]), fi(in[9], in[10], in[11]),
        ti(in[12], in[13], in[14]);
    local_->overwrite_moving_state(i, xi, vi, wi, fi, ti);
    Simulation::PredictorState predictor;
    predictor.eval_velocity_m_s = Vec3(in[15], in[16], in[17]);
    predictor.eval_angular_velocity_rad_s = Vec3(in[18], in[19], in[20]);
    predictor.damping_rate_per_s = in[21];
    predictor.spin_damping_rate_per_s = in[22];
    local_->overwrite_predictor_state(i, predictor);
    in += kDoublesPerGhost;
  }
  stats_.ghost_update_bytes += send_buffer_.size() * sizeof(double);
  stats_.ghost_update_seconds += seconds_since(start);
}

void DistributedSimulation::exchange() {
  const SimulationSnapshot s = local_->snapshot();
  // Each moving particle's work since the last exchange: its listed pairs (as owner and partner)
  // and a share of its own (its drift, gather and wall contacts).
  const PairList& pairs = local_->pair_list();
  const std::size_t nm = local_->particles().moving_count();
  work_.assign(nm, kParticleWork);
  for (std::size_t i = 0; i < nm && i + 1 < pairs.owner_start.size(); ++i)
    work_[i] += pairs.owner_start[i + 1] - pairs.owner_start[i] + pairs.partner_start[i + 1] - pairs.partner_start[i];
  // Measured work: this rank's stepping time since the last exchange shared among its particles
  // by their pair counts, in nanoseconds (the cuts move by measured time, as LAMMPS's `balance
  // shift` with time weights; where the cuts lie changes no result, only the balance).
  const double seconds = stats_.step_seconds - step_seconds_at_exchange_;
  step_seconds_at_exchange_ = stats_.step_seconds;
  std::uint64_t owned_work = 0;
  for (std::size_t i = 0; i < nm; ++i)
    if (owned_[i]) owned_work += work_[i];
  const double ns_per_work = owned_work ? 1e9 * seconds / static_cast<double>(owned_work) : 0.0;
  for (std::size_t i = 0; i < nm; ++i)
    work_[i] = std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(std::llround(ns_per_work * static_cast<double>(work_[i]))));
  const std::vector<std::uint64_t> key = key_;
  const std::vector<std::uint8_t> owned = owned_;
  const std::vector<int> owner_rank = owner_rank_;
  redistribute(s, key, owned, owner_rank, false);
}

void DistributedSimulation::step() {
  const auto start = std::chrono::steady_clock::now();
  local_->step();
  stats_.step_seconds += seconds_since(start);
  update_ghosts();
  ++stats_.steps;
  const auto x = local_->particles().position_m();
  double farthest2 = 0.0;
  for (std::size_t i = 0; i < position_at_exchange_m_.size(); ++i)
    farthest2 = std::max(farthest2, (x[i] - position_at_exchange_m_[i]).squaredNorm());
  if (comm_.max(farthest2) > exchange_distance_m_ * exchange_distance_m_) exchange();
}

void DistributedSimulation::run_steps(std::size_t steps) {
  for (std::size_t s = 0; s < steps; ++s) step();
}

std::size_t DistributedSimulation::owned_moving() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < local_->particles().moving_count(); ++i) n += owned_[i];
  return n;
}

std::size_t DistributedSimulation::ghost_moving() const { return local_->particles().moving_count() - owned_moving(); }

void DistributedSimulation::advance_until(double until_s) {
  while (time_s() < until_s - 1e-12) step();
}

void DistributedSimulation::remove_wall(std::size_t wall) { local_->remove_wall(wall); }

void DistributedSimulation::set_wall_velocity(std::size_t wall, const Vec3& velocity_m_s) {
  local_->set_wall_velocity(wall, velocity_m_s);
}

void DistributedSimulation::set_integrator(Integrator integrator) {
  settings_.integrator = integrator;
  local_->set_integrator(integrator);
}

void DistributedSimulation::zero_velocities() {
  // Each rank recomputes the forces of its particles; the ghosts' are then their owners'.
  local_->zero_velocities();
  update_ghosts();
}

void DistributedSimulation::remove_moving_keys(const std::vector<std::uint64_t>& keys) {
  const std::size_t nm = local_->particles().moving_count();
  std::vector<std::uint8_t> flags(nm, 0);
  for (std::size_t i = 0; i < nm; ++i) flags[i] = std::binary_search(keys.begin(), keys.end(), key_[i]);
  // One process recomputes every force after a removal: so does every rank, also one that
  // removed none of them.
  if (local_->remove_moving(flags) == 0) local_->refresh_forces();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < key_.size(); ++i) {
    if (i < nm && flags[i]) continue;
    key_[kept] = key_[i];
    owned_[kept] = owned_[i];
    owner_rank_[kept] = owner_rank_[i];
    if (i < nm) position_at_exchange_m_[kept] = position_at_exchange_m_[i];
    ++kept;
  }
  key_.resize(kept);
  owned_.resize(kept);
  owner_rank_.resize(kept);
  position_at_exchange_m_.resize(local_->particles().moving_count());
  // The ghost updates keep their lists, less the particles that went (every rank removed the
  // same ones): chosen again from today's positions, sender and receiver could disagree.
  std::vector<std::uint32_t> new_index(nm, kGone);
  for (std::uint32_t i = 0, k = 0; i < nm; ++i)
    if (!flags[i]) new_index[i] = k++;
  remap_ghost_lists(new_index);
  update_ghosts();
}

void DistributedSimulation::remap_ghost_lists(const std::vector<std::uint32_t>& new_index) {
  auto remap = [&](std::vector<std::uint32_t>& index, std::vector<int>& counts, std::vector<int>& offsets,
                   std::vector<double>& buffer) {
    std::size_t kept = 0, at = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) {
      const std::size_t n = static_cast<std::size_t>(counts[r]) / kDoublesPerGhost;
      offsets[r] = static_cast<int>(kept * kDoublesPerGhost);
      std::size_t kept_here = 0;
      for (std::size_t k = 0; k < n; ++k, ++at) {
        const std::uint32_t i = new_index[index[at]];
        if (i == kGone) continue;
        index[kept++] = i;
        ++kept_here;
      }
      counts[r] = static_cast<int>(kept_here * kDoublesPerGhost);
    }
    index.resize(kept);
    buffer.resize(kept * kDoublesPerGhost);
  };
  remap(send_index_, send_counts_, send_offsets_, send_buffer_);
  remap(receive_index_, receive_counts_, receive_offsets_, receive_buffer_);
}

SimulationSnapshot DistributedSimulation::gather(std::vector<std::uint64_t>* moving_keys, bool with_fixed) const {
  const SimulationSnapshot local = local_->snapshot();
  const ParticleArrays& p = local.particles;
  RecordWriter out;
  for (std::size_t i = 0; i < (with_fixed ? p.id.size() : p.moving_count); ++i) {
    if (!owned_[i]) continue;
    ParticleRecord record = particle_record(local, i, key_[i]);
    record.owned = 1;
    record.owner_rank = comm_.rank();
    const auto [walls, wall_count] = wall_contacts_of(local.wall_contacts, p.id[i]);
    out.particle(record, walls, wall_count);
  }
  const IndexById index_of(p.id);
  for (const ContactState& c : local.pair_contacts)
    if (owned_[index_of(c.key.a)] || owned_[index_of(c.key.b)]) out.pair(contact_record(c));
  const std::vector<std::string> messages = comm_.gather(out.take());
  if (comm_.rank() != 0) return {};
  RecordMessage in;
  for (const std::string& m : messages) read_records(m, in);
  Assembled a = assemble(in, local, with_fixed);
  if (moving_keys)
    moving_keys->assign(a.key.begin(), a.key.begin() + static_cast<std::ptrdiff_t>(a.snapshot.particles.moving_count));
  return std::move(a.snapshot);
}

}  // namespace scree
