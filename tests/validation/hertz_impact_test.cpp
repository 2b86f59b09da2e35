// Chung & Ooi (2011, Granular Matter 13:643) benchmarks 1-3 for spheres: elastic normal impact
// against Hertz theory (Johnson 1985), and the damped impacts' restitution.
#include <gtest/gtest.h>

#include <cmath>

#include "../engine/test_scene.hpp"

namespace scree {
namespace {

struct ImpactResult {
  double max_overlap_m = 0.0;
  double max_force_n = 0.0;
  double contact_time_s = 0.0;
  double restitution = 0.0;
};

// Hertz closed forms for a head-on elastic impact at relative speed v.
struct HertzTheory {
  double overlap_m, force_n, time_s;
};
HertzTheory hertz_theory(double e_star, double r_star, double m_star, double v) {
  const double overlap = std::pow(15.0 * m_star * v * v / (16.0 * e_star * std::sqrt(r_star)), 0.4);
  return {overlap, 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(overlap, 1.5),
          2.868 * std::pow(m_star * m_star / (r_star * e_star * e_star * v), 0.2)};
}

SimulationSettings no_gravity(double dt_s, DampingModel damping = DampingModel::exact_no_pull) {
  SimulationSettings s;
  s.gravity_m_s2 = Vec3::Zero();
  s.time_step_s = dt_s;
  s.damping_model = damping;
  return s;
}

// Two spheres approach along x at +-v/2 each... or a sphere hits the floor wall (wall = true).
ImpactResult run_impact(const std::vector<Material>& materials, double r1, double rho1, double r2, double rho2,
                        double v, double restitution, bool wall, double dt_s,
                        DampingModel damping = DampingModel::exact_no_pull) {
  InteractionParameters ip;
  ip.friction = 0.0;
  ip.restitution = restitution;
  ParticleStore store;
  std::vector<Wall> walls;
  if (wall) {
    store.add(test::sphere(Vec3(0, 0, r1 * 1.0001), r1, rho1, Vec3(0, 0, -v), 0));
    walls.push_back(test::floor_wall(1.0, static_cast<std::uint16_t>(materials.size() - 1)));
  } else {
    const double gap = 1e-4 * (r1 + r2);
    store.add(test::sphere(Vec3(-r1 - gap, 0, 0), r1, rho1, Vec3(0.5 * v, 0, 0), 0));
    store.add(test::sphere(Vec3(r2 + gap, 0, 0), r2, rho2, Vec3(-0.5 * v, 0, 0),
                           static_cast<std::uint16_t>(materials.size() - 1)));
  }
  Simulation sim(no_gravity(dt_s, damping), materials, test::uniform_interactions(materials.size(), ip),
                 std::move(store), walls);
  ImpactResult out;
  bool in_contact = false, done = false;
  double t_start = 0.0;
  for (int step = 0; step < 2'000'000 && !done; ++step) {
    sim.step();
    const auto x = sim.particles().position_m();
    const auto rad = sim.particles().radius_m();
    // Identify the particles by radius (the store may reorder them).
    double overlap;
    if (wall) {
      overlap = rad[0] - x[0].z();
    } else {
      overlap = rad[0] + rad[1] - (x[0] - x[1]).norm();
    }
    if (overlap > 0.0) {
      if (!in_contact) t_start = sim.time_s() - 0.5 * dt_s;
      in_contact = true;
      out.max_overlap_m = std::max(out.max_overlap_m, overlap);
      out.max_force_n = std::max(out.max_force_n, sim.particles().force_n()[0].norm());
    } else if (in_contact) {
      out.contact_time_s = sim.time_s() - 0.5 * dt_s - t_start;
      done = true;
    }
  }
  EXPECT_TRUE(done) << "the impact did not end";
  const auto vel = sim.particles().velocity_m_s();
  out.restitution = wall ? vel[0].z() / v : (std::abs(vel[1].x() - vel[0].x())) / v;
  return out;
}

double e_star(const Material& a, const Material& b) {
  return 1.0 / ((1 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus_pa +
                (1 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus_pa);
}

constexpr double kPi = 3.14159265358979323846;
double sphere_mass(double r, double rho) { return rho * 4.0 / 3.0 * kPi * r * r * r; }

TEST(ChungOoiTest1, ElasticImpactOfTwoIdenticalSpheresMatchesHertz) {
  struct Case {
    const char* name;
    Material m;
    double density, force_kn, overlap_um, time_us;
  };
  // The published reference values (Chung & Ooi 2011, table 4) and the closed forms both.
  const Case cases[] = {{"glass", {"glass", 48e9, 0.20}, 2800, 10.70, 274, 40.3},
                        {"limestone", {"limestone", 20e9, 0.25}, 2500, 7.11, 368, 54.2}};
  for (const Case& c : cases) {
    const double r = 0.01, v = 20.0;  // +-10 m/s
    const ImpactResult res = run_impact({c.m}, r, c.density, r, c.density, v, 1.0, false, 2e-8);
    const double m = sphere_mass(r, c.density);
    const HertzTheory th = hertz_theory(e_star(c.m, c.m), r / 2, m / 2, v);
    EXPECT_NEAR(res.max_overlap_m / th.overlap_m, 1.0, 0.01) << c.name;
    EXPECT_NEAR(res.max_force_n / th.force_n, 1.0, 0.01) << c.name;
    EXPECT_NEAR(res.contact_time_s / th.time_s, 1.0, 0.01) << c.name;
    EXPECT_NEAR(res.max_force_n / (c.force_kn * 1e3), 1.0, 0.01) << c.name;
    EXPECT_NEAR(res.max_overlap_m / (c.overlap_um * 1e-6), 1.0, 0.01) << c.name;
    EXPECT_NEAR(res.contact_time_s / (c.time_us * 1e-6), 1.0, 0.01) << c.name;
    EXPECT_NEAR(res.restitution, 1.0, 1e-3) << c.name;
  }
}

TEST(ChungOoiTest2, ElasticImpactOfSphereWithRigidPlaneMatchesHertz) {
  struct Case {
    const char* name;
    Material m;
    double density, force_kn, overlap_um, time_us;
  };
  const Case cases[] = {{"Al alloy", {"al", 70e9, 0.30}, 2699, 11.37, 49.7, 732},
                        {"Mg alloy", {"mg", 40e9, 0.35}, 1800, 7.23, 52.1, 767}};
  for (const Case& c : cases) {
    // A rigid wall: its own material with a huge modulus so that E* = E/(1 - nu^2).
    const Material rigid{"rigid", 1e30, 0.0};
    const double r = 0.1, v = 0.2;
    const ImpactResult res = run_impact({c.m, rigid}, r, c.density, 0, 0, v, 1.0, true, 2e-7);
    const HertzTheory th = hertz_theory(e_star(c.m, rigid), r, sphere_mass(r, c.density), v);
    EXPECT_NEAR(res.max_overlap_m / th.overlap_m, 1.0, 0.01) << c.name;
    EXPECT_NEAR(res.max_force_n / th.force_n, 1.0, 0.01) << c.name;
    EXPECT_NEAR(res.contact_time_s / th.time_s, 1.0, 0.01) << c.name;
    EXPECT_NEAR(res.max_force_n / (c.force_kn * 1e3), 1.0, 0.01) << c.name;
    EXPECT_NEAR(res.max_overlap_m / (c.overlap_um * 1e-6), 1.0, 0.01) << c.name;
    EXPECT_NEAR(res.contact_time_s / (c.time_us * 1e-6), 1.0, 0.01) << c.name;
  }
}

TEST(ChungOoiTest3, ImpactOfSpheresOfDifferentSizeAndMaterial) {
  // Glass sphere R = 10 mm against a limestone sphere R = 5 mm at 5 m/s: reduced R*, m*, E*.
  const Material glass{"glass", 48e9, 0.20}, limestone{"limestone", 20e9, 0.25};
  const double r1 = 0.01, r2 = 0.005, v = 5.0;
  const ImpactResult res = run_impact({glass, limestone}, r1, 2800, r2, 2500, v, 1.0, false, 1e-8);
  const double m1 = sphere_mass(r1, 2800), m2 = sphere_mass(r2, 2500);
  const HertzTheory th = hertz_theory(e_star(glass, limestone), r1 * r2 / (r1 + r2), m1 * m2 / (m1 + m2), v);
  EXPECT_NEAR(res.max_overlap_m / th.overlap_m, 1.0, 0.01);
  EXPECT_NEAR(res.max_force_n / th.force_n, 1.0, 0.01);
  EXPECT_NEAR(res.contact_time_s / th.time_s, 1.0, 0.01);
}

class DampedImpact : public ::testing::TestWithParam<std::tuple<double, DampingModel>> {};

TEST_P(DampedImpact, AchievedRestitutionMatchesInput) {
  const auto [e, damping] = GetParam();
  const Material rock{"rock", 1e9, 0.25};
  const double r = 0.005;
  // Sphere-sphere, equal and unequal sizes, and sphere-wall; at two speeds (e must not depend on v).
  for (double v : {0.5, 3.0}) {
    const ImpactResult pair = run_impact({rock}, r, 2650, r, 2650, v, e, false, 2e-7, damping);
    EXPECT_NEAR(pair.restitution / e, 1.0, 0.02) << "pair v=" << v;
    const ImpactResult unequal = run_impact({rock}, 3 * r, 2650, r, 2650, v, e, false, 2e-7, damping);
    EXPECT_NEAR(unequal.restitution / e, 1.0, 0.02) << "unequal pair v=" << v;
    const ImpactResult wall = run_impact({rock}, r, 2650, 0, 0, v, e, true, 2e-7, damping);
    EXPECT_NEAR(wall.restitution / e, 1.0, 0.02) << "wall v=" << v;
  }
}

INSTANTIATE_TEST_SUITE_P(RestitutionRange, DampedImpact,
                         ::testing::Combine(::testing::Values(0.2, 0.4, 0.6, 0.8, 0.9),
                                            ::testing::Values(DampingModel::exact_no_pull, DampingModel::exact_pull)));

TEST(DampedImpact, LiggghtsClosedFormMissesTargetWithoutPullButExactModelMeetsIt) {
  // The reduced Hertz equation shows why the tabulated factor is needed: LIGGGHTS's closed-form
  // eta yields a restitution above the target once the force is clamped at zero.
  const double e = 0.2;
  const double eta_liggghts = hertz_damping_factor(e, DampingModel::liggghts);
  EXPECT_GT(hertz_restitution_for(eta_liggghts, /*allow_pull=*/false), e * 1.1);
  EXPECT_NEAR(hertz_restitution_for(hertz_damping_factor(e, DampingModel::exact_no_pull), false), e, 1e-4);
  EXPECT_NEAR(hertz_restitution_for(hertz_damping_factor(e, DampingModel::exact_pull), true), e, 1e-4);
}

TEST(DampedImpact, LiggghtsNoPullIsLiggghtsEtaWithTheForceClamped) {
  // "liggghts_no_pull" = LIGGGHTS's closed-form eta with limitForce on: the same eta as
  // "liggghts", and an impact ends as the reduced equation with the clamp predicts (about 30 %
  // above the input e = 0.2), while "liggghts" (pulling tail) ends as the unclamped one.
  const double e = 0.2;
  const double eta = hertz_damping_factor(e, DampingModel::liggghts);
  EXPECT_EQ(hertz_damping_factor(e, DampingModel::liggghts_no_pull), eta);
  EXPECT_FALSE(allows_pull(DampingModel::liggghts_no_pull));
  EXPECT_TRUE(allows_pull(DampingModel::liggghts));
  const Material rock{"rock", 1e9, 0.25};
  const double r = 0.005;
  const ImpactResult clamped = run_impact({rock}, r, 2650, 0, 0, 1.0, e, true, 2e-7, DampingModel::liggghts_no_pull);
  EXPECT_NEAR(clamped.restitution / hertz_restitution_for(eta, false), 1.0, 0.02);
  EXPECT_GT(clamped.restitution, 1.2 * e);
  const ImpactResult pulling = run_impact({rock}, r, 2650, 0, 0, 1.0, e, true, 2e-7, DampingModel::liggghts);
  EXPECT_NEAR(pulling.restitution / hertz_restitution_for(eta, true), 1.0, 0.02);
}

}  // namespace
}  // namespace scree
