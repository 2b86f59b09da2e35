// The angle-of-repose run on small, soft heaps (E = 1e7 Pa: a time step ten times the paper's):
// the physics the test exists for (a frictionless pile spreads flat; the angle grows with rolling
// friction), the result document against its schema, and the same bits for any thread count.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "repose/run_repose_job.hpp"
#include "schema_check.hpp"
#include "spec/job_spec_json.hpp"

namespace scree::repose {
namespace {

using nlohmann::json;

// About 700 grains of 8-12 mm in a cylinder 10 mean diameters wide, lifted at 0.2 m/s from a plate
// of 6 mm spheres; mu and mu_r the same on every kind of contact. (With 300 grains in 8 diameters
// the flank has too few bins: mu_r 0.15 and 0.5 came within 2 deg of each other.)
JobSpec tiny_heap(double friction, double rolling_friction, std::uint64_t seed = 1) {
  json doc = json::parse(R"({"scenario": "repose", "material": {"youngs_modulus_pa": 1e7},
    "species": [{"name": "small", "mass_kg": 1.0, "diameter_min_m": 0.008, "diameter_max_m": 0.012}],
    "repose": {"cylinder_diameter_m": 0.1, "lift_speed_m_s": 0.2, "base": {"diameter_m": 0.006}},
    "run": {"end_time_s": 3, "output_interval_s": 0.05, "settle_max_time_s": 0.4}})");
  for (const char* kind : {"flow_flow", "flow_base", "flow_wall"})
    doc["contact"][kind] = {{"friction", friction}, {"rolling_friction", rolling_friction}, {"restitution", 0.2}};
  doc["run"]["seed"] = seed;
  const ParseResult parsed = parse_job_spec(doc);
  if (!parsed.spec) throw InvalidInput(parsed.errors);
  return *parsed.spec;
}

ReposeRunOptions one_thread() {
  ReposeRunOptions options;
  options.threads = 1;
  return options;
}

TEST(ReposeRun, AFrictionlessPileSpreadsFlat) {
  const ReposeResult r = run_repose_job(tiny_heap(0.0, 0.0), one_thread());
  ASSERT_TRUE(r.angle.angle_deg.has_value());
  EXPECT_LT(*r.angle.angle_deg, 4.0);
  // Spread out: the heap is a few grains high at most.
  EXPECT_LT(r.angle.heap_height_m, 3.0 * 0.012);
  EXPECT_EQ(r.stats.grains_on_plate + r.stats.grains_lost, r.stats.grains);
}

TEST(ReposeRun, TheAngleGrowsWithRollingFriction) {
  double previous = -1.0;
  for (const double mu_r : {0.02, 0.15, 0.5}) {
    const ReposeResult r = run_repose_job(tiny_heap(0.5, mu_r), one_thread());
    ASSERT_TRUE(r.angle.angle_deg.has_value()) << mu_r;
    EXPECT_EQ(r.stats.ended_by, EndedBy::at_rest) << mu_r;
    EXPECT_GT(*r.angle.angle_deg, previous + 3.0) << "mu_r " << mu_r;
    previous = *r.angle.angle_deg;
  }
}

TEST(ReposeRun, AHeapOfAngularClumpsStandsSteeperThanOneOfSpheresAtTheSameFriction) {
  // Without rolling resistance spheres roll off into a low heap; clumps of four spheres cannot
  // roll, and interlock: shape alone raises the angle (the stand-in the paper's mu_r replaces).
  const ReposeResult spheres = run_repose_job(tiny_heap(0.5, 0.0), one_thread());
  JobSpec clumps = tiny_heap(0.5, 0.0);
  clumps.species[0].shape = GrainShapeSpec{"angular", {}};
  const ReposeResult angular = run_repose_job(clumps, one_thread());
  ASSERT_TRUE(spheres.angle.angle_deg.has_value());
  ASSERT_TRUE(angular.angle.angle_deg.has_value());
  EXPECT_EQ(angular.stats.ended_by, EndedBy::at_rest);
  EXPECT_GT(*angular.angle.angle_deg, *spheres.angle.angle_deg + 5.0);
  EXPECT_EQ(angular.stats.grains_on_plate + angular.stats.grains_lost, angular.stats.grains);
}

TEST(ReposeRun, OneAndTwoThreadsGiveTheSameBits) {
  // A quarter of the grains and a fast lift: a short run that still settles, lifts and spreads.
  JobSpec spec = tiny_heap(0.5, 0.2);
  spec.species[0].mass_kg = 0.25;
  spec.repose.cylinder_diameter_m = 0.06;
  spec.repose.lift_speed_m_s = 0.5;
  spec.run.settle_max_time_s = 0.15;
  spec.run.end_time_s = 0.3;
  spec.run.output_interval_s = 0.05;
  ReposeRunOptions options = one_thread();
  options.parallel_min_items = 16;  // the parallel loops run even on a few hundred grains
  const ReposeResult one = run_repose_job(spec, options);
  options.threads = 2;
  const ReposeResult two = run_repose_job(spec, options);
  ASSERT_TRUE(one.angle.angle_deg && two.angle.angle_deg);
  EXPECT_EQ(*one.angle.angle_deg, *two.angle.angle_deg);
  EXPECT_EQ(one.angle.profile_height_m, two.angle.profile_height_m);
  EXPECT_EQ(one.series.kinetic_energy_mean_j, two.series.kinetic_energy_mean_j);
  EXPECT_EQ(one.stats.steps, two.stats.steps);
  EXPECT_LT(one.stats.lift_time_s, 0.3);  // the cylinder was lifted off within the run
  EXPECT_EQ(two.stats.threads, 2);
}

json read_json(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  return json::parse(in);
}

TEST(ReposeRun, TheResultDocumentFollowsItsSchema) {
  JobSpec spec = tiny_heap(0.5, 0.2);
  spec.run.end_time_s = 0.3;  // the cylinder still stands: its bottom is in the series
  const ReposeResult r = run_repose_job(spec, one_thread());
  const json doc = to_json(r);
  testing::SchemaCheck check(read_json(SCREE_REPOSE_RESULT_SCHEMA_PATH));
  const std::vector<std::string> problems = check.check(doc);
  EXPECT_TRUE(problems.empty()) << [&] {
    std::string all;
    for (const auto& p : problems) all += p + "\n";
    return all;
  }();
  EXPECT_EQ(doc["scenario"], "repose");
  EXPECT_EQ(doc["seed"], 1);
  EXPECT_EQ(doc["spec"]["scenario"], "repose");
  EXPECT_EQ(doc["stats"]["ended_by"], "end_time");
  EXPECT_FALSE(doc["series"]["cylinder_bottom_m"].back().is_null());
  EXPECT_EQ(doc["angle_sectors_deg"].size(), 8u);
  // The drift the schema guards against: a key it does not describe is reported.
  json extra = doc;
  extra["stats"]["unexpected_s"] = 1.0;
  EXPECT_FALSE(check.check(extra).empty());
}

TEST(ReposeRun, TheShippedExamplesAreValidReposeSpecs) {
  for (const char* name : {"small.json", "large.json"}) {
    const ParseResult parsed = parse_job_spec(read_json(std::string(SCREE_REPOSE_EXAMPLES_DIR) + "/" + name));
    ASSERT_TRUE(parsed.spec.has_value()) << name << "\n" << format_field_errors(parsed.errors);
    EXPECT_EQ(parsed.spec->scenario, "repose") << name;
    EXPECT_EQ(parsed.spec->material.youngs_modulus_pa, 1e9) << name;  // the paper's material
  }
}

TEST(ReposeRun, AFlumeSpecIsRefused) {
  JobSpec spec = tiny_heap(0.5, 0.2);
  spec.scenario = "flume";
  try {
    run_repose_job(spec, one_thread());
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    ASSERT_EQ(e.errors().size(), 1u);
    EXPECT_EQ(e.errors()[0].pointer, "/scenario");
  }
}

TEST(ReposeRun, CancellingStopsTheRun) {
  ReposeRunOptions options = one_thread();
  options.progress_interval_wall_s = 0.0;
  options.on_progress = [](const RunProgress&) { return false; };
  EXPECT_THROW(run_repose_job(tiny_heap(0.5, 0.2), options), RunCancelled);
}

}  // namespace
}  // namespace scree::repose
