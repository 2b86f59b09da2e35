// One simulation over 1, 2 or 4 MPI ranks (engine/distributed): the whole state after thousands
// of steps, gathered to rank 0, is bit for bit the one a single Simulation reaches (ctest runs
// this program under mpirun with 1, 2 and 4 ranks), while grains cross the bricks' cuts, their
// contact histories (tangential and rolling springs) move with them, and the cuts follow them.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstring>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/rng.hpp"
#include "distributed/distributed_run.hpp"
#include "distributed/distributed_simulation.hpp"
#include "engine/test_scene.hpp"
#include "spec/job_spec_json.hpp"

namespace scree {
namespace {

struct Scene {
  SimulationSettings settings;
  std::vector<Material> materials{Material{"rock", 1e8, 0.25}};
  std::vector<std::vector<InteractionParameters>> interactions = test::uniform_interactions(1, {0.5, 0.2, 0.3});
  std::vector<Wall> walls;
};

// A channel 0.4 m long and 0.06 m wide with a floor of fixed 10 mm spheres on a floor wall, side
// and end walls; 600 polydisperse grains dropped over its first half, thrown along it at up to
// 1.5 m/s, so they pile up, slide and cross the cuts between the ranks' bricks.
Scene channel(ParticleStore& store) {
  Scene s;
  s.settings.rolling_model = RollingModel::epsd2;
  s.settings.sort_every_rebuilds = 0;
  s.settings.parallel_min_items = 1;
  const double length = 0.4, width = 0.06, height = 0.3;
  const Vec3 o = Vec3::Zero(), ex(length, 0, 0), ey(0, width, 0), ez(0, 0, height);
  s.walls.push_back(Wall::rectangle(o, ex, ey, 0));
  s.walls.push_back(Wall::rectangle(o, ex, ez, 0));
  s.walls.push_back(Wall::rectangle(ey, ex, ez, 0));
  s.walls.push_back(Wall::rectangle(o, ey, ez, 0));
  s.walls.push_back(Wall::rectangle(ex, ey, ez, 0));
  Rng rng(17);
  for (int i = 0; i < 20; ++i)
    for (int k = 0; k < 5; ++k)
      for (int j = 0; j < 5; ++j)
        store.add(test::sphere(Vec3(0.012 + 0.0145 * i + rng.uniform(-0.001, 0.001), 0.008 + 0.011 * j,
                                    0.02 + 0.012 * k + rng.uniform(0.0, 0.001)),
                               rng.uniform(0.0025, 0.005), 2650,
                               Vec3(rng.uniform(0.3, 1.5), rng.uniform(-0.2, 0.2), rng.uniform(-0.5, 0.0))));
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 6; ++j) {
      ParticleInit base = test::sphere(Vec3(0.005 + 0.01 * i, 0.005 + 0.01 * j, 0.0), 0.005, 2650);
      base.fixed = true;
      store.add(base);
    }
  // More moving grains after the fixed ones: the store moves fixed particles to its end, so the
  // one-process order of fixed particles is not their order of addition.
  for (int j = 0; j < 5; ++j) store.add(test::sphere(Vec3(0.3, 0.01 + 0.01 * j, 0.05), 0.004, 2650, Vec3(-1.0, 0, 0)));
  return s;
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0);
}

void expect_same_contacts(const std::vector<ContactState>& a, const std::vector<ContactState>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_TRUE(a[k].key == b[k].key) << what << " " << k;
    ASSERT_EQ(std::memcmp(&a[k].history, &b[k].history, sizeof(ContactHistory)), 0) << what << " " << k;
  }
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

