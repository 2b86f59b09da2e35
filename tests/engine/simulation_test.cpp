// Whole-simulation properties: energy conservation, history across rebuilds, bitwise
// determinism across thread counts, and clear errors for bad parameters.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "core/rng.hpp"
#include "engine/test_scene.hpp"

namespace scree {
namespace {

std::vector<Wall> closed_box(double L) {
  std::vector<Wall> w;
  const Vec3 o = Vec3::Zero(), ex(L, 0, 0), ey(0, L, 0), ez(0, 0, L);
  w.push_back(Wall::rectangle(o, ex, ey, 0));
  w.push_back(Wall::rectangle(ez, ex, ey, 0));
  w.push_back(Wall::rectangle(o, ey, ez, 0));
  w.push_back(Wall::rectangle(ex, ey, ez, 0));
  w.push_back(Wall::rectangle(o, ex, ez, 0));
  w.push_back(Wall::rectangle(ey, ex, ez, 0));
  return w;
}

TEST(Energy, ElasticFrictionlessParticlesInClosedBoxConserveEnergy) {
  Rng rng(11);
  ParticleStore store;
  const double L = 0.1;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 2; ++k)
        store.add(test::sphere(Vec3(0.01 + 0.02 * i, 0.01 + 0.02 * j, 0.02 + 0.04 * k), rng.uniform(0.004, 0.008), 2650,
                               Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))));
  SimulationSettings s;
  s.gravity_m_s2 = Vec3::Zero();
  s.rayleigh_fraction = 0.05;
  Simulation sim(s, {Material{"rock", 1e8, 0.25}}, test::uniform_interactions(1, {0.0, 0.0, 1.0}), std::move(store),
                 closed_box(L));
  auto total = [&] { return sim.diagnostics().kinetic_energy_total_j() + sim.contact_elastic_energy_j(); };
  const double e0 = total();
  std::size_t collisions_seen = 0;
  for (int block = 0; block < 100; ++block) {
    sim.run_steps(1000);
    const auto d = sim.diagnostics();
    collisions_seen += d.contacts_moving_moving + d.contacts_moving_wall;
  }
  EXPECT_EQ(sim.steps_taken(), 100000u);
  EXPECT_GT(collisions_seen, 0u);
  EXPECT_LT(std::abs(total() - e0) / e0, 1e-4);
}

// A small sphere resting on an incline with static friction, so the tangential spring holds it.
// With a tiny skin the list is rebuilt (and sorted) every step; the history must survive, so the
// trajectory equals the one with no rebuild at all.
TEST(History, SurvivesNeighbourListRebuilds) {
  auto run = [](double skin_m, int sort_every) {
    ParticleStore store;
    store.add(test::sphere(Vec3(0, 0, 0.0099), 0.01, 2650, Vec3(0.05, 0, 0)));
    ParticleInit fixed = test::sphere(Vec3(0.02, 0.0, -0.0095), 0.01, 2650);
    fixed.fixed = true;
    store.add(fixed);
    store.add(test::sphere(Vec3(0.3, 0, 0.0099), 0.005, 2650, Vec3(-0.05, 0, 0)));
    SimulationSettings s;
    s.gravity_m_s2 = Vec3(2.0, 0.0, -9.81);  // tan(theta) = 0.2 < mu: sticks
    s.skin_m = skin_m;
    s.sort_every_rebuilds = sort_every;
    s.rolling_model = RollingModel::epsd2;
    Simulation sim(s, {Material{"rock", 1e9, 0.25}}, test::uniform_interactions(1, {0.5, 0.3, 0.5}), std::move(store),
                   {test::floor_wall()});
    sim.run_steps(20000);
    return std::make_pair(sim.particles().position_m()[0], sim.neighbor_rebuilds());
  };
  const auto [x_few, rebuilds_few] = run(0.05, 0);
  const auto [x_many, rebuilds_many] = run(1e-9, 1);
  EXPECT_LT(rebuilds_few, 5u);
  EXPECT_GT(rebuilds_many, 10000u);
  EXPECT_LT((x_few - x_many).norm(), 1e-12);
}

TEST(History, ContactOpeningClearsHistory) {
  ParticleStore store;
  store.add(test::sphere(Vec3(0, 0, 0.0099), 0.01, 2650, Vec3(1.0, 0, -0.5)));
  SimulationSettings s;
  s.gravity_m_s2 = Vec3::Zero();
  Simulation sim(s, {Material{"rock", 1e9, 0.25}}, test::uniform_interactions(1, {0.5, 0.0, 0.5}), std::move(store),
                 {test::floor_wall()});
  bool touched = false;
  for (int k = 0; k < 100000; ++k) {
    sim.step();
    if (sim.diagnostics().contacts_moving_wall)
      touched = true;
    else if (touched)
      break;
  }
  ASSERT_TRUE(touched);
  // The particle bounced off: a new contact would start from zero spring (checked via energy).
  EXPECT_EQ(sim.contact_elastic_energy_j(), 0.0);
}

