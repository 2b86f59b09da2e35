#include "observables/segregation_index.hpp"

#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "synthetic_grains.hpp"

namespace scree {
namespace {

using testing::SyntheticGrains;

constexpr std::uint16_t kLarge = 0, kSmall = 1;
constexpr double kBinWidthM = 0.5;

// Fills [z_lo, z_hi] of the bin [x0, x0 + w) with n grains of one species, one per height
// stratum (jittered in height and x), all of mass m. Radius small against the layer.
void fill_layer(SyntheticGrains& g, Rng& rng, std::uint16_t species, double x0, double z_lo, double z_hi, std::size_t n,
                double mass_kg, double radius_m) {
  const double dz = (z_hi - z_lo) / static_cast<double>(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double z = z_lo + (static_cast<double>(j) + rng.uniform(0.25, 0.75)) * dz;
    g.add(x0 + rng.uniform(0.01, kBinWidthM - 0.01), z, mass_kg, radius_m, species);
  }
}

TEST(SegregationIndex, SingleSpeciesGivesNoAlpha) {
  SyntheticGrains g;
  g.species_names = {"small"};
  Rng rng(1);
  fill_layer(g, rng, 0, 0.0, 0.0, 0.1, 100, 0.01, 0.001);
  EXPECT_FALSE(segregation_index(g.sample(), 0, 0).has_value());
  EXPECT_FALSE(segregation_index(g.sample(), 0, 1).has_value());  // species 1 does not exist
}

TEST(SegregationIndex, TwoSpeciesNeverInTheSameBinGiveNoAlpha) {
  SyntheticGrains g;
  Rng rng(2);
  fill_layer(g, rng, kLarge, 0.0, 0.0, 0.1, 50, 0.05, 0.001);
  fill_layer(g, rng, kSmall, 1.0, 0.0, 0.1, 50, 0.01, 0.001);
  EXPECT_FALSE(segregation_index(g.sample(), kLarge, kSmall).has_value());
}

TEST(SegregationIndex, MixedStateGivesOneHalf) {
  SyntheticGrains g;
  Rng rng(3);
  for (int bin = -2; bin < 2; ++bin) {
    fill_layer(g, rng, kLarge, bin * kBinWidthM, 0.0, 0.1, 200, 0.05, 0.0005);
    fill_layer(g, rng, kSmall, bin * kBinWidthM, 0.0, 0.1, 200, 0.01, 0.0005);
  }
  const auto alpha = segregation_index(g.sample(), kLarge, kSmall);
  ASSERT_TRUE(alpha.has_value());
  EXPECT_EQ(alpha->bin_count, 4u);
  EXPECT_NEAR(alpha->mean, 0.5, 0.02);
  EXPECT_LT(alpha->std, 0.02);
}

TEST(SegregationIndex, LargeOnTopInEqualLayersGivesOne) {
  SyntheticGrains g;
  Rng rng(4);
  for (int bin = 0; bin < 3; ++bin) {
    fill_layer(g, rng, kSmall, bin * kBinWidthM, 0.0, 0.05, 200, 0.02, 0.0005);
    fill_layer(g, rng, kLarge, bin * kBinWidthM, 0.05, 0.1, 100, 0.04, 0.0005);  // equal mass
  }
  const auto alpha = segregation_index(g.sample(), kLarge, kSmall);
  ASSERT_TRUE(alpha.has_value());
  ASSERT_EQ(alpha->bin_count, 3u);
  for (const auto& b : alpha->bins) {
    EXPECT_NEAR(b.c_large, 0.75, 0.03);
    EXPECT_NEAR(b.c_small, 0.25, 0.03);
  }
  EXPECT_NEAR(alpha->mean, 1.0, 0.03);
  // Swapping the roles gives the inverse state.
  EXPECT_NEAR(segregation_index(g.sample(), kSmall, kLarge)->mean, 0.0, 0.03);
}

TEST(SegregationIndex, ExactValuesOfOneBin) {
  SyntheticGrains g;
  g.add(0.1, 0.08, 2.0, 0.02, kLarge);  // top of the bin at 0.1 m
  g.add(0.2, 0.02, 1.0, 0.005, kSmall);
  g.add(0.3, 0.04, 1.0, 0.005, kSmall);
  const auto alpha = segregation_index(g.sample(), kLarge, kSmall);
  ASSERT_TRUE(alpha.has_value());
  ASSERT_EQ(alpha->bins.size(), 1u);
  EXPECT_NEAR(alpha->bins[0].thickness_m, 0.1, 1e-15);
  EXPECT_NEAR(alpha->bins[0].c_large, 0.8, 1e-12);
  EXPECT_NEAR(alpha->bins[0].c_small, 0.3, 1e-12);
  EXPECT_NEAR(alpha->bins[0].alpha, 1.0, 1e-12);
  EXPECT_NEAR(alpha->mean, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(alpha->bins[0].x_center_m, 0.25);
  EXPECT_EQ(alpha->std, 0.0);
}

TEST(SegregationIndex, IdenticalBinsHaveZeroSpread) {
  SyntheticGrains g;
  for (int bin = 0; bin < 3; ++bin) {
    const double x0 = bin * kBinWidthM + 0.2;
    g.add(x0, 0.07, 1.0, 0.01, kLarge);
    g.add(x0, 0.03, 1.0, 0.01, kSmall);
    g.add(x0 + 0.1, 0.01, 0.5, 0.01, kSmall);
  }
  g.add(5.2, 0.05, 1.0, 0.01, kLarge);  // a bin with one species only: not averaged
  const auto alpha = segregation_index(g.sample(), kLarge, kSmall);
  ASSERT_TRUE(alpha.has_value());
  EXPECT_EQ(alpha->bin_count, 3u);
  EXPECT_NEAR(alpha->std, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(alpha->mean, alpha->bins[0].alpha);
  EXPECT_NEAR(alpha->bins[1].x_center_m - alpha->bins[0].x_center_m, kBinWidthM, 1e-12);
}

TEST(SegregationIndex, SpreadIsThePopulationStandardDeviation) {
  SyntheticGrains g;
  // Bin 0: alpha = 0.5 + (0.5 - 0.5) = 0.5; bin 1: 0.5 + (0.9 - 0.1) = 1.3.
  g.add(0.1, 0.05, 1.0, 0.05, kLarge);
  g.add(0.2, 0.05, 1.0, 0.05, kSmall);
  g.add(0.6, 0.09, 1.0, 0.01, kLarge);
  g.add(0.7, 0.01, 1.0, 0.01, kSmall);
  const auto alpha = segregation_index(g.sample(), kLarge, kSmall);
  ASSERT_TRUE(alpha.has_value());
  ASSERT_EQ(alpha->bin_count, 2u);
  EXPECT_NEAR(alpha->mean, 0.9, 1e-12);
  EXPECT_NEAR(alpha->std, 0.4, 1e-12);
}

}  // namespace
}  // namespace scree
