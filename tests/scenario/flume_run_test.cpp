// End-to-end runs of a tiny flume: mass bookkeeping, the result document's shape, and
// reproducibility (same seed -> same result; 1 or 2 threads -> same result).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>

#include "scenario/flume_scenario.hpp"
#include "scenario/run_flume_job.hpp"
#include "scenario/tiny_flume.hpp"
#include "spec/job_spec_json.hpp"

namespace scree {
namespace {

using test::tiny_spec;

nlohmann::json without_timing(nlohmann::json doc) {
  for (const char* key : {"wall_s", "particle_steps_per_s", "threads"}) doc["stats"].erase(key);
  return doc;
}

TEST(FlumeScenario, ContactOptionsOfTheSpecReachTheSimulation) {
  // The LIGGGHTS-compatible choices (docs/physics.md) as a user writes them in the job spec.
  JobSpec spec = tiny_spec();
  const FlumeScenario defaults = build_flume_scenario(spec);
  EXPECT_EQ(defaults.simulation.settings().rolling_model, RollingModel::epsd2);
  EXPECT_EQ(defaults.simulation.settings().damping_model, DampingModel::exact_no_pull);
  EXPECT_EQ(defaults.simulation.settings().tangential_coulomb, CoulombTest::spring_and_dashpot);
  EXPECT_EQ(defaults.simulation.settings().history_frame, HistoryFrame::rotate);
  EXPECT_EQ(defaults.simulation.settings().integrator, Integrator::synchronized_implicit_damping);
  spec.contact.rolling_model = "epsd";
  spec.contact.damping = "liggghts_no_pull";
  spec.contact.tangential_coulomb = "spring_only";
  spec.contact.history_projection = "liggghts";
  spec.run.integrator = "velocity_verlet";
  const FlumeScenario liggghts = build_flume_scenario(spec);
  EXPECT_EQ(liggghts.simulation.settings().rolling_model, RollingModel::epsd);
  EXPECT_EQ(liggghts.simulation.settings().damping_model, DampingModel::liggghts_no_pull);
  EXPECT_EQ(liggghts.simulation.settings().tangential_coulomb, CoulombTest::spring_only);
  EXPECT_EQ(liggghts.simulation.settings().history_frame, HistoryFrame::liggghts);
  EXPECT_EQ(liggghts.simulation.settings().integrator, Integrator::standard_verlet);
  // The default implicit-damping predictor steps at 0.3 T_R, the explicit schemes at 0.2 of the
  // same T_R, unless the spec gives the fraction.
  EXPECT_DOUBLE_EQ(defaults.simulation.time_step_s(), 1.5 * liggghts.simulation.time_step_s());
  spec.run.integrator = "synchronized_verlet";
  spec.run.rayleigh_fraction = 0.3;
  const FlumeScenario synchronised = build_flume_scenario(spec);
  EXPECT_EQ(synchronised.simulation.settings().integrator, Integrator::synchronized_verlet);
  EXPECT_DOUBLE_EQ(synchronised.simulation.time_step_s(), defaults.simulation.time_step_s());
}

TEST(FlumeRun, MassIsConservedAndCurvesAreWellFormed) {
  const JobSpec spec = tiny_spec();
  const ResultDocument doc = run_flume_job(spec);
  const nlohmann::json j = to_json(doc);
  double deposit_kg = 0.0;
  for (double m : j["deposit"]["mass_kg"]["all"]) deposit_kg += m;
  const double released_kg = 0.5;
  // Grains are generated to within half a grain of each species' mass (35 mm grain: 59 g).
  EXPECT_NEAR(deposit_kg + doc.stats.lost_mass_kg, released_kg, 0.06);
  double species_kg = 0.0;
  for (const char* s : {"large", "small"})
    for (double m : j["deposit"]["mass_kg"][s]) species_kg += m;
  EXPECT_NEAR(species_kg, deposit_kg, 1e-9);
  for (const char* curve : {"all", "large", "small"}) {
    const auto& c = j["deposit"]["cumulative_percent"][curve];
    ASSERT_GT(c.size(), 1u);
    for (std::size_t k = 1; k < c.size(); ++k) EXPECT_GE(c[k].get<double>(), c[k - 1].get<double>());
    EXPECT_NEAR(c.back().get<double>(), 100.0, 1e-9);
  }
  EXPECT_EQ(j["deposit"]["bin_edges_m"].size(), j["deposit"]["mass_kg"]["all"].size() + 1);
  // The flow left the tank and reached the runout channel.
  EXPECT_GT(doc.runout->x95_m, -0.2);
  EXPECT_GT(doc.stats.particles_fixed, 300u);
  EXPECT_EQ(doc.stats.particles_lost > 0, doc.stats.lost_mass_kg > 0.0);
  // Series: equal lengths, starting at the gate opening.
  const auto& s = j["series"];
  ASSERT_GE(s["t_s"].size(), 2u);
  EXPECT_EQ(s["t_s"][0].get<double>(), 0.0);
  for (const char* key :
       {"kinetic_energy_mean_j", "coordination_number", "front_x_m", "segregation_alpha_mean", "segregation_alpha_std"})
    EXPECT_EQ(s[key].size(), s["t_s"].size()) << key;
  // The settled tank is a dense packing; it loosens as it flows.
  EXPECT_GT(s["coordination_number_all"][0].get<double>(), 2.5);
  EXPECT_EQ(j["spec"]["name"], "tiny");
  EXPECT_EQ(j["stations"].size(), 1u);
  // The angle of reach: the released volume is the grains' mass over the rock's density; the toe
  // is the bed point at the deposit's front, on the horizontal channel at z = 0 (the world frame
  // of flume_profile.hpp); the crown lies in the tank, above and behind it.
  ASSERT_TRUE(doc.angle_of_reach);
  const AngleOfReach& reach = *doc.angle_of_reach;
  EXPECT_NEAR(reach.solid_volume_m3 * spec.species[0].density_kg_m3, released_kg, 0.06);
  if (doc.runout->front_x_m >= 0.0) {
    EXPECT_NEAR(reach.toe_z_m, 0.0, 1e-12);
    EXPECT_NEAR(reach.toe_x_m, doc.runout->front_x_m, 1e-12);
  }
  EXPECT_GT(reach.fall_height_m, 0.3 * std::sin(35.0 * std::numbers::pi / 180.0));  // at least the slope's drop
  EXPECT_NEAR(std::tan(reach.angle_deg * std::numbers::pi / 180.0), reach.fall_height_m / reach.travel_length_m, 1e-12);
  EXPECT_EQ(j["angle_of_reach"]["h_over_l"].get<double>(), reach.h_over_l);
}

TEST(FlumeRun, SameSeedSameResultAndThreadCountDoesNotMatter) {
  omp_set_num_threads(1);
  RunHooks one;
  one.threads = 1;
  one.parallel_min_items = 1;  // take the parallel code paths even in this tiny system
  const nlohmann::json a = without_timing(to_json(run_flume_job(tiny_spec(5), one)));
  RunHooks two;
  two.threads = 2;
  two.parallel_min_items = 1;
  const nlohmann::json b = without_timing(to_json(run_flume_job(tiny_spec(5), two)));
  EXPECT_EQ(a.dump(), b.dump());
  const nlohmann::json c = without_timing(to_json(run_flume_job(tiny_spec(6), one)));
  EXPECT_NE(a["deposit"].dump(), c["deposit"].dump()) << "another seed packs the tank differently";
}

TEST(FlumeRun, CancelStopsTheRun) {
  RunHooks hooks;
  int calls = 0;
  hooks.progress_interval_wall_s = 0.0;
  hooks.on_progress = [&](const RunProgress&) { return ++calls < 3; };
  EXPECT_THROW(run_flume_job(tiny_spec(), hooks), RunCancelled);
  EXPECT_EQ(calls, 3);
}

}  // namespace
}  // namespace scree
