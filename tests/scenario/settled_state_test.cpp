// The settled state (scenario/settled_state.hpp): written and read back it is bitwise the same;
// a flow started from it begins with exactly its particles, is reproducible for any thread
// count, and gives the deposit of the uninterrupted run up to the contact histories the state
// does not carry; a state of another flume is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <tuple>

#include "scenario/run_flume_job.hpp"
#include "scenario/settled_state.hpp"
#include "spec/job_spec_json.hpp"

namespace scree {
namespace {

JobSpec tiny_spec() {
  const char* text = R"({
    "name": "tiny-state",
    "flume": {"width_m": 0.12, "side_wall_height_m": 0.15,
              "segments": [{"length_m": 0.3, "angle_deg": 35}, {"length_m": 0.5, "angle_deg": 0}],
              "tank": {"length_m": 0.12, "wall_height_m": 0.25}, "base": {"kind": "particles", "diameter_m": 0.012}},
    "material": {"youngs_modulus_pa": 1e7, "poisson_ratio": 0.25},
    "species": [{"name": "large", "mass_kg": 0.2, "diameter_min_m": 0.03, "diameter_max_m": 0.035},
                {"name": "small", "mass_kg": 0.2, "diameter_min_m": 0.015, "diameter_max_m": 0.02}],
    "run": {"end_time_s": 0.5, "output_interval_s": 0.1, "settle_max_time_s": 0.25, "seed": 4,
            "at_rest": {"max_speed_m_s": 0.02, "hold_s": 0.1, "min_time_s": 0.3}},
    "observables": {"deposit_bin_width_m": 0.1, "segregation_bin_width_m": 0.2}
  })";
  ParseResult parsed = parse_job_spec_text(text);
  EXPECT_TRUE(parsed.spec) << format_field_errors(parsed.errors);
  return *parsed.spec;
}

// The particles in a canonical order: the simulation sorts its moving block spatially.
std::vector<SettledParticle> sorted_particles(std::vector<SettledParticle> p) {
  std::sort(p.begin(), p.end(), [](const SettledParticle& a, const SettledParticle& b) {
    if (a.fixed != b.fixed) return b.fixed;
    const auto ka = std::tie(a.position_m.x(), a.position_m.y(), a.position_m.z(), a.radius_m);
    const auto kb = std::tie(b.position_m.x(), b.position_m.y(), b.position_m.z(), b.radius_m);
    return ka < kb;
  });
  return p;
}

// Same state up to the order of the particles and the settling time.
bool same_grains(SettledState a, SettledState b) {
  a.particles = sorted_particles(std::move(a.particles));
  b.particles = sorted_particles(std::move(b.particles));
  a.time_s = b.time_s = 0.0;
  return a == b;
}

nlohmann::json without_timing(nlohmann::json doc) {
  for (const char* key : {"wall_s", "particle_steps_per_s", "threads"}) doc["stats"].erase(key);
  return doc;
}

// Runs the spec (from `initial` when given) and returns the result and the state at t = 0.
struct JobRun {
  ResultDocument doc;
  SettledState at_gate;
};
JobRun run_job(const JobSpec& spec, std::shared_ptr<const SettledState> initial = nullptr, int threads = 1) {
  JobRun out;
  RunHooks hooks;
  hooks.threads = threads;
  hooks.parallel_min_items = 1;  // take the parallel code paths even in this tiny system
  hooks.initial_state = std::move(initial);
  hooks.on_settled = [&](const FlumeScenario& sc) { out.at_gate = capture_settled_state(sc); };
  out.doc = run_flume_job(spec, hooks);
  return out;
}

// The tank settles with standard velocity Verlet whatever run.integrator says (docs/physics.md,
// "Settling uses standard velocity Verlet"); the flow uses run.integrator.
TEST(SettledState, TheTankSettlesWithVelocityVerletAndTheFlowWithTheSpecsIntegrator) {
  JobSpec synchronized = tiny_spec();
  synchronized.run.integrator = "synchronized_verlet";
  JobSpec standard = tiny_spec();
  standard.run.integrator = "velocity_verlet";
  const JobRun a = run_job(synchronized);
  const JobRun b = run_job(standard);
  EXPECT_TRUE(a.at_gate == b.at_gate) << "the settled tanks differ";
  EXPECT_NE(to_json(a.doc)["runout"], to_json(b.doc)["runout"]) << "the flows should differ";
}

