// The contact-law choices that differ between Scree and LIGGGHTS 3.8, each against its defining
// property (docs/physics.md):
//  - epsd2 (LIGGGHTS, Iwashita & Oda 1998): small-rotation rolling stiffness k_r = k_t R*^2 with
//    k_t = 8 G* sqrt(R* d); epsd (Ai et al. 2011): k_r = 2.25 k_n mu_r^2 R*^2; both capped at
//    mu_r R* |F_n| with F_n the damped normal force;
//  - tangential Coulomb test on spring + dashpot (never above mu |F_n|) or on the spring alone
//    (LIGGGHTS: dashpot added while the spring is below the limit, dropped while sliding);
//  - stored springs projected onto a turned tangent plane keeping their length, or as LIGGGHTS
//    (tangential spring projected and shortened, rolling torque left alone);
//  - velocity Verlet as LIGGGHTS's nve/sphere: forces with the half-step velocity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../engine/test_scene.hpp"
#include "contact/normal_hertz.hpp"
#include "contact/restitution_damping.hpp"
#include "contact/rolling_resistance.hpp"
#include "contact/tangential_history.hpp"
#include "integrate/rayleigh_time.hpp"

namespace scree {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Effective constants of two like materials (Johnson 1985), as PairTable computes them.
PairCoefficients coefficients(double youngs_pa, double poisson, double mu, double mu_r, double eta) {
  PairCoefficients c;
  c.effective_youngs_pa = youngs_pa / (2.0 * (1.0 - poisson * poisson));
  c.effective_shear_pa = youngs_pa / (4.0 * (2.0 - poisson) * (1.0 + poisson));
  c.friction = mu;
  c.rolling_friction = mu_r;
  c.damping_factor = eta;
  c.tangential_damping_ratio = std::sqrt(4.0 * c.effective_shear_pa / c.effective_youngs_pa);
  return c;
}

struct RollingCase {
  PairCoefficients c = coefficients(1e8, 0.25, 0.5, 0.2, 0.5);
  double overlap_m = 2e-5, r_eff_m = 0.005, m_eff_kg = 0.01;
  Vec3 n = Vec3(0, 0, 1);
  double dt_s = 1e-5;
  NormalContact normal(double vn = 0.0) const { return hertz_normal(overlap_m, vn, r_eff_m, m_eff_kg, c, false); }
};

TEST(RollingEpsd2, SmallRotationStiffnessIsTangentialStiffnessTimesRStarSquared) {
  const RollingCase k;
  const NormalContact normal = k.normal();
  const double kt = 8.0 * k.c.effective_shear_pa * std::sqrt(k.r_eff_m * k.overlap_m);
  const double kr = kt * k.r_eff_m * k.r_eff_m;
  const double cap = k.c.rolling_friction * k.r_eff_m * normal.force_n;
  // One step of a small relative rolling rate (rotation well inside the elastic range) plus a
  // twist, which is not rolling and must not load the spring.
  const double omega = 1e-3 * cap / (kr * k.dt_s);
  Vec3 stored = Vec3::Zero();
  const Vec3 m = RollingEpsd2::compute(stored, k.n, Vec3(0, omega, 5.0 * omega), k.dt_s, normal, k.r_eff_m, k.c,
                                       HistoryFrame::rotate);
  EXPECT_NEAR(-m.y() / (omega * k.dt_s) / kr, 1.0, 1e-12);
  EXPECT_EQ(m.x(), 0.0);
  EXPECT_EQ(m.z(), 0.0);
  EXPECT_EQ(stored, m) << "the spring stores the torque it returns";
  // A second step adds the same increment: the stiffness is k_r, not a one-off.
  const Vec3 m2 =
      RollingEpsd2::compute(stored, k.n, Vec3(0, omega, 0), k.dt_s, normal, k.r_eff_m, k.c, HistoryFrame::rotate);
  EXPECT_NEAR(m2.y() / m.y(), 2.0, 1e-12);
}

TEST(RollingEpsd, SmallRotationStiffnessIsAiEtAlTwoPointTwoFiveKnMuR2RStar2) {
  const RollingCase k;
  const NormalContact normal = k.normal();
  const double kn = 4.0 / 3.0 * k.c.effective_youngs_pa * std::sqrt(k.r_eff_m * k.overlap_m);
  const double kr = 2.25 * kn * std::pow(k.c.rolling_friction * k.r_eff_m, 2);
  const double omega = 1e-3 * k.c.rolling_friction * k.r_eff_m * normal.force_n / (kr * k.dt_s);
  Vec3 stored = Vec3::Zero();
  const Vec3 m =
      RollingEpsd::compute(stored, k.n, Vec3(omega, 0, 0), k.dt_s, normal, k.r_eff_m, k.c, HistoryFrame::rotate);
  EXPECT_NEAR(-m.x() / (omega * k.dt_s) / kr, 1.0, 1e-12);
  // For nu = 0.25 and mu_r = 0.2 LIGGGHTS's epsd2 spring is 8 G* / (3 E* mu_r^2) = 14.3 x stiffer.
  const double kr2 = epsd2_rolling_stiffness(normal, k.r_eff_m, k.c);
  EXPECT_NEAR(kr2 / kr, 8.0 * k.c.effective_shear_pa / (3.0 * k.c.effective_youngs_pa * 0.04), 1e-12);
  EXPECT_NEAR(kr2 / kr, 14.29, 0.01);
}

TEST(RollingEpsd2, TorqueIsCappedAtMuRRStarTimesTheDampedNormalForce) {
  const RollingCase k;
  const double vn = -0.01;  // approaching: the dashpot adds to the elastic force
  const NormalContact normal = k.normal(vn);
  ASSERT_GT(normal.force_n, normal.stiffness_n_m * k.overlap_m);
  const double cap = k.c.rolling_friction * k.r_eff_m * normal.force_n;
  Vec3 stored = Vec3::Zero();
  const Vec3 omega(0, 1e6, 0);  // far beyond the elastic range in one step
  for (auto model : {0, 1}) {
    stored.setZero();
    const Vec3 m = model == 0
                       ? RollingEpsd2::compute(stored, k.n, omega, k.dt_s, normal, k.r_eff_m, k.c, HistoryFrame::rotate)
                       : RollingEpsd::compute(stored, k.n, omega, k.dt_s, normal, k.r_eff_m, k.c, HistoryFrame::rotate);
    EXPECT_NEAR(m.norm() / cap, 1.0, 1e-12) << "model " << model;
    EXPECT_LT(m.y(), 0.0) << "opposes the rolling";
  }
}

TEST(RollingEpsd2, StoredTorqueKeepsItsLengthOrIsLeftAsLiggghtsLeavesIt) {
  const RollingCase k;
  const NormalContact normal = k.normal();
  const double cap = k.c.rolling_friction * k.r_eff_m * normal.force_n;
  const double phi = 0.1;  // the contact normal has turned by phi about y
  const Vec3 n(std::sin(phi), 0, std::cos(phi));
  const Vec3 old(-0.5 * cap, 0, 0);
  Vec3 kept = old, left = old;
  const Vec3 m_kept =
      RollingEpsd2::compute(kept, n, Vec3::Zero(), k.dt_s, normal, k.r_eff_m, k.c, HistoryFrame::rotate);
  const Vec3 m_left =
      RollingEpsd2::compute(left, n, Vec3::Zero(), k.dt_s, normal, k.r_eff_m, k.c, HistoryFrame::liggghts);
  EXPECT_NEAR(m_kept.norm() / old.norm(), 1.0, 1e-12);
  EXPECT_NEAR(m_kept.dot(n), 0.0, 1e-12 * old.norm());
  EXPECT_EQ(m_left, old) << "LIGGGHTS's epsd2 never projects the stored torque";
}

struct TangentialCase {
  PairCoefficients c = coefficients(1e8, 0.25, 0.5, 0.0, 0.5);
  double overlap_m = 2e-5, r_eff_m = 0.005, m_eff_kg = 0.01, dt_s = 1e-6;
  Vec3 n = Vec3(0, 0, 1);
  NormalContact normal = hertz_normal(overlap_m, 0.0, r_eff_m, m_eff_kg, c, false);
  double st() const { return 8.0 * c.effective_shear_pa * normal.contact_radius_m; }
  double gamma() const { return normal.damping_n_s_m * c.tangential_damping_ratio; }
  double cap() const { return c.friction * normal.force_n; }
  Vec3 force(Vec3& shear, const Vec3& vt, CoulombTest coulomb, HistoryFrame frame = HistoryFrame::rotate) const {
    return tangential_history_force(shear, n, vt, dt_s, normal.force_n, normal.contact_radius_m, normal.damping_n_s_m,
                                    c, coulomb, frame);
  }
};

TEST(TangentialCoulomb, SpringAndDashpotNeverExceedsTheLimitSpringOnlyTestsTheSpringAlone) {
  const TangentialCase k;
  // Spring at half the Coulomb limit and a dashpot of the whole limit, both along -x.
  const Vec3 vt(k.cap() / k.gamma(), 0, 0);
  const Vec3 shear0 = Vec3(0.5 * k.cap() / k.st(), 0, 0) - vt * k.dt_s;  // after the increment: 0.5 cap / st
  Vec3 both = shear0, spring_only = shear0;
  const Vec3 f_both = k.force(both, vt, CoulombTest::spring_and_dashpot);
  const Vec3 f_spring = k.force(spring_only, vt, CoulombTest::spring_only);
  EXPECT_NEAR(f_both.norm() / k.cap(), 1.0, 1e-12) << "spring + dashpot capped at mu F_n";
  EXPECT_NEAR(both.x() * k.st() / k.cap(), 1.0, 1e-9) << "spring reset to carry the limit";
  EXPECT_NEAR(f_spring.norm() / k.cap(), 1.5, 1e-9) << "LIGGGHTS: 0.5 spring + 1.0 dashpot, above mu F_n";
  EXPECT_NEAR(spring_only.x() * k.st() / k.cap(), 0.5, 1e-9) << "spring below the limit: not reset";
}

TEST(TangentialCoulomb, SpringOnlyDropsTheDashpotWhileSliding) {
  const TangentialCase k;
  // Spring at twice the limit along -x, the dashpot across it (along -y).
  const Vec3 vt(0, 0.3 * k.cap() / k.gamma(), 0);
  const Vec3 shear0 = Vec3(2.0 * k.cap() / k.st(), 0, 0) - vt * k.dt_s;
  Vec3 both = shear0, spring_only = shear0;
  const Vec3 f_spring = k.force(spring_only, vt, CoulombTest::spring_only);
  EXPECT_NEAR(f_spring.x() / -k.cap(), 1.0, 1e-12);
  EXPECT_EQ(f_spring.y(), 0.0) << "no dashpot while sliding";
  EXPECT_NEAR(spring_only.x() * k.st() / k.cap(), 1.0, 1e-12);
  const Vec3 f_both = k.force(both, vt, CoulombTest::spring_and_dashpot);
  EXPECT_NEAR(f_both.norm() / k.cap(), 1.0, 1e-12);
  EXPECT_LT(f_both.y(), 0.0) << "Scree's cap keeps the dashpot's direction in the sum";
}

TEST(HistoryProjection, KeepLengthRestoresTheSpringLiggghtsShortensIt) {
  const TangentialCase k;
  const double phi = 0.2;  // the normal has turned by phi about y since the spring was stored
  TangentialCase turned = k;
  turned.n = Vec3(std::sin(phi), 0, std::cos(phi));
  const Vec3 old(0.1 * k.cap() / k.st(), 0, 0);
  Vec3 kept = old, shortened = old;
  turned.force(kept, Vec3::Zero(), CoulombTest::spring_and_dashpot, HistoryFrame::rotate);
  turned.force(shortened, Vec3::Zero(), CoulombTest::spring_and_dashpot, HistoryFrame::liggghts);
  EXPECT_NEAR(kept.norm() / old.norm(), 1.0, 1e-12);
  EXPECT_NEAR(shortened.norm() / old.norm(), std::cos(phi), 1e-12);
  EXPECT_NEAR(kept.dot(turned.n), 0.0, 1e-12 * old.norm());
  EXPECT_NEAR(shortened.dot(turned.n), 0.0, 1e-12 * old.norm());
}

TEST(Integrator, VelocityVerletEvaluatesForcesWithTheHalfStepVelocity) {
  // A sphere in free fall with strong quadratic drag: the only velocity-dependent force. After
  // one step, v1 = v_half + (g + a_drag(v_eval)) dt/2 with v_half = v0 + a0 dt/2 and v_eval =
  // v_half (velocity Verlet, LIGGGHTS nve/sphere) or v0 + a0 dt (synchronised).
  const double r = 0.01, rho = 2650, dt = 1e-3;
  const Vec3 g(0, 0, -9.81), v0(0, 0, -5.0);
  SimulationSettings s;
  s.gravity_m_s2 = g;
  s.time_step_s = dt;
  s.air_drag = {1000.0, 0.47};  // dense "air" so that drag and gravity are comparable
  const double m = rho * 4.0 / 3.0 * kPi * r * r * r;
  auto accel = [&](const Vec3& v) -> Vec3 { return g + s.air_drag.force_n(r, v) / m; };
  // With no contact the implicit-damping predictor has no dashpot of its own (c = 0): it is the
  // synchronised prediction exactly.
  for (Integrator integrator :
       {Integrator::standard_verlet, Integrator::synchronized_verlet, Integrator::synchronized_implicit_damping}) {
    s.integrator = integrator;
    ParticleStore store;
    store.add(test::sphere(Vec3(0, 0, 1.0), r, rho, v0));
    // A soft material so that the long step is stable (no contact happens anyway).
    Simulation sim(s, {Material{"soft", 1e5, 0.25}}, test::uniform_interactions(1, {0.5, 0.0, 0.5}), std::move(store),
                   {});
    sim.step();
    const Vec3 a0 = accel(v0);
    const Vec3 v_half = v0 + 0.5 * dt * a0;
    const Vec3 v_eval = integrator == Integrator::standard_verlet ? v_half : Vec3(v0 + dt * a0);
    const Vec3 expected = v_half + 0.5 * dt * accel(v_eval);
    EXPECT_NEAR(sim.particles().velocity_m_s()[0].z(), expected.z(), 1e-12) << static_cast<int>(integrator);
    // The two schemes differ by far more than that tolerance here.
    const Vec3 other_eval = integrator == Integrator::standard_verlet ? Vec3(v0 + dt * a0) : v_half;
    EXPECT_GT(std::abs((v_half + 0.5 * dt * accel(other_eval)).z() - expected.z()), 1e-6);
  }
}

TEST(Integrator, SynchronisedDashpotsAreStableForHalfTheStepOfTheStandardScheme) {
  // docs/physics.md, "How far the step can go": for m x'' = -k x - gamma x' with strong damping
  // the synchronised scheme (dashpots see v* = v + a dt) is stable only for gamma dt / m < 1, the
  // standard one (dashpots see v(t + dt/2)) for gamma dt / m < 2. A sphere resting on a floor
  // under gravity, overdamped (e = 0.01: eta = 8.78), linearised about its static overlap d0:
  // k = S_n = 2 E* sqrt(R d0), gamma = eta sqrt(m S_n). Started 1 % deeper than d0, it must settle
  // at d0 for c = gamma dt / m = 0.7 with both schemes and for c = 1.4 with the standard one. With
  // the synchronised scheme at c = 1.4 the linear mode grows (its eigenvalue is below -1) until
  // the no-pull clamp holds it: the sphere then jumps by about 1 % of d0 every step, about a
  // wrong overlap, while its full-step velocity reads almost zero.
  const double r = 0.005, rho = 2650, youngs = 1e9, poisson = 0.25, e = 0.01;
  const double m = rho * 4.0 / 3.0 * kPi * r * r * r;
  const double e_star = youngs / (2.0 * (1.0 - poisson * poisson));  // sphere on a like rigid wall
  const double eta = hertz_damping_factor(e, DampingModel::exact_no_pull);
  const double rayleigh = rayleigh_time_s(r, rho, Material{"rock", youngs, poisson});
  struct End {
    double overlap_error = 0.0;  // |d - d0| / d0 at the end
    double largest_jump = 0.0;   // the largest |z(k+1) - z(k)| / d0 over the last steps
  };
  // A heavier load stiffens the contact (S_n grows as g^(1/3)): c = gamma dt / m grows at a dt
  // the Rayleigh limit still allows.
  auto settle = [&](Integrator integrator, double c, double gravity = 57.0) {
    // Hertz: m g = 4/3 E* sqrt(R) d0^1.5.
    const double d0 = std::pow(3.0 * m * gravity / (4.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
    const double stiffness = 2.0 * e_star * std::sqrt(r * d0);
    const double gamma_per_kg = eta * std::sqrt(m * stiffness) / m;
    SimulationSettings s;
    s.gravity_m_s2 = Vec3(0, 0, -gravity);
    s.integrator = integrator;
    s.time_step_s = c / gamma_per_kg;
    EXPECT_LE(s.time_step_s, kMaxRayleighFraction * rayleigh);
    ParticleStore store;
    store.add(test::sphere(Vec3(0, 0, r - 1.01 * d0), r, rho));
    Simulation sim(s, {Material{"rock", youngs, poisson}}, test::uniform_interactions(1, {0.0, 0.0, e}),
                   std::move(store), {test::floor_wall()});
    sim.run_steps(20000);  // 0.2-0.4 s: hundreds of decay times of the slow overdamped mode
    End end;
    double z = sim.particles().position_m()[0].z();
    for (int k = 0; k < 100; ++k) {
      sim.step();
      const double next = sim.particles().position_m()[0].z();
      end.largest_jump = std::max(end.largest_jump, std::abs(next - z) / d0);
      z = next;
    }
    end.overlap_error = std::abs((r - z) - d0) / d0;
    return end;
  };
  for (const auto& [integrator, c] : {std::pair{Integrator::standard_verlet, 0.7},
                                      {Integrator::synchronized_verlet, 0.7},
                                      {Integrator::standard_verlet, 1.4}}) {
    const End end = settle(integrator, c);
    EXPECT_LT(end.overlap_error, 1e-6) << static_cast<int>(integrator) << " c " << c;
    EXPECT_LT(end.largest_jump, 1e-9) << static_cast<int>(integrator) << " c " << c;
  }
  const End chatter = settle(Integrator::synchronized_verlet, 1.4);
  EXPECT_GT(chatter.overlap_error, 0.1);
  EXPECT_GT(chatter.largest_jump, 1e-3);
  // The implicit-damping predictor (simulation.hpp) settles this sphere far beyond both limits:
  // against a fixed partner its own dashpot is the whole dashpot, taken by backward Euler.
  for (const auto& [c, gravity] : {std::pair{1.4, 57.0}, {2.5, 57.0 * 30.0}}) {
    const End end = settle(Integrator::synchronized_implicit_damping, c, gravity);
    EXPECT_LT(end.overlap_error, 1e-6) << "c " << c;
    EXPECT_LT(end.largest_jump, 1e-9) << "c " << c;
  }
  // At that load and c the standard scheme is past its own limit of 2.
  EXPECT_GT(settle(Integrator::standard_verlet, 2.5, 57.0 * 30.0).largest_jump, 1e-3);
}

}  // namespace
}  // namespace scree