Simulation make_pile(int threads, std::size_t parallel_min_items = 1, double skin_m = 0.0, int sort_every_rebuilds = 16,
                     Integrator integrator = Integrator::synchronized_verlet) {
  omp_set_num_threads(threads);
  Rng rng(5);
  ParticleStore store;
  // A jittered lattice (no initial overlaps) of polydisperse grains that collapses in a box.
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k)
        store.add(
            test::sphere(Vec3(0.008 + 0.012 * i + rng.uniform(-0.001, 0.001), 0.008 + 0.012 * j, 0.006 + 0.012 * k),
                         rng.uniform(0.003, 0.0055), 2650, Vec3(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 0)));
  SimulationSettings s;
  s.rolling_model = RollingModel::epsd2;
  s.parallel_min_items = parallel_min_items;  // 1: exercise the parallel loops even for this small pile
  s.skin_m = skin_m;
  s.sort_every_rebuilds = sort_every_rebuilds;
  s.integrator = integrator;
  return Simulation(s, {Material{"rock", 1e8, 0.25}}, test::uniform_interactions(1, {0.5, 0.2, 0.3}), std::move(store),
                    closed_box(0.1));
}

TEST(Determinism, OneAndTwoThreadsGiveBitwiseIdenticalState) {
  Simulation one = make_pile(1);
  one.run_steps(12000);
  Simulation two = make_pile(2);
  two.run_steps(12000);
  omp_set_num_threads(2);
  ASSERT_EQ(one.particles().size(), two.particles().size());
  const auto x1 = one.particles().position_m(), x2 = two.particles().position_m();
  const auto w1 = one.particles().angular_velocity_rad_s(), w2 = two.particles().angular_velocity_rad_s();
  for (std::size_t i = 0; i < x1.size(); ++i) {
    ASSERT_EQ(one.particles().id()[i], two.particles().id()[i]);
    for (int d = 0; d < 3; ++d) {
      ASSERT_EQ(x1[i][d], x2[i][d]) << "particle " << i;
      ASSERT_EQ(w1[i][d], w2[i][d]) << "particle " << i;
    }
  }
  EXPECT_EQ(one.diagnostics().kinetic_energy_total_j(), two.diagnostics().kinetic_energy_total_j());
  EXPECT_GT(one.diagnostics().contacts_moving_moving, 200u);
}

// The implicit-damping predictor reads each particle's own dashpot rates, summed by the gather in
// a fixed order, and its last v*: no bit may depend on the threads either (with spatial sorts).
TEST(Determinism, TheImplicitDampingPredictorGivesTheSameBitsOnOneAndTwoThreads) {
  Simulation one = make_pile(1, 1, 0.0, 4, Integrator::synchronized_implicit_damping);
  one.run_steps(12000);
  Simulation two = make_pile(2, 1, 0.0, 4, Integrator::synchronized_implicit_damping);
  two.run_steps(12000);
  Simulation synchronised = make_pile(1, 1, 0.0, 4);
  synchronised.run_steps(12000);
  omp_set_num_threads(2);
  ASSERT_EQ(one.particles().size(), two.particles().size());
  const auto x1 = one.particles().position_m(), x2 = two.particles().position_m();
  for (std::size_t i = 0; i < x1.size(); ++i)
    for (int d = 0; d < 3; ++d) ASSERT_EQ(x1[i][d], x2[i][d]) << "particle " << i;
  EXPECT_EQ(one.diagnostics().kinetic_energy_total_j(), two.diagnostics().kinetic_energy_total_j());
  EXPECT_GT(one.diagnostics().contacts_moving_moving, 200u);
  EXPECT_GT(one.neighbor_rebuilds(), 8u);  // spatial sorts happened
  // It is another scheme: the same pile does not end in the same bits as the synchronised one.
  EXPECT_NE(one.diagnostics().kinetic_energy_total_j(), synchronised.diagnostics().kinetic_energy_total_j());
}

// Each particle sums its contacts in the order of its partners' store indices, whatever the cell
// grid, so without the spatial sort the skin (how often and how wide the lists are built) changes
// no bit: the property a rank's store of owned and ghost particles relies on (engine/distributed).
TEST(Determinism, WithoutTheSpatialSortTheSkinChangesNoBit) {
  Simulation thin = make_pile(1, 1, 2e-4, 0);
  Simulation wide = make_pile(1, 1, 4e-3, 0);
  thin.run_steps(8000);
  wide.run_steps(8000);
  omp_set_num_threads(2);
  EXPECT_GT(thin.neighbor_rebuilds(), 3 * wide.neighbor_rebuilds());
  EXPECT_GT(thin.diagnostics().contacts_moving_moving, 200u);
  const auto xa = thin.particles().position_m(), xb = wide.particles().position_m();
  const auto fa = thin.particles().force_n(), fb = wide.particles().force_n();
  ASSERT_EQ(xa.size(), xb.size());
  for (std::size_t i = 0; i < xa.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      ASSERT_EQ(xa[i][d], xb[i][d]) << "particle " << i;
      ASSERT_EQ(fa[i][d], fb[i][d]) << "particle " << i;
    }
}