TEST(SettledState, WrittenAndReadBackIsBitwiseTheSame) {
  const JobRun a = run_job(tiny_spec());
  const SettledState& s = a.at_gate;
  ASSERT_GT(s.particles.size(), 300u);
  EXPECT_GT(s.time_s, 0.0);  // settled for a while
  std::size_t moving = 0;
  for (const SettledParticle& p : s.particles) moving += p.fixed ? 0 : 1;
  EXPECT_GT(moving, 10u);
  EXPECT_EQ(s.walls.size(), 11u);  // bed: tank + 2 segments; 2 x 3 side walls; back wall; gate
  std::size_t gates = 0;
  for (const SettledWall& w : s.walls) gates += w.gate ? 1 : 0;
  EXPECT_EQ(gates, 1u);
  EXPECT_EQ(s.materials.size(), 4u);  // large, small, base, wall

  // Through the JSON text, as the CLI writes and reads it.
  const std::string text = to_json(s).dump();
  SettledStateParse back = parse_settled_state(nlohmann::json::parse(text));
  ASSERT_TRUE(back.state) << format_field_errors(back.errors);
  EXPECT_TRUE(*back.state == s);

  // Through a file.
  const std::string path = (std::filesystem::temp_directory_path() / "scree_settled_state_test.json").string();
  write_settled_state_file(path, s);
  EXPECT_TRUE(read_settled_state_file(path) == s);
  std::remove(path.c_str());

  // A scenario built from it holds exactly those particles (masses included).
  const FlumeScenario sc = build_flume_scenario_from_state(tiny_spec(), *back.state);
  const SettledState again = capture_settled_state(sc);
  EXPECT_EQ(again.time_s, 0.0);
  EXPECT_TRUE(same_grains(again, s));
  EXPECT_EQ(sc.released_grains, moving);
}

TEST(SettledState, FlowFromTheStateIsReproducibleAndMatchesTheUninterruptedRun) {
  const JobSpec spec = tiny_spec();
  const JobRun uninterrupted = run_job(spec);
  auto state = std::make_shared<const SettledState>(uninterrupted.at_gate);
  const JobRun one = run_job(spec, state, 1);
  // The flow from the state starts from exactly the state's grains ...
  EXPECT_TRUE(same_grains(one.at_gate, *state));
  // ... and is bitwise reproducible for any thread count (a shorter flow keeps the test fast on
  // a busy machine, where every OpenMP barrier waits for a core).
  JobSpec short_flow = spec;
  short_flow.run.end_time_s = short_flow.run.at_rest.min_time_s = 0.2;
  const JobRun short_one = run_job(short_flow, state, 1);
  const JobRun short_two = run_job(short_flow, state, 2);
  EXPECT_EQ(without_timing(to_json(short_one.doc)).dump(), without_timing(to_json(short_two.doc)).dump());
  EXPECT_GT(short_one.doc.stats.steps, 600u);
  EXPECT_EQ(one.doc.stats.settle_time_s, 0.0);

  // The same grains flow: every grain is accounted for, and the deposit is the uninterrupted
  // run's up to the unloaded contact springs at t = 0 (the state carries no histories, so the
  // runs are not bitwise equal; the difference stays within a grain or two of runout).
  const RunStats& u = uninterrupted.doc.stats;
  const RunStats& f = one.doc.stats;
  EXPECT_EQ(u.particles_moving + u.particles_lost, f.particles_moving + f.particles_lost);
  EXPECT_EQ(u.particles_fixed, f.particles_fixed);
  ASSERT_TRUE(uninterrupted.doc.runout && one.doc.runout);
  EXPECT_NEAR(one.doc.runout->x95_m, uninterrupted.doc.runout->x95_m, 0.07);
  EXPECT_GT(one.doc.runout->x95_m, -0.2) << "the grains left the tank";
}

TEST(SettledState, AStateOfAnotherFlumeIsRefused) {
  const JobRun a = run_job(tiny_spec());
  JobSpec other = tiny_spec();
  other.flume.segments[0].angle_deg = 30.0;
  try {
    build_flume_scenario_from_state(other, a.at_gate);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    ASSERT_FALSE(e.errors().empty());
    EXPECT_EQ(e.errors().front().pointer.rfind("/walls/", 0), 0u) << e.what();
  }
  JobSpec other_dt = tiny_spec();
  other_dt.run.time_step_s = 0.5 * a.at_gate.time_step_s;
  try {
    build_flume_scenario_from_state(other_dt, a.at_gate);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.errors().front().pointer, "/time_step_s") << e.what();
  }
}

TEST(SettledState, BadFieldsAreReportedWithPointers) {
  nlohmann::json doc = to_json(run_job(tiny_spec()).at_gate);
  doc["particles"][3]["r"] = -1.0;
  doc["walls"][0]["vertices"] = nlohmann::json::array({nlohmann::json::array({0.0, 0.0, 0.0})});
  doc.erase("skin_m");
  const SettledStateParse parsed = parse_settled_state(doc);
  EXPECT_FALSE(parsed.state);
  auto has = [&](const std::string& pointer) {
    for (const FieldError& e : parsed.errors)
      if (e.pointer == pointer) return true;
    return false;
  };
  EXPECT_TRUE(has("/particles/3/r")) << format_field_errors(parsed.errors);
  EXPECT_TRUE(has("/walls/0/vertices")) << format_field_errors(parsed.errors);
  EXPECT_TRUE(has("/skin_m")) << format_field_errors(parsed.errors);
}

}  // namespace
}  // namespace scree
