// Large size ratios with static friction (Vyas et al. 2024, arXiv:2410.14798): a small grain
// rolls without slipping over a large fixed sphere (size ratio 6). Rigid-body theory for rolling
// on a sphere of radius R: with c = R + r the centre's path radius and theta the polar angle,
//   (7/5) c theta'' = g sin(theta)   =>   c theta'^2 = (10/7) g (cos theta0 - cos theta),
// valid while friction holds: f/N = (2/7) sin / (17/7 cos - 10/7 cos0) < mu (the grain leaves
// the surface only near cos(theta) = 10/17).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/test_scene.hpp"

namespace scree {
namespace {

constexpr double kG = 9.81;

// Time to roll from theta0 to theta1 (rest at theta0): t = int dtheta / theta'.
double rolling_time_s(double c, double theta0, double theta1) {
  const int n = 200000;
  double t = 0.0;
  for (int k = 0; k < n; ++k) {
    const double th = theta0 + (theta1 - theta0) * (k + 0.5) / n;
    t += (theta1 - theta0) / n / std::sqrt(10.0 / 7.0 * kG * (std::cos(theta0) - std::cos(th)) / c);
  }
  return t;
}

double simulated_time_to_angle(Integrator integrator, double rayleigh_fraction, double ratio, double theta1) {
  const double r = 0.002, R = ratio * r, theta0 = 0.05;
  const double c = R + r;
  ParticleStore store;
  ParticleInit big = test::sphere(Vec3::Zero(), R, 2650);
  big.fixed = true;
  store.add(big);
  // Start at the static overlap along the normal.
  store.add(test::sphere(Vec3(c * std::sin(theta0), 0, c * std::cos(theta0)) * (1.0 - 2e-5), r, 2650));
  SimulationSettings s;
  s.integrator = integrator;
  s.rayleigh_fraction = rayleigh_fraction;
  Simulation sim(s, {Material{"rock", 1e9, 0.25}}, test::uniform_interactions(1, {0.5, 0.0, 0.5}), std::move(store),
                 {});
  while (sim.time_s() < 2.0) {
    sim.step();
    const Vec3 p = sim.particles().position_m()[0];
    if (std::atan2(p.x(), p.z()) >= theta1) return sim.time_s();
  }
  return 1e9;
}

TEST(SizeRatio, SmallGrainRollsOverLargeSphereAsRigidBodyTheory) {
  const double theta1 = 0.5;  // 29 degrees: friction needed f/N = 0.18 < mu = 0.5
  for (double ratio : {1.0, 3.0, 6.0}) {
    const double R = ratio * 0.002, c = R + 0.002;
    const double expected = rolling_time_s(c, 0.05, theta1);
    const double got = simulated_time_to_angle(Integrator::synchronized_verlet, 0.2, ratio, theta1);
    EXPECT_NEAR(got / expected, 1.0, 0.02) << "size ratio " << ratio;
  }
}

// The same with the job spec's default scheme and step: the implicit-damping predictor at 0.3 of
// the Rayleigh time keeps the synchronised scheme's rolling (its v* equals the synchronised one's
// to O(dt^2)).
TEST(SizeRatio, SmallGrainRollsOverLargeSphereWithTheImplicitDampingPredictor) {
  const double theta1 = 0.5;
  for (double ratio : {1.0, 3.0, 6.0}) {
    const double R = ratio * 0.002, c = R + 0.002;
    const double expected = rolling_time_s(c, 0.05, theta1);
    const double got = simulated_time_to_angle(Integrator::synchronized_implicit_damping, 0.3, ratio, theta1);
    EXPECT_NEAR(got / expected, 1.0, 0.02) << "size ratio " << ratio;
  }
}

}  // namespace
}  // namespace scree
