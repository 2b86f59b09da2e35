// A simulation continued from its snapshot takes bitwise the steps it would have taken: the
// foundation of checkpoints and of cached settled tanks.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <tuple>

#include "core/rng.hpp"
#include "engine/test_scene.hpp"
#include "simulation/simulation_snapshot.hpp"

namespace scree {
namespace {

std::vector<Wall> open_box(double length_m) {
  const Vec3 o = Vec3::Zero(), ex(length_m, 0, 0), ey(0, length_m, 0), ez(0, 0, length_m);
  // floor and four sides; side 1 is a gate removed at 0.17 s
  std::vector<Wall> walls = {Wall::rectangle(o, ex, ey, 0), Wall::rectangle(o, ey, ez, 0),
                             Wall::rectangle(ex, ey, ez, 0), Wall::rectangle(o, ex, ez, 0),
                             Wall::rectangle(ey, ex, ez, 0)};
  walls[1].removal_time_s = 0.17;
  return walls;
}

// Grains poured onto a bed of fixed spheres in a box: sliding, rolling (epsd2) and wall contacts
// with history, a gate that opens mid-run, neighbour rebuilds and spatial sorts.
SimulationSettings settings(Integrator integrator = Integrator::synchronized_verlet) {
  SimulationSettings s;
  s.integrator = integrator;
  s.rolling_model = RollingModel::epsd2;
  s.parallel_min_items = 1;  // the parallel loops too, when the test runs with two threads
  return s;
}
std::vector<std::vector<InteractionParameters>> interactions() {
  return test::uniform_interactions(1, {0.5, 0.2, 0.3});
}

Simulation make_pile(Integrator integrator = Integrator::synchronized_verlet) {
  Rng rng(5);
  ParticleStore store;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k)
        store.add(test::sphere(Vec3(0.01 + 0.013 * i, 0.01 + 0.013 * j, 0.012 + 0.012 * k), rng.uniform(0.004, 0.0055),
                               2650, Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), 0.0)));
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      ParticleInit base = test::sphere(Vec3(0.0025 + 0.005 * i, 0.0025 + 0.005 * j, 0.0025), 0.0025, 2650);
      base.fixed = true;
      store.add(base);
    }
  return Simulation(settings(integrator), {Material{"rock", 5e7, 0.25}}, interactions(), std::move(store),
                    open_box(0.1));
}

void expect_same_state(const Simulation& a, const Simulation& b) {
  const ParticleArrays x = a.particles().arrays(), y = b.particles().arrays();
  ASSERT_EQ(x.id, y.id);
  ASSERT_EQ(x.position_m.size(), y.position_m.size());
  EXPECT_EQ(0, std::memcmp(x.position_m.data(), y.position_m.data(), x.position_m.size() * sizeof(Vec3)));
  EXPECT_EQ(0, std::memcmp(x.velocity_m_s.data(), y.velocity_m_s.data(), x.velocity_m_s.size() * sizeof(Vec3)));
  EXPECT_EQ(0, std::memcmp(x.angular_velocity_rad_s.data(), y.angular_velocity_rad_s.data(),
                           x.angular_velocity_rad_s.size() * sizeof(Vec3)));
  EXPECT_EQ(0, std::memcmp(x.force_n.data(), y.force_n.data(), x.force_n.size() * sizeof(Vec3)));
  EXPECT_EQ(a.steps_taken(), b.steps_taken());
  EXPECT_EQ(a.neighbor_rebuilds(), b.neighbor_rebuilds());
  EXPECT_EQ(a.time_s(), b.time_s());
}

// Threads, and the integrator: the implicit-damping predictor starts from the snapshot's v* and
// dashpot rates.
class SnapshotThreads : public ::testing::TestWithParam<std::tuple<int, Integrator>> {};

TEST_P(SnapshotThreads, ContinuedRunIsBitwiseTheUninterruptedOne) {
  const auto [threads, integrator] = GetParam();
  omp_set_num_threads(threads);
  Simulation original = make_pile(integrator);
  original.run_until(0.15);                              // the pile has landed: many touching contacts with history
  original.set_wall_velocity(2, Vec3(-0.05, 0.0, 0.0));  // a side wall pushes in
  ArchiveWriter out;
  write_snapshot(out, original.snapshot());
  const std::string bytes = out.take();
  original.run_until(0.2);  // across the gate's removal

  ArchiveReader in(bytes, "snapshot");
  SimulationSnapshot snap = read_snapshot(in);
  EXPECT_TRUE(in.at_end());
  EXPECT_GT(snap.pair_contacts.size(), 50u);
  EXPECT_GT(snap.wall_contacts.size(), 0u);
  Simulation resumed(settings(integrator), {Material{"rock", 5e7, 0.25}}, interactions(), std::move(snap),
                     open_box(0.1));
  EXPECT_EQ(resumed.wall_velocity_m_s(2), Vec3(-0.05, 0.0, 0.0));
  resumed.run_until(0.2);
  EXPECT_EQ(original.walls()[2].vertex(0), resumed.walls()[2].vertex(0));
  EXPECT_FALSE(resumed.wall_active(1));
  expect_same_state(original, resumed);
}

INSTANTIATE_TEST_SUITE_P(Threads, SnapshotThreads,
                         ::testing::Combine(::testing::Values(1, 2),
                                            ::testing::Values(Integrator::synchronized_verlet,
                                                              Integrator::synchronized_implicit_damping)));

TEST(Snapshot, TruncatedArchiveIsAClearError) {
  Simulation sim = make_pile();
  ArchiveWriter out;
  write_snapshot(out, sim.snapshot());
  const std::string bytes = out.take();
  ArchiveReader in(std::string_view(bytes).substr(0, bytes.size() / 2), "snap.bin");
  try {
    (void)read_snapshot(in);
    FAIL() << "a truncated snapshot was read";
  } catch (const ArchiveError& e) {
    EXPECT_NE(std::string(e.what()).find("snap.bin: truncated"), std::string::npos) << e.what();
  }
}

TEST(Snapshot, ForeignWallsAreRefused) {
  Simulation sim = make_pile();
  std::vector<Wall> fewer = open_box(0.1);
  fewer.pop_back();
  EXPECT_THROW(Simulation(settings(), {Material{"rock", 5e7, 0.25}}, interactions(), sim.snapshot(), fewer),
               InvalidInput);
}

}  // namespace
}  // namespace scree
