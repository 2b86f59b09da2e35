#include "observables/deposit_profile.hpp"

#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "synthetic_grains.hpp"

namespace scree {
namespace {

using testing::SyntheticGrains;

SyntheticGrains random_two_species(std::uint64_t seed, std::size_t n) {
  Rng rng(seed);
  SyntheticGrains g;
  for (std::size_t k = 0; k < n; ++k) {
    const auto s = static_cast<std::uint16_t>(rng.uniform01() < 0.4 ? 0 : 1);
    const double r = s == 0 ? rng.uniform(0.02, 0.03) : rng.uniform(0.005, 0.01);
    g.add(rng.uniform(-1.3, 2.7), rng.uniform(0.0, 0.1), 2650.0 * 4.18879 * r * r * r, r, s);
  }
  return g;
}

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

TEST(DepositProfile, ConservesMassInTheBins) {
  const auto g = random_two_species(7, 300);
  const auto p = deposit_profile(g.sample());
  ASSERT_EQ(p.bin_edges_m.size(), p.bins() + 1);
  const double total = sum(g.mass_kg);
  EXPECT_NEAR(sum(p.mass_all_kg), total, 1e-12 * total);
  for (std::uint16_t s = 0; s < 2; ++s) {
    double species_total = 0.0;
    for (std::size_t k = 0; k < g.mass_kg.size(); ++k)
      if (g.species[k] == s) species_total += g.mass_kg[k];
    EXPECT_NEAR(sum(p.mass_species_kg[s]), species_total, 1e-12 * total);
  }
  for (std::size_t b = 0; b < p.bins(); ++b)
    EXPECT_NEAR(p.mass_all_kg[b], p.mass_species_kg[0][b] + p.mass_species_kg[1][b], 1e-12 * total);
  EXPECT_EQ(p.mass_upstream_kg, 0.0);
  EXPECT_EQ(p.mass_downstream_kg, 0.0);
}

TEST(DepositProfile, CumulativeCurvesAreMonotoneAndEndAtExactly100) {
  const auto g = random_two_species(11, 300);
  const auto p = deposit_profile(g.sample());
  const std::vector<const std::vector<double>*> curves{&p.cumulative_all_percent, &p.cumulative_species_percent[0],
                                                       &p.cumulative_species_percent[1]};
  for (const auto* curve : curves) {
    ASSERT_EQ(curve->size(), p.bins());
    for (std::size_t b = 1; b < curve->size(); ++b) EXPECT_GE((*curve)[b], (*curve)[b - 1]);
    EXPECT_GE(curve->front(), 0.0);
    EXPECT_EQ(curve->back(), 100.0);
  }
}

TEST(DepositProfile, EdgesAreMultiplesOfTheWidthEnclosingAllGrains) {
  const auto g = random_two_species(3, 100);
  const auto p = deposit_profile(g.sample(), 0.2);
  for (const double e : p.bin_edges_m) EXPECT_NEAR(e / 0.2, std::round(e / 0.2), 1e-9);
  for (std::size_t b = 1; b < p.bin_edges_m.size(); ++b)
    EXPECT_NEAR(p.bin_edges_m[b] - p.bin_edges_m[b - 1], 0.2, 1e-12);
  for (const double x : g.x_m) {
    EXPECT_GE(x, p.bin_edges_m.front());
    EXPECT_LE(x, p.bin_edges_m.back());
  }
  EXPECT_GT(p.bin_edges_m.front() + 0.2, *std::min_element(g.x_m.begin(), g.x_m.end()));
  EXPECT_LT(p.bin_edges_m.back() - 0.2, *std::max_element(g.x_m.begin(), g.x_m.end()));
}

TEST(DepositProfile, KnownSmallCase) {
  SyntheticGrains g;
  g.add(0.05, 0.01, 1.0, 0.01, 0);
  g.add(0.15, 0.01, 1.0, 0.01, 1);
  g.add(0.25, 0.01, 2.0, 0.01, 1);
  const auto p = deposit_profile(g.sample());
  ASSERT_EQ(p.bins(), 2u);
  EXPECT_NEAR(p.bin_edges_m[0], 0.0, 1e-15);
  EXPECT_NEAR(p.bin_edges_m[2], 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(p.mass_all_kg[0], 2.0);
  EXPECT_DOUBLE_EQ(p.mass_all_kg[1], 2.0);
  EXPECT_DOUBLE_EQ(p.cumulative_all_percent[0], 50.0);
  EXPECT_DOUBLE_EQ(p.cumulative_species_percent[0][0], 100.0);
  EXPECT_DOUBLE_EQ(p.cumulative_species_percent[1][0], 100.0 / 3.0);
  EXPECT_DOUBLE_EQ(p.cumulative_species_percent[1][1], 100.0);
}

TEST(DepositProfile, SpeciesWithoutMassHasNoCurve) {
  SyntheticGrains g;
  g.species_names = {"large", "small", "unused"};
  g.add(0.1, 0.01, 1.0, 0.01, 0);
  g.add(0.3, 0.01, 1.0, 0.01, 1);
  const auto p = deposit_profile(g.sample());
  ASSERT_EQ(p.mass_species_kg.size(), 3u);
  EXPECT_EQ(sum(p.mass_species_kg[2]), 0.0);
  EXPECT_EQ(p.mass_species_kg[2].size(), p.bins());
  EXPECT_TRUE(p.cumulative_species_percent[2].empty());
  EXPECT_EQ(p.cumulative_species_percent[1].back(), 100.0);
}

TEST(DepositProfile, MeasurementGridCountsMassOutsideIt) {
  SyntheticGrains g;
  g.add(-0.5, 0.01, 1.0, 0.01, 0);  // upstream of the grid
  g.add(0.1, 0.01, 1.0, 0.01, 0);
  g.add(0.5, 0.01, 1.0, 0.01, 1);
  g.add(1.5, 0.01, 1.0, 0.01, 1);  // downstream of the grid
  const std::vector<double> edges{0.0, 0.2, 0.4, 0.6, 0.8, 1.0};
  const auto p = deposit_profile(g.sample(), std::span<const double>(edges));
  ASSERT_EQ(p.bins(), 5u);
  EXPECT_EQ(p.bin_edges_m, edges);
  EXPECT_DOUBLE_EQ(p.mass_upstream_kg, 1.0);
  EXPECT_DOUBLE_EQ(p.mass_downstream_kg, 1.0);
  EXPECT_DOUBLE_EQ(p.cumulative_all_percent[0], 50.0);  // upstream grain + the one at 0.1
  EXPECT_DOUBLE_EQ(p.cumulative_all_percent[4], 75.0);  // the grain at 1.5 is beyond the grid
  EXPECT_DOUBLE_EQ(p.cumulative_species_percent[1][2], 50.0);
}

TEST(DepositProfile, EmptySampleHasNoBins) {
  SyntheticGrains g;
  const auto p = deposit_profile(g.sample());
  EXPECT_EQ(p.bins(), 0u);
  EXPECT_TRUE(p.bin_edges_m.empty());
  EXPECT_TRUE(p.cumulative_all_percent.empty());
  EXPECT_EQ(p.mass_species_kg.size(), 2u);
}

}  // namespace
}  // namespace scree
