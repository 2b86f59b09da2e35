// Tangential and rolling behaviour against rigid-body theory:
//  - Chung & Ooi (2011) test 4, oblique impact on a plane: in gross sliding
//    v_t' = v_t - mu (1 + e) v_n and omega' = 5 mu (1 + e) v_n / (2 R);
//  - a sphere on an incline rolls without slip, a = (5/7) g sin(theta), iff tan(theta) <= (7/2) mu,
//    and slides with a = g (sin(theta) - mu cos(theta)) otherwise;
//  - rolling resistance mu_r decelerates a rolling sphere at (5/7) mu_r g, so it stops after
//    7 v0^2 / (10 mu_r g); with epsd or epsd2 a sphere stays at rest on a slope iff
//    tan(theta) <= mu_r (the spring's cap mu_r R |F_n| balances m g sin(theta) R with
//    F_n = m g cos(theta)); epsd2's spring is ~14x stiffer than epsd's, the cap the same.
#include <gtest/gtest.h>

#include <cmath>

#include "../engine/test_scene.hpp"

namespace scree {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;

const Material kRock{"rock", 1e9, 0.25};

struct Oblique {
  double vt_after, spin_after, vn_after;
};

Oblique oblique_impact(double vn, double vt, double mu, double e, double r) {
  InteractionParameters ip{mu, 0.0, e};
  ParticleStore store;
  store.add(test::sphere(Vec3(0, 0, r * 1.0001), r, 2650, Vec3(vt, 0, -vn)));
  SimulationSettings s;
  s.gravity_m_s2 = Vec3::Zero();
  s.time_step_s = 1e-7;
  Simulation sim(s, {kRock}, test::uniform_interactions(1, ip), std::move(store), {test::floor_wall()});
  bool touched = false;
  for (int k = 0; k < 1'000'000; ++k) {
    sim.step();
    const bool touching = sim.diagnostics().contacts_moving_wall > 0;
    if (touching) touched = true;
    if (touched && !touching) break;
  }
  const auto v = sim.particles().velocity_m_s()[0];
  const auto w = sim.particles().angular_velocity_rad_s()[0];
  return {v.x(), w.y(), v.z()};
}

TEST(ChungOoiTest4, ObliqueImpactInGrossSlidingMatchesRigidBodyTheory) {
  const double mu = 0.3, e = 0.5, r = 0.01, vn = 1.0;
  const double threshold = 3.5 * mu * (1 + e);  // vt / vn above which the contact slides throughout
  for (double ratio : {1.5, 2.5, 4.0}) {
    const double vt = ratio * threshold * vn;
    const Oblique o = oblique_impact(vn, vt, mu, e, r);
    EXPECT_NEAR(o.vn_after / vn, e, 0.02 * e);
    EXPECT_NEAR(o.vt_after, vt - mu * (1 + e) * vn, 0.01 * vt) << "ratio " << ratio;
    // A sphere sliding in +x on a floor below it gains spin about +y.
    EXPECT_NEAR(o.spin_after, 5 * mu * (1 + e) * vn / (2 * r), 0.01 * 5 * mu * (1 + e) * vn / (2 * r));
  }
}

TEST(ChungOoiTest4, SmallIncidenceAnglesStickAndRollAway) {
  // Below the sliding threshold, friction does not saturate for the whole impact: the sphere
  // leaves with less tangential speed loss than sliding would give, close to the rolling state
  // omega R = v_t'  (rigid-body sticking gives v_t' = 5/7 v_t; tangential compliance makes the
  // contact point's rebound velocity oscillate around zero - Maw, Barber & Fawcett 1976).
  const double mu = 0.3, e = 0.5, r = 0.01, vn = 1.0;
  const double threshold = 3.5 * mu * (1 + e);
  for (double ratio : {0.2, 0.5}) {
    const double vt = ratio * threshold * vn;
    const Oblique o = oblique_impact(vn, vt, mu, e, r);
    EXPECT_GT(o.vt_after, vt - mu * (1 + e) * vn) << "sticking loses less than sliding";
    EXPECT_NEAR(o.vt_after / vt, 5.0 / 7.0, 0.15) << "ratio " << ratio;
    EXPECT_NEAR(o.spin_after * r / vt, 5.0 / 7.0, 0.15) << "ratio " << ratio;
    EXPECT_LT(o.spin_after, 5 * mu * (1 + e) * vn / (2 * r));
  }
}

// A sphere on an inclined plane: gravity tilted instead of the plane.
Vec3 tilted_gravity(double theta) { return Vec3(kG * std::sin(theta), 0, -kG * std::cos(theta)); }

double incline_acceleration(double theta, double mu, RollingModel rolling, double mu_r, double duration_s,
                            double* final_speed = nullptr, Integrator integrator = Integrator::synchronized_verlet) {
  const double r = 0.01;
  InteractionParameters ip{mu, mu_r, 0.3};
  ParticleStore store;
  // Start at the static overlap so the sphere does not bounce: d = (3 m g cos / (4 E* sqrt R))^(2/3).
  const double m = 2650 * 4.0 / 3.0 * kPi * r * r * r;
  const double es = 1.0 / (2 * (1 - 0.25 * 0.25) / 1e9);
  const double d = std::pow(3 * m * kG * std::cos(theta) / (4 * es * std::sqrt(r)), 2.0 / 3.0);
  store.add(test::sphere(Vec3(0, 0, r - d), r, 2650));
  SimulationSettings s;
  s.gravity_m_s2 = tilted_gravity(theta);
  s.rolling_model = rolling;
  s.integrator = integrator;
  Simulation sim(s, {kRock}, test::uniform_interactions(1, ip), std::move(store), {test::floor_wall(50.0)});
  sim.run_until(0.05);  // let the contact settle
  const double x0 = sim.particles().position_m()[0].x(), v0 = sim.particles().velocity_m_s()[0].x();
  const double t0 = sim.time_s();
  sim.run_until(t0 + duration_s);
  const double t = sim.time_s() - t0;
  const double x1 = sim.particles().position_m()[0].x();
  if (final_speed) *final_speed = sim.particles().velocity_m_s()[0].x();
  return 2.0 * (x1 - x0 - v0 * t) / (t * t);  // constant-acceleration fit
}

TEST(Incline, RollsWithoutSlipBelowThresholdAndSlidesAbove) {
  const double mu = 0.2;
  const double critical = std::atan(3.5 * mu);  // 35 degrees
  for (double theta : {0.5 * critical, 0.9 * critical}) {
    const double a = incline_acceleration(theta, mu, RollingModel::none, 0.0, 0.3);
    EXPECT_NEAR(a / (5.0 / 7.0 * kG * std::sin(theta)), 1.0, 0.01) << "rolling at " << theta;
  }
  for (double theta : {1.1 * critical, 1.4 * critical}) {
    const double a = incline_acceleration(theta, mu, RollingModel::none, 0.0, 0.3);
    EXPECT_NEAR(a / (kG * (std::sin(theta) - mu * std::cos(theta))), 1.0, 0.01) << "sliding at " << theta;
  }
}

double rolling_stop_distance(RollingModel model, double mu_r, double v0) {
  const double r = 0.01;
  InteractionParameters ip{0.5, mu_r, 0.3};
  const double m = 2650 * 4.0 / 3.0 * kPi * r * r * r;
  const double es = 1.0 / (2 * (1 - 0.25 * 0.25) / 1e9);
  const double d = std::pow(3 * m * kG / (4 * es * std::sqrt(r)), 2.0 / 3.0);
  ParticleStore store;
  ParticleInit p = test::sphere(Vec3(0, 0, r - d), r, 2650, Vec3(v0, 0, 0));
  p.angular_velocity_rad_s = Vec3(0, v0 / r, 0);  // rolling without slip in +x
  store.add(p);
  SimulationSettings s;
  s.rolling_model = model;
  Simulation sim(s, {kRock}, test::uniform_interactions(1, ip), std::move(store), {test::floor_wall(50.0)});
  const double stop_time = v0 / (5.0 / 7.0 * mu_r * kG);
  sim.run_until(1.5 * stop_time);
  return sim.particles().position_m()[0].x();
}

TEST(RollingResistance, StopsRollingSphereAtPredictedDistance) {
  const double mu_r = 0.1, v0 = 0.5;
  const double expected = 7.0 * v0 * v0 / (10.0 * mu_r * kG);
  EXPECT_NEAR(rolling_stop_distance(RollingModel::cdt, mu_r, v0) / expected, 1.0, 0.02);
  EXPECT_NEAR(rolling_stop_distance(RollingModel::epsd, mu_r, v0) / expected, 1.0, 0.02);
  EXPECT_NEAR(rolling_stop_distance(RollingModel::epsd2, mu_r, v0) / expected, 1.0, 0.02);
  // Without rolling resistance it keeps rolling well past that distance.
  EXPECT_GT(rolling_stop_distance(RollingModel::none, mu_r, v0), 1.4 * expected);
}

TEST(RollingResistance, Epsd2HoldsSphereOnSlopeIffTanThetaBelowMuR) {
  const double mu_r = 0.2, mu = 0.8;
  for (RollingModel model : {RollingModel::epsd, RollingModel::epsd2}) {
    double speed = 0.0;
    incline_acceleration(std::atan(0.8 * mu_r), mu, model, mu_r, 0.5, &speed);
    EXPECT_LT(std::abs(speed), 1e-3) << "rests below tan(theta) = mu_r, model " << static_cast<int>(model);
    incline_acceleration(std::atan(1.3 * mu_r), mu, model, mu_r, 0.5, &speed);
    EXPECT_GT(speed, 0.1) << "rolls above tan(theta) = mu_r, model " << static_cast<int>(model);
  }
}

}  // namespace
}  // namespace scree
