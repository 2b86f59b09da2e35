// Rigid clumps in the simulation against closed forms: free tumbling (angular momentum and
// energy), rest on a plane (Hertz load share), friction on an incline (static below the
// friction angle, sliding at g (sin a - mu cos a) above), restitution on a wall, free fall, and
// the guarantees every simulation keeps (threads, member bookkeeping).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>

#include "../engine/test_scene.hpp"
#include "bodies/clump_placement.hpp"
#include "core/rng.hpp"

namespace scree {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDensity = 2650.0;  // kg/m^3

struct ClumpScene {
  std::vector<Material> materials{Material{"rock", 1e7, 0.25}};
  InteractionParameters contact;
  SimulationSettings settings;
  std::vector<ClumpPlacement> clumps;
  std::vector<ParticleInit> spheres;
  std::vector<Wall> walls;

  Simulation build() const {
    ParticleStore store;
    std::vector<RigidBodyInit> bodies = add_clumps(store, clumps);
    for (const ParticleInit& p : spheres) store.add(p);
    Simulation sim(settings, materials, test::uniform_interactions(1, contact), std::move(store), walls);
    sim.attach_rigid_bodies(std::move(bodies));
    return sim;
  }
};

ClumpPlacement clump_of(const std::string& name, double sieve_m, const ClumpPose& pose) {
  const ClumpShape shape = scaled_to_sieve_diameter(clump_library_shape(name, ""), sieve_m);
  return place_clump(shape, clump_mass_properties(shape), kDensity, pose);
}

// Body-frame angular velocity of body b.
Vec3 body_omega(const Simulation& sim, std::size_t b) {
  const RigidBodies& B = sim.rigid_bodies();
  return B.orientation[b].conjugate() * B.angular_velocity_rad_s(b);
}

TEST(ClumpDynamics, AFreeTumblingClumpKeepsItsAngularMomentumAndEnergy) {
  // Three unequal spheres: three distinct principal moments. Spun about the intermediate axis
  // (with a small perturbation) it tumbles, flipping that axis over and over (the Dzhanibekov
  // effect; Landau & Lifshitz, Mechanics, sec. 37), while L and the energy stay.
  ClumpShape s;
  s.center_m = {Vec3(0, 0, 0), Vec3(0.014, 0, 0), Vec3(0, 0.010, 0)};
  s.radius_m = {0.010, 0.008, 0.005};
  const ClumpMassProperties props = clump_mass_properties(s);
  ASSERT_LT(props.principal_moments_m5.x() * 1.05, props.principal_moments_m5.y());
  ASSERT_LT(props.principal_moments_m5.y() * 1.05, props.principal_moments_m5.z());
  ClumpScene scene;
  scene.settings.gravity_m_s2 = Vec3::Zero();
  scene.settings.time_step_s = 1e-4;
  ClumpPose pose;
  pose.angular_velocity_rad_s = Vec3(0.05, 20.0, 0.05);  // body frame = world frame at the start
  scene.clumps.push_back(place_clump(s, props, kDensity, pose));
  Simulation sim = scene.build();
  const Vec3 l0 = sim.rigid_bodies().angular_momentum_kg_m2_s[0];
  const double e0 = sim.diagnostics().kinetic_energy_rotational_j;
  ASSERT_GT(e0, 0.0);
  double max_energy_error = 0.0;
  bool flipped = false;
  for (int k = 0; k < 300; ++k) {
    sim.run_steps(100);
    const double e = sim.diagnostics().kinetic_energy_rotational_j;
    max_energy_error = std::max(max_energy_error, std::abs(e - e0) / e0);
    flipped = flipped || body_omega(sim, 0).y() < -10.0;
  }
  const Vec3 l = sim.rigid_bodies().angular_momentum_kg_m2_s[0];
  EXPECT_LT((l - l0).norm(), 1e-13 * l0.norm());
  EXPECT_LT(max_energy_error, 1e-3);
  EXPECT_TRUE(flipped) << "the intermediate axis should turn over within 3 s";
  // The members move with the body: their distances from the centre of mass stay.
  const auto x = sim.particles().position_m();
  const RigidBodies& B = sim.rigid_bodies();
  for (std::uint32_t k = 0; k < 3; ++k)
    EXPECT_NEAR((x[B.member_index[k]] - B.center_of_mass_m[0]).norm(), B.member_offset_m[k].norm(), 1e-12);
  EXPECT_LT(sim.rigid_bodies().velocity_m_s[0].norm(), 1e-15);
}

TEST(ClumpDynamics, AClumpFallsFreelyWithItsEnergyKept) {
  ClumpScene scene;
  scene.settings.time_step_s = 1e-4;
  ClumpPose pose;
  pose.center_of_mass_m = Vec3(0, 0, 1.0);
  pose.orientation = Quaternion(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  pose.angular_velocity_rad_s = Vec3(3, -2, 5);
  scene.clumps.push_back(clump_of("angular", 0.04, pose));
  Simulation sim = scene.build();
  const double e0 = sim.potential_energy_j() + sim.diagnostics().kinetic_energy_total_j();
  sim.run_steps(3000);  // 0.3 s
  const RigidBodies& B = sim.rigid_bodies();
  EXPECT_NEAR(B.center_of_mass_m[0].z(), 1.0 - 0.5 * 9.81 * 0.3 * 0.3, 1e-9);
  EXPECT_NEAR(B.velocity_m_s[0].z(), -9.81 * 0.3, 1e-9);
  // The weight acts at the centre of mass: it spins no faster.
  EXPECT_LT((B.torque_n_m[0]).norm(), 1e-15);
  const double e = sim.potential_energy_j() + sim.diagnostics().kinetic_energy_total_j();
  EXPECT_NEAR(e, e0, 1e-6 * std::abs(e0));
}

// A flat clump (three spheres on a triangle) lying on the floor z = 0.
ClumpScene flat_clump_on_floor(const Vec3& gravity_m_s2, double friction) {
  ClumpScene scene;
  scene.settings.gravity_m_s2 = gravity_m_s2;
  scene.contact.friction = friction;
  scene.contact.restitution = 0.3;
  scene.walls.push_back(test::floor_wall());
  const ClumpShape shape = scaled_to_sieve_diameter(clump_library_shape("flat", ""), 0.03);
  const ClumpMassProperties props = clump_mass_properties(shape);
  // The disc's normal is its principal axis of the largest moment (the last).
  ClumpPose pose;
  pose.center_of_mass_m = Vec3(0, 0, shape.radius_m[0] * 1.001);
  scene.clumps.push_back(place_clump(shape, props, kDensity, pose));
  return scene;
}

TEST(ClumpDynamics, AFlatClumpRestsOnAPlaneOnItsThreeSpheres) {
  const double g = 9.81;
  ClumpScene scene = flat_clump_on_floor(Vec3(0, 0, -g), 0.5);
  Simulation sim = scene.build();
  sim.run_until(0.5);
  const RigidBodies& B = sim.rigid_bodies();
  EXPECT_LT(B.velocity_m_s[0].norm(), 1e-5);
  const double weight_n = B.mass_kg[0] * g;
  // The floor carries the weight, a third on each sphere: each sinks by the Hertz overlap of a
  // sphere on a plane under that load, d = (3 F / (4 E* sqrt(R)))^(2/3) (Johnson 1985, sec. 4.2).
  EXPECT_NEAR(sim.force_on_walls_n(0, 1).z(), -weight_n, 1e-6 * weight_n);
  const double r = sim.particles().radius_m()[0];
  const double e_star = sim.pair_table()(0, 0).effective_youngs_pa;
  const double overlap = std::pow(3.0 * weight_n / 3.0 / (4.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
  EXPECT_NEAR(B.center_of_mass_m[0].z(), r - overlap, 1e-3 * overlap);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(sim.particles().position_m()[i].z(), r - overlap, 1e-3 * overlap);
}

TEST(ClumpDynamics, OnAnInclineAClumpHoldsBelowTheFrictionAngleAndSlidesAtTheCoulombRateAbove) {
  // The incline as tilted gravity: the floor is the slope, x points down it.
  const double g = 9.81, mu = 0.3;
  auto tilted = [&](double angle) { return Vec3(g * std::sin(angle), 0, -g * std::cos(angle)); };
  {
    Simulation sim = flat_clump_on_floor(tilted(10 * kDeg), mu).build();  // tan 10 deg = 0.18 < 0.3
    sim.run_until(0.2);
    const double x0 = sim.rigid_bodies().center_of_mass_m[0].x();
    sim.run_until(0.6);
    EXPECT_LT(std::abs(sim.rigid_bodies().center_of_mass_m[0].x() - x0), 1e-7);
    EXPECT_LT(sim.rigid_bodies().velocity_m_s[0].norm(), 1e-5);
  }
  {
    const double angle = 30 * kDeg;  // tan 30 deg = 0.58 > 0.3
    Simulation sim = flat_clump_on_floor(tilted(angle), mu).build();
    sim.run_until(0.2);
    const double v1 = sim.rigid_bodies().velocity_m_s[0].x();
    sim.run_until(0.4);
    const double v2 = sim.rigid_bodies().velocity_m_s[0].x();
    const double expected = g * (std::sin(angle) - mu * std::cos(angle));
    EXPECT_NEAR((v2 - v1) / 0.2, expected, 0.01 * expected);
    // It slides flat, without tipping (the front sphere carries more than the back ones, so their
    // friction may turn it about the slope's normal).
    EXPECT_GT((sim.rigid_bodies().orientation[0] * Vec3::UnitZ()).z(), std::cos(0.01));  // elastic tilt only
  }
}

TEST(ClumpDynamics, AClumpLandingFlatReboundsWithTheContactsRestitution) {
  // Two spheres landing side by side: each carries half the body, each contact sees m* = M/2,
  // so the body rebounds as one sphere of that mass does (Hertz with the exact damping).
  for (const double e : {0.3, 0.7}) {
    ClumpScene scene;
    scene.settings.gravity_m_s2 = Vec3::Zero();
    scene.contact.restitution = e;
    scene.walls.push_back(test::floor_wall());
    const ClumpShape shape = scaled_to_sieve_diameter(clump_library_shape("elongated", ""), 0.02);
    ClumpPose pose;  // the long axis is principal axis 0: along x, level
    pose.center_of_mass_m = Vec3(0, 0, shape.radius_m[0] + 1e-4);
    pose.velocity_m_s = Vec3(0, 0, -0.5);
    scene.clumps.push_back(place_clump(shape, clump_mass_properties(shape), kDensity, pose));
    Simulation sim = scene.build();
    sim.run_until(0.01);
    const RigidBodies& B = sim.rigid_bodies();
    ASSERT_GT(B.center_of_mass_m[0].z(), shape.radius_m[0]);  // off the floor again
    EXPECT_NEAR(B.velocity_m_s[0].z() / 0.5, e, 0.01 * e);
    EXPECT_LT(B.angular_velocity_rad_s(0).norm(), 1e-9);
  }
}

// A heap of clumps of every library shape and single spheres dropped onto the floor.
ClumpScene clump_pile() {
  ClumpScene scene;
  scene.settings.parallel_min_items = 1;  // the parallel loops even for this small pile
  scene.walls.push_back(test::floor_wall(0.2));
  Rng rng(7);
  const auto& names = clump_library_names();
  for (int k = 0; k < 30; ++k) {
    ClumpPose pose;
    pose.center_of_mass_m = Vec3(0.03 * (k % 5), 0.03 * ((k / 5) % 3), 0.03 + 0.03 * (k / 15));
    pose.orientation =
        Quaternion(Eigen::AngleAxisd(rng.uniform(0, 6.28), Vec3(rng.uniform(-1, 1), 1, 0.5).normalized()));
    pose.velocity_m_s = Vec3(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), -0.3);
    scene.clumps.push_back(clump_of(names[k % names.size()], 0.02, pose));
  }
  for (int k = 0; k < 10; ++k)
    scene.spheres.push_back(test::sphere(Vec3(0.015 + 0.03 * (k % 5), 0.015, 0.12 + 0.02 * (k / 5)), 0.006, kDensity));
  return scene;
}

TEST(ClumpDynamics, APileOfClumpsGivesTheSameBitsOnAnyThreadCount) {
  std::vector<std::vector<double>> runs;
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Simulation sim = clump_pile().build();
    sim.run_steps(4000);
    std::vector<double> state;
    const auto x = sim.particles().position_m();
    for (std::size_t i = 0; i < sim.particles().moving_count(); ++i)
      for (int c = 0; c < 3; ++c) state.push_back(x[i][c]);
    for (const Quaternion& q : sim.rigid_bodies().orientation)
      for (const double c : q.coeffs()) state.push_back(c);
    runs.push_back(state);
  }
  omp_set_num_threads(2);
  ASSERT_EQ(runs[0].size(), runs[1].size());
  for (std::size_t k = 0; k < runs[0].size(); ++k) ASSERT_EQ(runs[0][k], runs[1][k]) << "value " << k;
}

TEST(ClumpDynamics, MembersNeverTouchEachOtherAndLeaveWithTheirBody) {
  Simulation sim = clump_pile().build();
  sim.run_steps(2000);  // past a few list builds and a spatial sort
  const auto body = sim.body_of_particle();
  const PairList& pairs = sim.pair_list();
  const std::size_t nm = sim.particles().moving_count();
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (pairs.partner[k] < nm && body[pairs.owner[k]] != Simulation::kNoBody) {
      ASSERT_NE(body[pairs.owner[k]], body[pairs.partner[k]]);
    }
  // Every member knows its body and sits where its body puts it.
  const RigidBodies& B = sim.rigid_bodies();
  for (std::size_t b = 0; b < B.size(); ++b) {
    for (std::uint32_t k = B.member_start[b]; k < B.member_start[b + 1]; ++k) {
      ASSERT_EQ(body[B.member_index[k]], b);
      EXPECT_LT((sim.particles().position_m()[B.member_index[k]] -
                 (B.center_of_mass_m[b] + B.orientation[b] * B.member_offset_m[k]))
                    .norm(),
                1e-15);
    }
  }
  // Flagging one member of body 3 removes its whole body.
  const std::size_t members_of_3 = B.member_start[4] - B.member_start[3];
  std::vector<std::uint8_t> flags(nm, 0);
  flags[B.member_index[B.member_start[3]]] = 1;
  const std::size_t bodies_before = B.size();
  EXPECT_EQ(sim.remove_moving(flags), members_of_3);
  EXPECT_EQ(sim.rigid_bodies().size(), bodies_before - 1);
  EXPECT_EQ(sim.particles().moving_count(), nm - members_of_3);
  sim.run_steps(100);
  EXPECT_TRUE(sim.diagnostics().kinetic_energy_total_j() >= 0.0);
}

TEST(ClumpDynamics, BadBodiesAreRefusedAtTheirPointers) {
  ClumpScene scene = clump_pile();
  ParticleStore store;
  std::vector<RigidBodyInit> bodies = add_clumps(store, scene.clumps);
  Simulation sim(scene.settings, scene.materials, test::uniform_interactions(1, scene.contact), std::move(store),
                 scene.walls);
  std::vector<RigidBodyInit> bad = {bodies[0], bodies[1], bodies[2]};
  bad[0].mass_kg = 0.0;
  bad[1].member_ids.push_back(999999);
  bad[2].member_ids = bodies[0].member_ids;  // the same particles in two bodies
  bad[2].principal_inertia_kg_m2.x() = std::nan("");
  try {
    sim.attach_rigid_bodies(bad);
    FAIL();
  } catch (const InvalidInput& e) {
    std::vector<std::string> pointers;
    for (const FieldError& f : e.errors()) pointers.push_back(f.pointer);
    EXPECT_NE(std::find(pointers.begin(), pointers.end(), "/bodies/0/mass_kg"), pointers.end());
    EXPECT_NE(std::find(pointers.begin(), pointers.end(),
                        "/bodies/1/member_ids/" + std::to_string(bodies[1].member_ids.size())),
              pointers.end());
    EXPECT_NE(std::find(pointers.begin(), pointers.end(), "/bodies/2/member_ids/0"), pointers.end());
    EXPECT_NE(std::find(pointers.begin(), pointers.end(), "/bodies/2/principal_inertia_kg_m2"), pointers.end());
  }
  EXPECT_TRUE(sim.rigid_bodies().empty());  // nothing changed
}

TEST(ClumpDynamics, ARunOfClumpsGoesOnFromItsSnapshotBitForBit) {
  ClumpScene scene = clump_pile();
  Simulation straight = scene.build();
  straight.run_steps(1500);
  // Through the archive, as a checkpoint or a cached tank is.
  ArchiveWriter out;
  write_snapshot(out, straight.snapshot());
  ArchiveReader in(out.bytes(), "snapshot");
  Simulation resumed(scene.settings, scene.materials, test::uniform_interactions(1, scene.contact), read_snapshot(in),
                     scene.walls);
  straight.run_steps(1500);
  resumed.run_steps(1500);
  const auto a = straight.particles().position_m();
  const auto b = resumed.particles().position_m();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "particle " << i;
  for (std::size_t k = 0; k < straight.rigid_bodies().size(); ++k)
    ASSERT_EQ(straight.rigid_bodies().orientation[k].coeffs(), resumed.rigid_bodies().orientation[k].coeffs());
}

}  // namespace
}  // namespace scree
