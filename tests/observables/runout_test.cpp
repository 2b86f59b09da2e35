#include "observables/runout.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "observables/front_position.hpp"
#include "synthetic_grains.hpp"

namespace scree {
namespace {

using testing::SyntheticGrains;

// n equal grains at x = (k + 1/2)/n on [0, 1], in a shuffled order.
SyntheticGrains uniform_line(std::size_t n, double radius_m, std::uint64_t seed) {
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = k;
  Rng rng(seed);
  for (std::size_t k = n; k > 1; --k) std::swap(order[k - 1], order[rng.next_u64() % k]);
  SyntheticGrains g;
  for (const std::size_t k : order)
    g.add((static_cast<double>(k) + 0.5) / static_cast<double>(n), radius_m, 0.01, radius_m);
  return g;
}

TEST(Runout, QuantilesOfUniformGrainsOnTheUnitInterval) {
  const auto g = uniform_line(1000, 0.0004, 5);
  const auto r = runout(g.sample());
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->x95_m, 0.95, 1e-9);
  EXPECT_NEAR(r->x99_m, 0.99, 1e-9);
  EXPECT_NEAR(r->front_x_m, 0.9995, 1e-12);  // spacing 1 mm < tolerance 1.6 mm: all connected
  EXPECT_EQ(r->isolated_grains, 0u);
  EXPECT_DOUBLE_EQ(r->isolated_mass_kg, 0.0);
  EXPECT_NEAR(r->gap_tolerance_m, 4 * 0.0004, 1e-15);
}

TEST(Runout, QuantilesInterpolateBetweenUnequalGrains) {
  // Grain midpoints at cumulative fractions 0.1 (x = 0) and 0.6 (x = 1): 95 % lies beyond the
  // last midpoint, 35 % halfway between the two.
  SyntheticGrains g;
  g.add(1.0, 0.01, 0.8, 0.01);
  g.add(0.0, 0.01, 0.2, 0.01);
  MassAlongX grains = sort_mass_along_x(g.sample());
  EXPECT_DOUBLE_EQ(mass_quantile_x_m(grains, 0.35), 0.5);
  EXPECT_DOUBLE_EQ(mass_quantile_x_m(grains, 0.95), 1.0);
  EXPECT_DOUBLE_EQ(mass_quantile_x_m(grains, 0.05), 0.0);
}

TEST(Runout, FrontIgnoresAnIsolatedGrainBeyondAGap) {
  auto g = uniform_line(500, 0.002, 9);  // spacing 2 mm, tolerance 8 mm
  g.add(1.5, 0.002, 0.03, 0.002);        // runaway grain 0.5 m ahead
  const auto r = runout(g.sample());
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->front_x_m, 0.999, 1e-12);
  EXPECT_EQ(r->isolated_grains, 1u);
  EXPECT_DOUBLE_EQ(r->isolated_mass_kg, 0.03);
  EXPECT_EQ(front_position(g.sample()), r->front_x_m);
  // The quantiles see the runaway grain's mass but not its position alone.
  EXPECT_LT(r->x95_m, 1.0);
}

TEST(Runout, GapWithinTheToleranceStaysConnected) {
  auto g = uniform_line(100, 0.003, 1);  // spacing 1 cm, tolerance 1.2 cm
  g.add(1.05, 0.003, 0.01, 0.003);       // 5.5 cm beyond the last grain
  EXPECT_NEAR(*front_position(g.sample()), 0.995, 1e-12);
  EXPECT_NEAR(*front_position(g.sample(), 0.06), 1.05, 1e-12);
  EXPECT_NEAR(*front_position(g.sample(), 0.05), 0.995, 1e-12);
}

TEST(Runout, UpstreamStragglersDoNotMoveTheFront) {
  auto g = uniform_line(100, 0.003, 2);
  g.add(-3.0, 0.003, 0.01, 0.003);
  const auto f = find_front(g.sample());
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR(f->front_x_m, 0.995, 1e-12);
  EXPECT_EQ(f->isolated_grains, 0u);
}

TEST(Runout, EmptySampleHasNoRunout) {
  SyntheticGrains g;
  EXPECT_FALSE(runout(g.sample()).has_value());
  EXPECT_FALSE(front_position(g.sample()).has_value());
}

}  // namespace
}  // namespace scree
