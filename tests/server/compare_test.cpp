#include <gtest/gtest.h>

#include "api/compare.hpp"

namespace scree::server {
namespace {

TEST(Compare, InterpolatesLinearlyAndClampsOutside) {
  const std::vector<double> xs = {0.0, 1.0, 3.0}, ys = {0.0, 50.0, 100.0};
  EXPECT_DOUBLE_EQ(interpolate_clamped(xs, ys, 0.5), 25.0);
  EXPECT_DOUBLE_EQ(interpolate_clamped(xs, ys, 2.0), 75.0);
  EXPECT_DOUBLE_EQ(interpolate_clamped(xs, ys, -1.0), 0.0);
  EXPECT_DOUBLE_EQ(interpolate_clamped(xs, ys, 9.0), 100.0);
}

TEST(Compare, IdenticalCurvesHaveNoGap) {
  const std::vector<double> x = {0.0, 0.1, 0.2, 0.3}, y = {10.0, 40.0, 90.0, 100.0};
  const CurveGap g = curve_gap(x, y, x, y);
  EXPECT_DOUBLE_EQ(g.rmse_percent, 0.0);
  EXPECT_DOUBLE_EQ(g.l1_m, 0.0);
}

TEST(Compare, ShiftedStepGivesTheShiftAsWasserstein) {
  // Two deposits, all mass in one narrow heap, 0.2 m apart: the cumulative curves differ by
  // 100 % over 0.2 m, so the earth mover's distance is 0.2 m.
  std::vector<double> x, sim, exp;
  for (int i = 0; i <= 100; ++i) {
    const double xi = 0.01 * i;  // m
    x.push_back(xi);
    sim.push_back(xi >= 0.3 - 1e-12 ? 100.0 : 0.0);
    exp.push_back(xi >= 0.5 - 1e-12 ? 100.0 : 0.0);
  }
  const CurveGap g = curve_gap(x, sim, x, exp);
  EXPECT_NEAR(g.l1_m, 0.2, 0.011);  // trapezoid rule: within one grid step
  // 20 of 101 points differ by 100 %: RMSE = 100 * sqrt(20/101).
  EXPECT_NEAR(g.rmse_percent, 100.0 * std::sqrt(20.0 / 101.0), 1e-9);
}

TEST(Compare, ResultAgainstExperimentUsesRightEdgesAndRunout) {
  const nlohmann::json result = {
      {"deposit",
       {{"bin_edges_m", {0.0, 0.1, 0.2}}, {"cumulative_percent", {{"all", {50.0, 100.0}}, {"large", {0.0, 100.0}}}}}},
      {"runout", {{"front_x_m", 0.25}}}};
  const nlohmann::json experiment = {
      {"deposit", {{"x_m", {0.1, 0.2}}, {"cumulative_percent", {{"all", {50.0, 100.0}}, {"large", {20.0, 100.0}}}}}},
      {"runout_m", 0.2},
      {"repeats", {{{"x_m", {0.1, 0.2}}, {"cumulative_percent", {{"all", {40.0, 100.0}}}}}}}};
  const nlohmann::json c = compare_result(result, experiment);
  EXPECT_DOUBLE_EQ(c["curves"]["all"]["rmse_percent"].get<double>(), 0.0);
  // large: differences 20 and 0 -> RMSE sqrt(200); L1 = 0.5*(0.2+0)*0.1 m.
  EXPECT_NEAR(c["curves"]["large"]["rmse_percent"].get<double>(), std::sqrt(200.0), 1e-12);
  EXPECT_NEAR(c["curves"]["large"]["l1_m"].get<double>(), 0.01, 1e-12);
  EXPECT_NEAR(c["runout"]["error_m"].get<double>(), 0.05, 1e-12);
  ASSERT_EQ(c["repeats"].size(), 1u);
  EXPECT_NEAR(c["repeats"][0]["curves"]["all"]["rmse_percent"].get<double>(), std::sqrt(50.0), 1e-12);
}

}  // namespace
}  // namespace scree::server