// Removing grains (lost ones) keeps the other contacts' spring histories: the lists hold store
// indices, which a removal shifts; the histories must be taken by ids before it.
TEST(History, RemovingGrainsKeepsTheOtherContactsSprings) {
  Simulation sim = make_pile(1, 1, 0.0, 0);
  sim.run_steps(6000);
  const HistorySnapshot before = sim.touching_pair_histories();
  const auto ids = sim.particles().id();
  const ParticleId gone_a = ids[0], gone_b = ids[7];
  std::vector<std::uint8_t> flags(sim.particles().moving_count(), 0);
  flags[0] = flags[7] = 1;
  ASSERT_EQ(sim.remove_moving(flags), 2u);
  const HistorySnapshot after = sim.touching_pair_histories();
  std::size_t kept = 0, loaded = 0, same = 0;
  before.for_each([&](const ContactKey& key, const ContactHistory& h) {
    if (key.a == gone_a || key.b == gone_a || key.a == gone_b || key.b == gone_b) return;
    const ContactHistory* now = after.lookup(key);
    ASSERT_NE(now, nullptr) << "contact " << key.a << "-" << key.b << " lost its history";
    ++kept;
    if (h.shear_m.norm() == 0.0) return;
    ++loaded;
    // The forces are recomputed at the same state with no time increment: a spring keeps its
    // direction (the Coulomb limit of the recomputed forces may shorten a sliding contact's, and
    // change those next to a removed grain); one that another contact's history replaced, or
    // that was lost, points elsewhere or is zero.
    same += now->shear_m.dot(h.shear_m) > 0.999 * now->shear_m.norm() * h.shear_m.norm() && now->shear_m.norm() > 0.0;
  });
  EXPECT_GT(kept, 100u);
  EXPECT_GT(loaded, 100u);
  // 243 of 251 here (the others touch a removed grain's neighbours); taking the histories after
  // the removal kept 98.
  EXPECT_GE(same * 100, loaded * 95);
  omp_set_num_threads(2);
}

// A calibration runs several simulations at once, each on one thread of an outer team
// (calibrate/simulator.cpp). Each must give its one-thread result and none may synchronise with
// the outer team (the force stages' barrier belongs to their own region only): here one pile
// takes the team path (a nested, inactive region) and one the direct path, for different numbers
// of steps.
TEST(Determinism, SimulationsRunByAnOuterTeamGiveTheirOneThreadResults) {
  const std::size_t steps[2] = {3000, 4500};
  const std::size_t min_items[2] = {1, std::size_t{1} << 40};
  std::vector<Simulation> alone, together;
  for (int k = 0; k < 2; ++k) {
    alone.push_back(make_pile(1, min_items[k]));
    alone.back().run_steps(steps[k]);
  }
  for (int k = 0; k < 2; ++k) together.push_back(make_pile(2, min_items[k]));
#pragma omp parallel for num_threads(2) schedule(static, 1)
  for (int k = 0; k < 2; ++k) together[static_cast<std::size_t>(k)].run_steps(steps[k]);
  for (int k = 0; k < 2; ++k) {
    const auto xa = alone[k].particles().position_m(), xt = together[k].particles().position_m();
    ASSERT_EQ(xa.size(), xt.size());
    for (std::size_t i = 0; i < xa.size(); ++i)
      for (int d = 0; d < 3; ++d) ASSERT_EQ(xa[i][d], xt[i][d]) << "simulation " << k << ", particle " << i;
  }
  omp_set_num_threads(2);
}

std::string first_pointer(const std::function<void()>& f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.errors().empty() ? "" : e.errors().front().pointer;
  }
  return "<no error>";
}

