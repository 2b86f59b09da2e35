// Cohesion (sjkr, LIGGGHTS 3.8 `cohesion sjkr`) and quadratic air drag against analytic answers:
//  - a cohesive sphere resting on a plane settles at the overlap where the Hertz force balances
//    weight plus cohesion, (4/3) E* sqrt(r) d^(3/2) = m g + k pi (2 r d - d^2);
//  - two cohesive spheres without gravity pull each other to (4/3) E* sqrt(R*) d^(3/2) = k A(d),
//    A the intersection-circle area of the undeformed spheres;
//  - a sphere falling in still air with F = -1/2 rho C_d pi r^2 |v| v follows
//    v(t) = v_t tanh(g t / v_t), v_t = sqrt(2 m g / (rho C_d pi r^2)) (Crowe et al., Engineering
//    Fluid Mechanics, sec. 11.2).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "../engine/test_scene.hpp"

namespace scree {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;
const Material kSoft{"soft", 1e7, 0.25};

double effective_modulus_pa(const Material& m) {
  return m.youngs_modulus_pa / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
}

// Root of f on [lo, hi] by bisection (f(lo) < 0 < f(hi)).
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(CohesionSjkr, SphereOnPlaneSettlesAtTheCohesiveEquilibriumOverlap) {
  const double r = 0.01, rho = 2650.0, k = 1e5;
  InteractionParameters ip{0.5, 0.0, 0.2};
  ip.cohesion_energy_density_j_m3 = k;
  ParticleStore store;
  store.add(test::sphere(Vec3(0, 0, r * (1.0 - 1e-6)), r, rho));
  Simulation sim(SimulationSettings{}, {kSoft}, test::uniform_interactions(1, ip), std::move(store),
                 {test::floor_wall()});
  sim.run_until(0.5);
  const double m = rho * 4.0 / 3.0 * kPi * r * r * r;
  const double stiffness = 4.0 / 3.0 * effective_modulus_pa(kSoft) * std::sqrt(r);
  const double expected = bisect(
      [&](double d) { return stiffness * std::pow(d, 1.5) - m * kG - k * kPi * (2 * r * d - d * d); }, 1e-9, 0.5 * r);
  const double without_cohesion = std::pow(m * kG / stiffness, 2.0 / 3.0);
  const double overlap = r - sim.particles().position_m()[0].z();
  EXPECT_NEAR(overlap, expected, 0.01 * expected);
  EXPECT_GT(overlap, 1.5 * without_cohesion) << "cohesion must pull the sphere deeper";
}

TEST(CohesionSjkr, TwoSpheresPullEachOtherToTheBalanceOfHertzAndCohesion) {
  const double r = 0.01, rho = 2650.0, k = 2e5;
  InteractionParameters ip{0.5, 0.0, 0.2};
  ip.cohesion_energy_density_j_m3 = k;
  SimulationSettings s;
  s.gravity_m_s2 = Vec3::Zero();
  ParticleStore store;
  store.add(test::sphere(Vec3(-r * (1.0 - 1e-6), 0, 0), r, rho));
  store.add(test::sphere(Vec3(r * (1.0 - 1e-6), 0, 0), r, rho));
  Simulation sim(s, {kSoft}, test::uniform_interactions(1, ip), std::move(store), {});
  sim.run_until(0.5);
  const double r_eff = 0.5 * r;
  // The wall of the test above has the same material, so E* is the same here.
  const double stiffness = 4.0 / 3.0 * effective_modulus_pa(kSoft) * std::sqrt(r_eff);
  const auto area = [&](double d) { return kPi * (r * r - (r - 0.5 * d) * (r - 0.5 * d)); };
  const double expected = bisect([&](double d) { return stiffness * std::pow(d, 1.5) - k * area(d); }, 1e-9, r);
  const auto x = sim.particles().position_m();
  const double overlap = 2 * r - (x[1] - x[0]).norm();
  EXPECT_NEAR(overlap, expected, 0.01 * expected);
  EXPECT_GT(overlap, 1e-4 * r);
}

TEST(AirDrag, FallingSphereFollowsTheTanhLawToTerminalSpeed) {
  const double r = 0.005, rho = 2650.0;
  SimulationSettings s;
  s.air_drag = {100.0, 0.47};  // a dense fictitious gas: terminal speed reached within a second
  s.time_step_s = 1e-5;
  ParticleStore store;
  store.add(test::sphere(Vec3(0, 0, 100.0), r, rho));
  Simulation sim(s, {kSoft}, test::uniform_interactions(1, InteractionParameters{}), std::move(store), {});
  const double m = rho * 4.0 / 3.0 * kPi * r * r * r;
  const double v_t =
      std::sqrt(2.0 * m * kG / (s.air_drag.air_density_kg_m3 * s.air_drag.drag_coefficient * kPi * r * r));
  for (double t : {0.1, 0.3, 1.0}) {
    sim.run_until(t);
    const double v = -sim.particles().velocity_m_s()[0].z();
    EXPECT_NEAR(v, v_t * std::tanh(kG * sim.time_s() / v_t), 1e-3 * v_t) << "t = " << t;
  }
}

TEST(AirDrag, RejectsNegativeDensity) {
  SimulationSettings s;
  s.air_drag.air_density_kg_m3 = -1.0;
  const FieldErrors errors = s.validate();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/air_drag/air_density_kg_m3");
}

}  // namespace
}  // namespace scree
