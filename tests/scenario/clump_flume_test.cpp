// The tiny flume with clumps: a clump is one grain in every count and mass, the run gives the
// same bits on any thread count and after a checkpoint, and grain shape holds a deposit back.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/durable_file.hpp"
#include "scenario/flume_scenario.hpp"
#include "scenario/run_flume_job.hpp"
#include "scenario/tiny_flume.hpp"
#include "support/temp_dir.hpp"

namespace scree {
namespace {

// The tiny flume's large grains as angular clumps, its small ones as rods.
JobSpec clump_spec() {
  JobSpec spec = test::tiny_spec();
  spec.species[0].shape = GrainShapeSpec{"angular", {}};
  spec.species[1].shape = GrainShapeSpec{"rod", {}};
  return spec;
}

nlohmann::json physics_of(const ResultDocument& r) {
  nlohmann::json doc = to_json(r);
  for (const char* key : {"wall_s", "particle_steps_per_s", "threads", "resumed_at_s", "tank_source"})
    doc["stats"].erase(key);
  return doc;
}

TEST(ClumpFlume, EachClumpIsOneGrainOfTheSpeciesMassAndSieveSize) {
  const JobSpec spec = clump_spec();
  const FlumeScenario sc = build_flume_scenario(spec);
  const Simulation& sim = sc.simulation;
  const RigidBodies& bodies = sim.rigid_bodies();
  ASSERT_EQ(bodies.size(), sc.released_grains);
  EXPECT_EQ(sim.grain_count(), sc.released_grains);
  // Angular clumps have four spheres, rods three.
  std::size_t angular = 0;
  double mass_by_species_kg[2] = {0.0, 0.0};
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const std::uint32_t members = bodies.member_start[b + 1] - bodies.member_start[b];
    const std::uint16_t species = sim.particles().species()[bodies.member_index[bodies.member_start[b]]];
    EXPECT_EQ(members, species == 0 ? 4u : 3u);
    angular += species == 0;
    mass_by_species_kg[species] += bodies.mass_kg[b];
    // The grain radius is half the drawn sieve size, within the species' range.
    const double d = 2.0 * bodies.grain_radius_m[b];
    EXPECT_GE(d, spec.species[species].diameter_min_m);
    EXPECT_LE(d, spec.species[species].diameter_max_m);
  }
  EXPECT_GT(angular, 0u);
  // Each species' mass within one grain of its target (grain_generator.hpp), from the union's volume.
  for (int s = 0; s < 2; ++s) EXPECT_NEAR(mass_by_species_kg[s], spec.species[s].mass_kg, 0.05);
  EXPECT_NEAR(sc.released_mass_kg, mass_by_species_kg[0] + mass_by_species_kg[1], 1e-12);
  // The members' masses are their shares: the particles' total is the grains'.
  double particle_mass_kg = 0.0;
  for (std::size_t i = 0; i < sim.particles().moving_count(); ++i) particle_mass_kg += sim.particles().mass_kg()[i];
  EXPECT_NEAR(particle_mass_kg, sc.released_mass_kg, 1e-12);
}

TEST(ClumpFlume, TheRunCountsClumpsAndKeepsTheirMass) {
  RunHooks hooks;
  hooks.threads = 1;
  const ResultDocument r = run_flume_job(clump_spec(), hooks);
  const FlumeScenario sc = build_flume_scenario(clump_spec());
  EXPECT_EQ(r.stats.particles_moving + r.stats.particles_lost, sc.released_grains);
  double deposit_kg = 0.0;
  for (const double m : r.deposit.mass_all_kg) deposit_kg += m;
  EXPECT_NEAR(deposit_kg + r.stats.lost_mass_kg, sc.released_mass_kg, 1e-9);
  ASSERT_TRUE(r.runout.has_value());
}

TEST(ClumpFlume, OneAndTwoThreadsAndACheckpointGiveTheSameBits) {
  const JobSpec spec = clump_spec();
  RunHooks one;
  one.threads = 1;
  one.parallel_min_items = 1;  // the parallel loops even for this small run
  const ResultDocument whole = run_flume_job(spec, one);
  RunHooks two = one;
  two.threads = 2;
  EXPECT_EQ(physics_of(run_flume_job(spec, two)).dump(), physics_of(whole).dump());
  // Killed while flowing, resumed from the checkpoint (clumps in the snapshot, format 4).
  test::TempDir dir;
  const std::string path = (dir.path() / "run.ckpt").string();
  RunHooks cut = one;
  cut.checkpoint_path = path;
  cut.checkpoint_every_s = 1e-9;
  cut.progress_interval_wall_s = 0.0;
  cut.on_progress = [](const RunProgress& p) { return !(p.phase == "flowing" && p.time_s >= 0.27); };
  EXPECT_THROW(run_flume_job(spec, cut), RunCancelled);
  const std::optional<std::string> bytes = read_whole_file(path);
  ASSERT_TRUE(bytes.has_value());
  RunHooks resume = one;
  resume.resume_from = std::make_shared<const RunCheckpoint>(decode_checkpoint(*bytes, path));
  EXPECT_EQ(physics_of(run_flume_job(spec, resume)).dump(), physics_of(whole).dump());
}

}  // namespace
}  // namespace scree