TEST(BadInput, GivesClearErrorsWithPointers) {
  const std::vector<Material> rock{{"rock", 1e9, 0.25}};
  const auto ok = test::uniform_interactions(1, {0.5, 0.0, 0.5});
  EXPECT_EQ(first_pointer([] {
              ParticleStore s;
              s.add(test::sphere(Vec3::Zero(), -0.01, 2650));
            }),
            "/particle/radius_m");
  EXPECT_EQ(
      first_pointer([&] {
        Simulation(SimulationSettings{}, rock, test::uniform_interactions(1, {0.5, 0.0, 1.5}), ParticleStore{}, {});
      }),
      "/interactions/0/0/restitution");
  EXPECT_EQ(
      first_pointer([&] {
        Simulation(SimulationSettings{}, rock, test::uniform_interactions(1, {0.5, 0.0, 0.0}), ParticleStore{}, {});
      }),
      "/interactions/0/0/restitution");
  EXPECT_EQ(first_pointer([&] {
              Simulation(SimulationSettings{}, {Material{"bad", 1e9, 0.5}}, ok, ParticleStore{}, {});
            }),
            "/materials/0/poisson_ratio");
  EXPECT_EQ(first_pointer([&] {
              Simulation(SimulationSettings{}, {Material{"bad", 1e9, -1.0}}, ok, ParticleStore{}, {});
            }),
            "/materials/0/poisson_ratio");
  EXPECT_EQ(first_pointer([&] {
              Simulation(SimulationSettings{}, {Material{"bad", -1.0, 0.3}}, ok, ParticleStore{}, {});
            }),
            "/materials/0/youngs_modulus_pa");
  EXPECT_EQ(first_pointer([&] {
              ParticleStore s;
              s.add(test::sphere(Vec3::Zero(), 0.005, 2650));
              SimulationSettings settings;
              settings.time_step_s = 1e-4;  // Rayleigh time of a 5 mm grain at E = 1e9 Pa is 4.4e-5 s
              Simulation(settings, rock, ok, std::move(s), {});
            }),
            "/time_step_s");
  EXPECT_EQ(first_pointer([&] {
              Simulation(SimulationSettings{}, rock, ok, ParticleStore{},
                         {Wall::triangle(Vec3::Zero(), Vec3(1, 0, 0), Vec3(2, 0, 0), 0)});
            }),
            "/walls/0");
  // The message says what is allowed.
  try {
    ParticleStore s;
    s.add(test::sphere(Vec3::Zero(), 0.005, 2650));
    SimulationSettings settings;
    settings.time_step_s = 1e-4;
    Simulation(settings, rock, ok, std::move(s), {});
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("unstable"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace scree

namespace scree {
namespace {

// A wall moving rigidly: a sphere resting on a floor that rises at 0.1 m/s rides with it, at the
// floor's speed and at rest relative to it (the dashpots see the relative velocity only).
TEST(MovingWall, ALiftedFloorCarriesTheSphereAtItsSpeed) {
  ParticleStore store;
  const double r = 0.005;
  store.add(test::sphere(Vec3(0, 0, r), r, 2650));
  SimulationSettings s;
  Simulation sim(s, {Material{"rock", 1e8, 0.25}}, test::uniform_interactions(1, {0.5, 0.0, 0.3}), std::move(store),
                 {test::floor_wall(0.1)});
  sim.run_until(0.05);  // settled on the static floor
  sim.set_wall_velocity(0, Vec3(0, 0, 0.1));
  sim.run_until(0.25);
  const double floor_z = sim.walls()[0].vertex(0).z();
  EXPECT_NEAR(floor_z, 0.1 * (sim.time_s() - 0.05), 1e-9 + 0.1 * sim.time_step_s());
  EXPECT_NEAR(sim.particles().velocity_m_s()[0].z(), 0.1, 1e-4);
  // Resting on it: the centre about a radius above the floor (less the static overlap).
  EXPECT_NEAR(sim.particles().position_m()[0].z() - floor_z, r, 1e-4);
  EXPECT_LT(std::abs(sim.particles().velocity_m_s()[0].x()), 1e-12);
}

TEST(MovingWall, APistonPushesTheSphereAheadOfIt) {
  ParticleStore store;
  store.add(test::sphere(Vec3(0.02, 0, 0.05), 0.005, 2650));
  SimulationSettings s;
  s.gravity_m_s2 = Vec3::Zero();
  // A wall in the plane x = 0 facing +x, pushed to +x at 0.2 m/s.
  std::vector<Wall> walls = {Wall::rectangle(Vec3(0, -0.05, 0), Vec3(0, 0.1, 0), Vec3(0, 0, 0.1), 0)};
  Simulation sim(s, {Material{"rock", 1e8, 0.25}}, test::uniform_interactions(1, {0.5, 0.0, 0.5}), std::move(store),
                 std::move(walls));
  sim.set_wall_velocity(0, Vec3(0.2, 0, 0));
  sim.run_until(0.2);  // the wall reaches the sphere at 0.075 s and hits it
  // A restitution-0.5 impact from a wall at 0.2 m/s leaves the sphere at (1 + e) 0.2 = 0.3 m/s.
  EXPECT_NEAR(sim.particles().velocity_m_s()[0].x(), 0.3, 0.003);
}

}  // namespace
}  // namespace scree
