#include "flume/tank_filler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "flume/flume_builder.hpp"

namespace scree {
namespace {

SpeciesSpec uniform_species(double mass_kg, double d_min_m, double d_max_m) {
  SpeciesSpec s;
  s.mass_kg = mass_kg;
  s.diameter_min_m = d_min_m;
  s.diameter_max_m = d_max_m;
  return s;
}

// A few hundred grains of two species: large 40-60 mm, small 10-20 mm.
std::vector<GeneratedGrain> few_grains(std::uint64_t seed) {
  Rng rng(seed);
  return generate_grains({uniform_species(2.0, 0.04, 0.06), uniform_species(1.0, 0.01, 0.02)}, rng);
}

// Checks every constraint of a placement against the tank and the base spheres (brute force).
void expect_valid_placement(const FlumeGeometry& g, const std::vector<GeneratedGrain>& grains,
                            const std::vector<Vec3>& pos) {
  ASSERT_EQ(pos.size(), grains.size());
  const TankRegion& t = g.tank;
  const Vec3 gate_foot = g.profile.segment_start_m(0);
  for (std::size_t i = 0; i < pos.size(); ++i) {
    const double r = 0.5 * grains[i].diameter_m;
    ASSERT_GE(pos[i].x() - t.origin_m.x(), r) << i;  // back wall: vertical plane
    ASSERT_LE(pos[i].x(), gate_foot.x() - r) << i;   // gate: vertical plane
    ASSERT_LE(std::abs(pos[i].y()), 0.5 * t.width_m - r) << i;
    ASSERT_GE((pos[i] - t.origin_m).dot(t.normal), r + t.base_thickness_m) << i;
    for (std::size_t j = i + 1; j < pos.size(); ++j)
      ASSERT_GE((pos[i] - pos[j]).norm(), r + 0.5 * grains[j].diameter_m) << i << " " << j;
    for (const ParticleInit& b : g.base_particles) ASSERT_GE((pos[i] - b.position_m).norm(), r + b.radius_m) << i;
  }
}

TEST(TankFiller, FewHundredGrainsDoNotOverlapAndStayInTheTank) {
  FlumeSpec spec;
  spec.base.diameter_m = 0.02;  // fewer base spheres for the brute-force check
  spec.segments = {{0.3, 38.3}, {0.3, 0.0}};
  const FlumeGeometry g = build_flume(spec, 0, 1);
  const auto grains = few_grains(1);
  ASSERT_GT(grains.size(), 200u);
  ASSERT_LT(grains.size(), 1000u);
  Rng rng(9);
  const auto pos = place_grains(grains, g.tank, g.profile, rng);
  expect_valid_placement(g, grains, pos);
  for (std::size_t i = 0; i < pos.size(); ++i) EXPECT_EQ(g.profile.to_channel(pos[i]).segment, kTankSegment);
}

TEST(TankFiller, HorizontalFlatTankToo) {
  FlumeSpec spec;
  spec.tank.floor = "horizontal";
  spec.base.kind = "flat";
  const FlumeGeometry g = build_flume(spec, 0, 1);
  const auto grains = few_grains(2);
  Rng rng(4);
  const auto pos = place_grains(grains, g.tank, g.profile, rng);
  expect_valid_placement(g, grains, pos);
  // On a flat horizontal floor, some grains rest directly on it.
  double lowest = 1e9;
  for (std::size_t i = 0; i < pos.size(); ++i)
    lowest = std::min(lowest, pos[i].z() - g.tank.origin_m.z() - 0.5 * grains[i].diameter_m);
  EXPECT_LT(lowest, 0.001);
}

TEST(TankFiller, SameSeedSamePositionsDifferentSeedDifferent) {
  const FlumeSpec paper;
  const FlumeGeometry g = build_flume(paper, 0, 1);
  const auto grains = few_grains(3);
  Rng a(21), b(21), c(22);
  const auto pa = place_grains(grains, g.tank, g.profile, a);
  const auto pb = place_grains(grains, g.tank, g.profile, b);
  const auto pc = place_grains(grains, g.tank, g.profile, c);
  ASSERT_EQ(pa.size(), pb.size());
  std::size_t same_as_c = 0;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    ASSERT_EQ(pa[i], pb[i]);
    same_as_c += (pa[i] == pc[i]) ? 1 : 0;
  }
  EXPECT_EQ(same_as_c, 0u);
}

// The paper's Phi_L = 33.3% mixture (20 kg large, 40 kg small): loose but not too loose, well
// mixed, and no overlaps (checked with a sweep along x). Its speed is a benchmark matter, not
// asserted here.
TEST(TankFiller, PaperMixtureIsMixedAndReasonablyDense) {
  const FlumeSpec paper;
  const FlumeGeometry g = build_flume(paper, 0, 1);
  Rng rng(1);
  const auto grains = generate_grains({uniform_species(20.0, 0.04, 0.06), uniform_species(40.0, 0.01, 0.02)}, rng);
  const auto pos = place_grains(grains, g.tank, g.profile, rng);
  ASSERT_EQ(pos.size(), grains.size());

  std::vector<std::size_t> order(pos.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return pos[a].x() < pos[b].x(); });
  for (std::size_t a = 0; a < order.size(); ++a) {
    const std::size_t i = order[a];
    for (std::size_t b = a + 1; b < order.size() && pos[order[b]].x() - pos[i].x() < 0.06; ++b) {
      const std::size_t j = order[b];
      ASSERT_GE((pos[i] - pos[j]).norm(), 0.5 * (grains[i].diameter_m + grains[j].diameter_m));
    }
  }