void expect_the_one_process_state(Integrator integrator) {
  omp_set_num_threads(1);
  const Communicator world;
  constexpr std::size_t kSteps = 10000;
  ParticleStore store;
  Scene scene = channel(store);
  scene.settings.integrator = integrator;
  Simulation one(scene.settings, scene.materials, scene.interactions, std::move(store), scene.walls);
  const SimulationSnapshot start = one.snapshot();
  DistributedSimulation many(world, scene.settings, scene.materials, scene.interactions, start, scene.walls);
  const std::uint64_t ghosts_at_start = world.sum(many.ghost_moving());
  std::vector<double> cuts_at_start(many.decomposition().cuts_m().begin(), many.decomposition().cuts_m().end());
  many.run_steps(kSteps);
  EXPECT_EQ(world.sum(many.owned_moving()), start.particles.moving_count);
  const SimulationSnapshot gathered = many.gather();
  if (world.size() > 1) {
    EXPECT_GT(ghosts_at_start, 0u) << "the grains should straddle the cuts";
    EXPECT_GT(many.stats().exchanges, 5u);
    EXPECT_GT(many.stats().ghost_update_bytes, 0u);
    std::vector<double> cuts(many.decomposition().cuts_m().begin(), many.decomposition().cuts_m().end());
    EXPECT_NE(cuts, cuts_at_start) << "the cuts should follow the grains down the channel";
  }
  if (world.rank() != 0) return;
  one.run_steps(kSteps);
  const SimulationSnapshot expected = one.snapshot();
  ASSERT_GT(expected.pair_contacts.size(), 300u);
  ASSERT_GT(expected.wall_contacts.size(), 20u);
  EXPECT_EQ(gathered.steps, expected.steps);
  EXPECT_EQ(gathered.time_s, expected.time_s);
  const ParticleArrays &g = gathered.particles, &e = expected.particles;
  ASSERT_EQ(g.moving_count, e.moving_count);
  ASSERT_EQ(g.id, e.id) << "the one-process store order";
  EXPECT_TRUE(same_bits(g.position_m, e.position_m));
  EXPECT_TRUE(same_bits(g.velocity_m_s, e.velocity_m_s));
  EXPECT_TRUE(same_bits(g.angular_velocity_rad_s, e.angular_velocity_rad_s));
  EXPECT_TRUE(same_bits(g.force_n, e.force_n));
  EXPECT_TRUE(same_bits(g.torque_n_m, e.torque_n_m));
  EXPECT_EQ(g.radius_m, e.radius_m);
  EXPECT_EQ(g.mass_kg, e.mass_kg);
  expect_same_contacts(gathered.pair_contacts, expected.pair_contacts, "pair contact");
  expect_same_contacts(gathered.wall_contacts, expected.wall_contacts, "wall contact");
  // What the next step predicts from: the velocities the last forces saw and the dashpot rates.
  EXPECT_TRUE(same_bits(gathered.eval_velocity_m_s, expected.eval_velocity_m_s));
  EXPECT_TRUE(same_bits(gathered.eval_angular_velocity_rad_s, expected.eval_angular_velocity_rad_s));
  EXPECT_TRUE(same_bits(gathered.damping_rate_per_s, expected.damping_rate_per_s));
  EXPECT_TRUE(same_bits(gathered.spin_damping_rate_per_s, expected.spin_damping_rate_per_s));
  if (integrator == Integrator::synchronized_implicit_damping) {
    double largest_rate_per_s = 0.0;
    for (std::size_t i = 0; i < e.moving_count; ++i)
      largest_rate_per_s = std::max(largest_rate_per_s, expected.damping_rate_per_s[i]);
    EXPECT_GT(largest_rate_per_s, 0.0) << "the dashpot rates should be in use";
  }
  // The grains did travel: the mean x moved by more than a brick of four.
  double x0 = 0.0, x1 = 0.0;
  for (std::size_t i = 0; i < e.moving_count; ++i) {
    x0 += start.particles.position_m[i].x();
    x1 += e.position_m[i].x();
  }
  EXPECT_GT((x1 - x0) / static_cast<double>(e.moving_count), 0.02);
}

TEST(DistributedSimulation, GivesTheOneProcessStateBitForBit) {
  expect_the_one_process_state(Integrator::synchronized_verlet);
}

// The implicit-damping predictor starts each step from the last one's eval velocities and dashpot
// rates: they travel with a migrating grain and reach its ghosts with the rest of its state.
TEST(DistributedSimulation, GivesTheOneProcessStateBitForBitWithTheImplicitDampingPredictor) {
  expect_the_one_process_state(Integrator::synchronized_implicit_damping);
}

