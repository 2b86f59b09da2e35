// The time step allocates nothing once a run's arrays have grown (issue 7: "no allocation in the
// step"): neighbour rebuilds, spatial sorts and contact bookkeeping reuse their buffers.
//
// This file is its own test program: it replaces the global operator new with one that counts
// calls, which would be wrong to impose on the other tests. The counter is the one global here;
// operator new is global by definition, so its hook has to be too.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "bodies/clump_placement.hpp"
#include "core/rng.hpp"
#include "engine/test_scene.hpp"

namespace {
std::atomic<long> operator_new_calls{0};

void* counted_allocation(std::size_t bytes) {
  operator_new_calls.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(bytes == 0 ? 1 : bytes)) return p;
  throw std::bad_alloc();
}
}  // namespace

// Every replaceable form that the step could reach: the nothrow forms too (std::stable_sort's
// temporary buffer takes one), so that no allocation escapes the count and every block is freed
// by the allocator that made it (ASan's alloc-dealloc-mismatch otherwise: the nothrow new was the
// runtime's, its delete this file's free).
void* operator new(std::size_t bytes) { return counted_allocation(bytes); }
void* operator new[](std::size_t bytes) { return counted_allocation(bytes); }
void* operator new(std::size_t bytes, const std::nothrow_t&) noexcept {
  operator_new_calls.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(bytes == 0 ? 1 : bytes);
}
void* operator new[](std::size_t bytes, const std::nothrow_t& tag) noexcept { return operator new(bytes, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace scree {
namespace {

std::vector<Wall> closed_box(double length_m) {
  const Vec3 o = Vec3::Zero(), ex(length_m, 0, 0), ey(0, length_m, 0), ez(0, 0, length_m);
  return {Wall::rectangle(o, ex, ey, 0),  Wall::rectangle(ez, ex, ey, 0), Wall::rectangle(o, ey, ez, 0),
          Wall::rectangle(ex, ey, ez, 0), Wall::rectangle(o, ex, ez, 0),  Wall::rectangle(ey, ex, ez, 0)};
}

// A granular gas in a closed 0.1 m box over a bed of fixed spheres: 512 moving grains of 3-4.5 mm
// at up to 1 m/s, no gravity, elastic (restitution 1): the grains keep moving, the lists are
// rebuilt often, and the number of listed pairs stays about the same (≈ 220) once it has mixed.
// With clumps: every other grain a two-sphere clump of 6 mm sieve size (members 3 mm) spinning.
Simulation make_gas(int threads, bool clumps = false) {
  omp_set_num_threads(threads);
  Rng rng(11);
  ParticleStore store;
  const ClumpShape pair = scaled_to_sieve_diameter(clump_library_shape("elongated", ""), 0.006);
  const ClumpMassProperties pair_props = clump_mass_properties(pair);
  std::vector<ClumpPlacement> placements;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k) {
        const Vec3 at(0.008 + 0.012 * i, 0.008 + 0.012 * j, 0.016 + 0.0105 * k);
        const Vec3 v(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        if (clumps && (i + j + k) % 2 == 0) {
          ClumpPose pose;
          pose.center_of_mass_m = at;
          pose.orientation =
              Quaternion(Eigen::AngleAxisd(rng.uniform(0, 3), Vec3(1, rng.uniform(-1, 1), 0.5).normalized()));
          pose.velocity_m_s = v;
          pose.angular_velocity_rad_s = Vec3(rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-50, 50));
          placements.push_back(place_clump(pair, pair_props, 2650, pose));
        } else {
          store.add(test::sphere(at, rng.uniform(0.003, 0.0045), 2650, v));
        }
      }
  std::vector<RigidBodyInit> bodies = add_clumps(store, placements);
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      ParticleInit base = test::sphere(Vec3(0.0025 + 0.005 * i, 0.0025 + 0.005 * j, 0.0025), 0.0025, 2650);
      base.fixed = true;
      store.add(base);
    }
  SimulationSettings s;
  s.gravity_m_s2 = Vec3::Zero();
  s.rolling_model = RollingModel::epsd2;
  s.parallel_min_items = 1;  // the parallel loops too, when the test runs with two threads
  Simulation sim(s, {Material{"rock", 1e8, 0.25}}, test::uniform_interactions(1, {0.3, 0.1, 1.0}), std::move(store),
                 closed_box(0.1));
  if (!bodies.empty()) sim.attach_rigid_bodies(std::move(bodies));
  return sim;
}

void expect_no_allocation_after_warm_up(int threads, bool clumps = false) {
  Simulation sim = make_gas(threads, clumps);
  sim.run_steps(5000);  // the arrays grow to the run's size
  const std::uint64_t rebuilds_before = sim.neighbor_rebuilds();
  const long news_before = operator_new_calls.load();
  sim.run_steps(10000);
  const long news = operator_new_calls.load() - news_before;
  const std::uint64_t rebuilds = sim.neighbor_rebuilds() - rebuilds_before;
  EXPECT_GE(rebuilds, 2u * static_cast<std::uint64_t>(sim.settings().sort_every_rebuilds))
      << "the window must hold rebuilds and spatial sorts";
  EXPECT_EQ(news, 0) << news << " allocations in 10000 steps with " << rebuilds << " rebuilds, " << threads
                     << " thread(s)";
  EXPECT_GT(sim.diagnostics().kinetic_energy_total_j(), 0.0);
}

TEST(NoAllocation, StepsWithRebuildsAndSortsAllocateNothingOnOneThread) { expect_no_allocation_after_warm_up(1); }

TEST(NoAllocation, StepsWithRebuildsAndSortsAllocateNothingOnTwoThreads) { expect_no_allocation_after_warm_up(2); }

TEST(NoAllocation, StepsOfClumpsAllocateNothingOnOneThread) { expect_no_allocation_after_warm_up(1, true); }

TEST(NoAllocation, StepsOfClumpsAllocateNothingOnTwoThreads) { expect_no_allocation_after_warm_up(2, true); }

}  // namespace
}  // namespace scree