  // Solid fraction of the lower 60% of the column: loose, as expected before settling, but well
  // above a ballistic deposit without selection (~0.15).
  const double top_m = fill_top_height_m(pos, grains, g.tank);
  EXPECT_LT(top_m, 0.7);  // the paper's 60 kg fit well inside the 1 m tall tank
  const double tan_floor = std::tan(g.profile.angle_rad(kTankSegment));
  const double lower_m = 0.6 * top_m;
  double solid_m3 = 0.0;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    const Vec3 q = pos[i] - g.tank.origin_m;
    const double above_floor_m = q.z() + q.x() * tan_floor;  // vertical, above the floor line
    if (above_floor_m < lower_m) solid_m3 += std::pow(grains[i].diameter_m, 3) * std::acos(-1.0) / 6.0;
  }
  const double horizontal_length_m = g.tank.length_m * g.tank.along_floor.x();
  const double solid_fraction = solid_m3 / (horizontal_length_m * g.tank.width_m * (lower_m - g.tank.base_thickness_m));
  EXPECT_GT(solid_fraction, 0.4) << "top " << top_m;
  EXPECT_LT(solid_fraction, 0.64);

  // Well mixed: the share of large grains in the lower and upper halves of the column (by grain
  // count, ordered by height above the floor) is close to the overall share.
  std::vector<double> height(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) height[i] = (pos[i] - g.tank.origin_m).dot(g.tank.normal);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return height[a] < height[b]; });
  auto large_share = [&](std::size_t from, std::size_t to) {
    std::size_t n = 0;
    for (std::size_t k = from; k < to; ++k) n += grains[order[k]].species == 0 ? 1 : 0;
    return static_cast<double>(n) / static_cast<double>(to - from);
  };
  const double overall = large_share(0, order.size());
  EXPECT_NEAR(large_share(0, order.size() / 2), overall, 0.3 * overall);
  EXPECT_NEAR(large_share(order.size() / 2, order.size()), overall, 0.3 * overall);
}

TEST(TankFiller, GrainTooLargeForTheTankIsAnError) {
  FlumeSpec spec;
  spec.width_m = 0.05;
  spec.base.kind = "flat";
  const FlumeGeometry g = build_flume(spec, 0, 1);
  const std::vector<GeneratedGrain> grains = {{0.01, 0}, {0.06, 1}};
  Rng rng(1);
  FieldErrors errors;
  EXPECT_TRUE(place_grains(grains, g.tank, g.profile, rng, &errors).empty());
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/species/1/diameter_max_m");
  EXPECT_THROW(place_grains(grains, g.tank, g.profile, rng), InvalidInput);
}

}  // namespace
}  // namespace scree