// Grains removed by their one-process indices (lost grains) leave every rank; the run goes on as
// one process's does after Simulation::remove_moving.
TEST(DistributedSimulation, RemovedGrainsLeaveEveryRankAsInOneProcess) {
  omp_set_num_threads(1);
  const Communicator world;
  ParticleStore store;
  Scene scene = channel(store);
  Simulation one(scene.settings, scene.materials, scene.interactions, std::move(store), scene.walls);
  DistributedSimulation many(world, scene.settings, scene.materials, scene.interactions, one.snapshot(), scene.walls);
  many.run_steps(4000);
  // Grains near the cuts and far from them (the keys of the first run are the store indices).
  const std::vector<std::uint64_t> keys{3, 40, 41, 250, 251, 252, 480, 503};
  many.remove_moving_keys(keys);
  many.run_steps(3000);
  const SimulationSnapshot gathered = many.gather();
  if (world.rank() != 0) return;
  one.run_steps(4000);
  std::vector<std::uint8_t> flags(one.particles().moving_count(), 0);
  for (const std::uint64_t k : keys) flags[k] = 1;
  ASSERT_EQ(one.remove_moving(flags), keys.size());
  one.run_steps(3000);
  const SimulationSnapshot expected = one.snapshot();
  ASSERT_EQ(gathered.particles.id, expected.particles.id);
  EXPECT_TRUE(same_bits(gathered.particles.position_m, expected.particles.position_m));
  EXPECT_TRUE(same_bits(gathered.particles.force_n, expected.particles.force_n));
  expect_same_contacts(gathered.pair_contacts, expected.pair_contacts, "pair contact");
}

// The gathered state continues as the one-process run would (a checkpoint taken over N ranks).
TEST(DistributedSimulation, TheGatheredStateContinuesInOneProcess) {
  omp_set_num_threads(1);
  const Communicator world;
  ParticleStore store;
  Scene scene = channel(store);
  scene.settings.integrator = Integrator::synchronized_implicit_damping;  // its predictor state is gathered too
  Simulation one(scene.settings, scene.materials, scene.interactions, std::move(store), scene.walls);
  DistributedSimulation many(world, scene.settings, scene.materials, scene.interactions, one.snapshot(), scene.walls);
  many.run_steps(1500);
  SimulationSnapshot gathered = many.gather();
  if (world.rank() != 0) return;
  one.run_steps(3000);
  Simulation resumed(scene.settings, scene.materials, scene.interactions, std::move(gathered), scene.walls);
  resumed.run_steps(1500);
  EXPECT_TRUE(same_bits(resumed.snapshot().particles.position_m, one.snapshot().particles.position_m));
}

TEST(DistributedSimulation, RefusesRigidBodiesOnEveryRank) {
  const Communicator world;
  ParticleStore store;
  Scene scene = channel(store);
  Simulation one(scene.settings, scene.materials, scene.interactions, std::move(store), scene.walls);
  SimulationSnapshot whole = one.snapshot();
  whole.bodies.mass_kg.push_back(1.0);
  try {
    DistributedSimulation many(world, scene.settings, scene.materials, scene.interactions, whole, scene.walls);
    ADD_FAILURE() << "no error";
  } catch (const InvalidInput& e) {
    ASSERT_FALSE(e.errors().empty());
    EXPECT_EQ(e.errors().front().pointer, "/bodies");
  }
}

JobSpec quick_spec(const std::string& name) {
  std::ifstream in(std::string(SCREE_SOURCE_DIR) + "/examples/quick/" + name);
  std::stringstream text;
  text << in.rdbuf();
  ParseResult parsed = parse_job_spec_text(text.str());
  if (!parsed.spec) throw std::runtime_error("examples/quick/" + name + " does not parse");
  return *parsed.spec;
}

// The result document without what depends on the machine (wall clock, rate).
nlohmann::json physics_of(const ResultDocument& doc) {
  nlohmann::json j = to_json(doc);
  j["stats"].erase("wall_s");
  j["stats"].erase("particle_steps_per_s");
  return j;
}

