// The cost estimate of a job spec against closed forms and against what the engine really
// builds: grains drawn by the generator and base spheres laid by the flume builder.
#include <gtest/gtest.h>

#include <array>

#include <cmath>
#include <fstream>
#include <numbers>

#include "flume/flume_builder.hpp"
#include "flume/grain_generator.hpp"
#include "flume/grain_shapes.hpp"
#include "integrate/stable_timestep.hpp"
#include "spec/job_cost_estimate.hpp"
#include "spec/job_spec_json.hpp"

namespace scree {
namespace {

JobSpec quick_spec() {
  std::ifstream in(std::string(SCREE_EXAMPLES_DIR) + "/quick/phi_33.json");
  const ParseResult parsed = parse_job_spec(nlohmann::json::parse(in));
  EXPECT_TRUE(parsed.spec) << (parsed.errors.empty() ? "" : parsed.errors[0].message);
  return *parsed.spec;
}

double grains_uniform(double mass_kg, double a, double b, double rho) {
  const double d3 = (std::pow(b, 4) - std::pow(a, 4)) / (4.0 * (b - a));
  return mass_kg / (rho * std::numbers::pi / 6.0 * d3);
}

TEST(JobCostEstimate, QuickExampleMatchesTheClosedForms) {
  const JobSpec spec = quick_spec();
  const JobCostEstimate e = estimate_job_cost(spec);
  const double grains = grains_uniform(1.0, 0.04, 0.06, 2650) + grains_uniform(2.0, 0.015, 0.025, 2650);
  EXPECT_NEAR(e.moving_grains, grains, 1e-9 * grains);
  EXPECT_NEAR(e.fixed_spheres, 0.2 * (0.3 + 0.8 + 0.6 + 2.5) * 2.0 / (std::sqrt(3.0) * 0.012 * 0.012), 1e-6);
  // The default integrator's automatic step: 0.3 T_R of the smallest grain.
  const double dt = 0.3 * rayleigh_time_s(0.0075, 2650, Material{"", 1e8, 0.25});
  EXPECT_DOUBLE_EQ(e.time_step_s, dt);
  EXPECT_DOUBLE_EQ(e.steps, std::ceil((1.0 + 4.0) / dt));
  EXPECT_DOUBLE_EQ(e.particle_steps, e.moving_grains * e.steps);
  const JobCostModel model;
  EXPECT_DOUBLE_EQ(e.memory_bytes, model.process_base_bytes + model.bytes_per_moving_grain * e.moving_grains +
                                       model.bytes_per_fixed_sphere * e.fixed_spheres);
  EXPECT_DOUBLE_EQ(e.cpu_s, e.particle_steps / model.particle_steps_per_cpu_s);
  // docs/performance.md: this case ran 94 975 steps in 4 s of flow at 0.2 T_R (the default then),
  // so two thirds of that at 0.3 T_R. The engine's step comes from the smallest grain drawn, a
  // little above diameter_min_m: the estimate is an upper bound.
  EXPECT_GE(4.0 / dt, 94975 / 1.5);
  EXPECT_LT(4.0 / dt, 94975 / 1.5 * 1.01);
  // The explicit schemes keep 0.2 T_R.
  JobSpec synchronised = spec;
  synchronised.run.integrator = "synchronized_verlet";
  EXPECT_DOUBLE_EQ(estimate_job_cost(synchronised).time_step_s,
                   0.2 * rayleigh_time_s(0.0075, 2650, Material{"", 1e8, 0.25}));
}

TEST(JobCostEstimate, GrainCountsAgreeWithTheGenerator) {
  JobSpec spec = quick_spec();
  spec.species[0].mass_kg = 20.0;
  spec.species[1].mass_kg = 10.0;
  spec.species[1].diameter_min_m = 0.004;
  spec.species[1].diameter_max_m = 0.008;
  Rng rng(7);
  const double drawn = static_cast<double>(generate_grains(spec.species, rng).size());
  const double estimated = estimate_job_cost(spec).moving_grains;
  EXPECT_NEAR(estimated / drawn, 1.0, 0.03) << estimated << " vs " << drawn;
}

TEST(JobCostEstimate, ClumpsCountTheirSpheresAndTheSmallestMemberSetsTheStep) {
  // The engine's own count: the scenario builds 4 spheres per angular clump, the grains drawn with
  // the clump's volume (flume/grain_shapes.hpp); the step from the smallest member.
  JobSpec spec = quick_spec();
  spec.species[0].mass_kg = 20.0;
  spec.species[1].mass_kg = 10.0;
  for (SpeciesSpec& s : spec.species) s.shape = GrainShapeSpec{"angular", {}};
  const GrainShapes shapes(spec.species);
  Rng rng(7);
  const double spheres =
      4.0 * static_cast<double>(generate_grains(spec.species, rng, nullptr, shapes.volume_factors()).size());
  const JobCostEstimate e = estimate_job_cost(spec);
  EXPECT_NEAR(e.moving_grains / spheres, 1.0, 0.03) << e.moving_grains << " vs " << spheres;
  // An angular clump's members have radius 0.30 of its sieve size (docs/job-spec.md).
  const JobCostEstimate plain = estimate_job_cost(quick_spec());
  EXPECT_NEAR(e.time_step_s / plain.time_step_s, 0.3024 / 0.5, 0.002);
}

TEST(JobCostEstimate, SieveClassesCountPerClass) {
  JobSpec spec = quick_spec();
  SpeciesSpec& s = spec.species[1];
  s.distribution = "sieve";
  s.mass_kg = 2.0;
  s.sieve_classes = {{0.004, 0.006, 0.25}, {0.006, 0.010, 0.75}};
  const double expected = grains_uniform(1.0, 0.04, 0.06, 2650) + grains_uniform(0.5, 0.004, 0.006, 2650) +
                          grains_uniform(1.5, 0.006, 0.010, 2650);
  const JobCostEstimate e = estimate_job_cost(spec);
  EXPECT_NEAR(e.moving_grains, expected, 1e-9 * expected);
  EXPECT_EQ(e.grains_pointer, "/species/1/sieve_classes/0/diameter_min_m");
  Rng rng(3);
  EXPECT_NEAR(e.moving_grains / static_cast<double>(generate_grains(spec.species, rng).size()), 1.0, 0.03);
}

TEST(JobCostEstimate, BaseSpheresAgreeWithTheFlumeBuilder) {
  const JobSpec spec = quick_spec();
  const double built = static_cast<double>(build_flume(spec.flume, 0, 1, 2650).base_particles.size());
  // The lattice keeps a sphere's radius off each side wall; the estimate uses the full width.
  EXPECT_NEAR(estimate_job_cost(spec).fixed_spheres / built, 1.0, 0.1) << built;
}

TEST(JobCostEstimate, PointsAtTheFieldMostResponsible) {
  JobSpec tiny_grains = quick_spec();
  tiny_grains.species[1].diameter_min_m = 10e-6;
  tiny_grains.species[1].diameter_max_m = 20e-6;
  const JobCostEstimate a = estimate_job_cost(tiny_grains);
  EXPECT_GT(a.moving_grains, 1e11);
  EXPECT_EQ(a.grains_pointer, "/species/1/diameter_min_m");
  EXPECT_EQ(a.memory_pointer, "/species/1/diameter_min_m");

  JobSpec heavy = quick_spec();
  heavy.species[1].mass_kg = 1e5;
  const JobCostEstimate b = estimate_job_cost(heavy);
  EXPECT_EQ(b.grains_pointer, "/species/1/mass_kg");
  EXPECT_EQ(b.cpu_pointer, "/species/1/mass_kg");

  JobSpec long_run = quick_spec();
  long_run.run.end_time_s = 1e9;
  const JobCostEstimate c = estimate_job_cost(long_run);
  EXPECT_EQ(c.cpu_pointer, "/run/end_time_s");
  EXPECT_GT(c.cpu_hours(), 1e5);

  JobSpec small_step = quick_spec();
  small_step.run.time_step_s = 1e-9;
  EXPECT_EQ(estimate_job_cost(small_step).cpu_pointer, "/run/time_step_s");
}

// A hazard grid costs memory in proportion to its cells; a fine one is what the memory points at.
TEST(JobCostEstimate, AHazardGridAddsItsCellsToTheMemory) {
  const JobSpec plain = quick_spec();
  JobSpec fields = quick_spec();
  fields.observables.hazard_fields.emplace();
  fields.observables.hazard_fields->cell_size_m = 0.01;
  fields.observables.hazard_fields->extent_m = std::array<double, 4>{0.0, 0.0, 20.0, 10.0};  // 2000 x 1000 cells
  const JobCostModel model;
  EXPECT_NEAR(estimate_job_cost(fields).memory_bytes - estimate_job_cost(plain).memory_bytes,
              model.bytes_per_field_cell * 2000.0 * 1000.0, 1.0);
  EXPECT_EQ(estimate_job_cost(fields).memory_pointer, "/observables/hazard_fields/cell_size_m");
}

}  // namespace
}  // namespace scree