// A whole flume job (fill, settling, gate, flow to rest, lost grains, the result) over the
// world's ranks gives the result of the same job on one rank (MPI_COMM_SELF), bit for bit.
TEST(DistributedFlumeJob, GivesTheOneRankResultBitForBit) {
  omp_set_num_threads(1);
  const Communicator world;
  JobSpec spec = quick_spec("phi_33.json");
  spec.run.end_time_s = 1.0;
  const std::optional<ResultDocument> many = run_flume_job_on_ranks(world, spec, {});
  ASSERT_EQ(many.has_value(), world.rank() == 0);
  if (world.rank() != 0) return;
  const Communicator self(MPI_COMM_SELF);
  const std::optional<ResultDocument> one = run_flume_job_on_ranks(self, spec, {});
  ASSERT_TRUE(one && many->runout);
  EXPECT_GT(many->stats.steps, 10000u);
  EXPECT_GT(many->runout->front_x_m, 0.0);
  EXPECT_EQ(physics_of(*many).dump(), physics_of(*one).dump());
}

// A tank settled over ranks is cached apart from one-process tanks, and the second run, from the
// cache, gives the first one's result.
TEST(DistributedFlumeJob, ASecondRunFromTheCachedTankGivesTheSameResult) {
  omp_set_num_threads(1);
  const Communicator world;
  JobSpec spec = quick_spec("phi_100.json");
  spec.run.end_time_s = 0.5;
  const std::string dir = std::string(SCREE_BINARY_DIR) + "/distributed-tank-cache-" + std::to_string(world.size());
  if (world.rank() == 0) std::filesystem::remove_all(dir);
  world.barrier();
  RunHooks hooks;
  hooks.tank_cache = std::make_shared<const TankCache>(dir);
  const std::optional<ResultDocument> first = run_flume_job_on_ranks(world, spec, hooks);
  const std::optional<ResultDocument> second = run_flume_job_on_ranks(world, spec, hooks);
  if (world.rank() != 0) return;
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->stats.tank_source, "settled");
  EXPECT_EQ(second->stats.tank_source, "cache");
  EXPECT_TRUE(std::filesystem::exists(dir + "/over-ranks"));
  nlohmann::json a = physics_of(*first), b = physics_of(*second);
  for (nlohmann::json* j : {&a, &b}) j->at("stats").erase("tank_source");
  EXPECT_EQ(a.dump(), b.dump());
  std::filesystem::remove_all(dir);
}

TEST(DistributedFlumeJob, RefusesClumpsAndLoadsAtTheirPointers) {
  JobSpec spec = quick_spec("phi_33.json");
  EXPECT_TRUE(ranks_refusal(spec).empty());
  spec.species[1].shape = GrainShapeSpec{};
  spec.species[1].shape->clump = "angular";
  const FieldErrors errors = ranks_refusal(spec);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/species/1/shape");
  const Communicator world;
  EXPECT_THROW(run_flume_job_on_ranks(world, spec, {}), InvalidInput);
}

// The implicit-damping predictor at 0.3 of the Rayleigh time over ranks: the one-rank result.
TEST(DistributedFlumeJob, GivesTheOneRankResultWithTheImplicitDampingPredictor) {
  omp_set_num_threads(1);
  const Communicator world;
  JobSpec spec = quick_spec("phi_33.json");
  spec.run.integrator = "synchronized_implicit_damping";
  spec.run.rayleigh_fraction = 0.3;
  spec.run.end_time_s = 0.6;
  EXPECT_TRUE(ranks_refusal(spec).empty());
  const std::optional<ResultDocument> many = run_flume_job_on_ranks(world, spec, {});
  if (world.rank() != 0) return;
  const Communicator self(MPI_COMM_SELF);
  const std::optional<ResultDocument> one = run_flume_job_on_ranks(self, spec, {});
  ASSERT_TRUE(one && many);
  EXPECT_GT(many->stats.steps, 1000u);
  EXPECT_EQ(physics_of(*many).dump(), physics_of(*one).dump());
}

}  // namespace
}  // namespace scree

int main(int argc, char** argv) {
  scree::MpiSession mpi(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  // Only rank 0 prints the results (every rank runs every test: they are collective).
  if (scree::Communicator().rank() != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int failed = RUN_ALL_TESTS();
  // A failure on any rank fails the run.
  return scree::Communicator().any(failed != 0) ? 1 : 0;
}
