// The heap-angle fit against heaps whose angle is known by construction: grains stacked on a
// lattice under a cone's surface, a flat layer, and a cone off by its crest and toe.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "repose/heap_angle.hpp"

namespace scree::repose {
namespace {

struct Pile {
  std::vector<Vec3> positions;
  std::vector<double> radii;
};

// Spheres of radius r on a simple cubic lattice (spacing 2r), every one whose top lies under the
// cone h(rho) = height - rho tan(angle) above the plate at z = plate_m.
Pile lattice_cone(double angle_deg, double height_m, double r, double plate_m = 0.0) {
  Pile pile;
  const double tan_a = std::tan(angle_deg * std::numbers::pi / 180.0);
  const double radius_m = height_m / tan_a;
  const int n = static_cast<int>(radius_m / (2.0 * r)) + 1;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = 0;; ++k) {
        const double x = 2.0 * r * i, y = 2.0 * r * j, z = plate_m + r + 2.0 * r * k;
        const double surface = height_m - std::hypot(x, y) * tan_a;
        if (z + r - plate_m > surface) break;
        pile.positions.emplace_back(x, y, z);
        pile.radii.push_back(r);
      }
  return pile;
}

HeapFitSettings settings_for(double r) {
  HeapFitSettings s;
  s.sectors = 8;
  s.bin_width_m = 2.0 * r;
  s.max_radius_m = 1.0;
  return s;
}

TEST(HeapAngle, RecoversTheAngleOfALatticeCone) {
  for (const double angle : {20.0, 30.0, 35.0, 45.0}) {
    const Pile pile = lattice_cone(angle, 0.2, 0.005);
    const HeapAngle fit = fit_heap_angle(pile.positions, pile.radii, settings_for(0.005));
    ASSERT_TRUE(fit.angle_deg.has_value()) << angle;
    EXPECT_NEAR(*fit.angle_deg, angle, 1.0) << angle;
    ASSERT_TRUE(fit.angle_std_deg.has_value());
    EXPECT_LT(*fit.angle_std_deg, 1.5) << angle;
    for (const SectorFit& s : fit.sectors) {
      ASSERT_TRUE(s.angle_deg.has_value());
      EXPECT_GE(s.points, 10u);
    }
    EXPECT_NEAR(fit.heap_height_m, 0.2, 0.011) << angle;  // within one grain
    ASSERT_TRUE(fit.heap_radius_m.has_value());
    EXPECT_NEAR(*fit.heap_radius_m, 0.2 / std::tan(angle * std::numbers::pi / 180.0), 0.03) << angle;
  }
}

// Heights are measured from the plate's surface, wherever that is.
TEST(HeapAngle, HeightsAreAboveThePlatesSurface) {
  const Pile raised = lattice_cone(30.0, 0.2, 0.005, 0.01);
  HeapFitSettings s = settings_for(0.005);
  s.plate_surface_m = 0.01;
  const HeapAngle fit = fit_heap_angle(raised.positions, raised.radii, s);
  EXPECT_NEAR(fit.heap_height_m, 0.2, 0.011);
  ASSERT_TRUE(fit.angle_deg.has_value());
  EXPECT_NEAR(*fit.angle_deg, 30.0, 1.0);
}

TEST(HeapAngle, AFlatLayerHasNoSlope) {
  Pile layer;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j) {
      layer.positions.emplace_back(0.01 * i, 0.01 * j, 0.005);
      layer.radii.push_back(0.005);
    }
  // A second layer on part of it keeps the surface from being exactly level.
  for (int i = -20; i <= 20; i += 3) {
    layer.positions.emplace_back(0.01 * i, 0.0, 0.015);
    layer.radii.push_back(0.005);
  }
  HeapFitSettings s = settings_for(0.005);
  s.flank_low_fraction = 0.0;  // every bin on the flank, out to the layer's edge
  s.max_radius_m = 0.2;
  const HeapAngle fit = fit_heap_angle(layer.positions, layer.radii, s);
  ASSERT_TRUE(fit.angle_deg.has_value());
  EXPECT_LT(std::abs(*fit.angle_deg), 2.0);
}

// Crest and toe are cut off: a cone whose top is a rounded dome and whose foot carries a ring of
// scattered single grains still gives the flank's angle.
TEST(HeapAngle, TheCrestAndScatteredGrainsAtTheToeAreLeftOut) {
  Pile pile = lattice_cone(30.0, 0.2, 0.005);
  // Flatten the top 10 %: drop every grain above 0.18 m and lay one flat layer there.
  Pile cut;
  for (std::size_t i = 0; i < pile.positions.size(); ++i)
    if (pile.positions[i].z() + pile.radii[i] <= 0.18) {
      cut.positions.push_back(pile.positions[i]);
      cut.radii.push_back(pile.radii[i]);
    }
  // Single grains far beyond the foot, one every 20 deg.
  const double foot_m = 0.2 / std::tan(std::numbers::pi / 6.0);
  for (int k = 0; k < 18; ++k) {
    const double phi = k * std::numbers::pi / 9.0;
    cut.positions.emplace_back((foot_m + 0.15) * std::cos(phi), (foot_m + 0.15) * std::sin(phi), 0.005);
    cut.radii.push_back(0.005);
  }
  const HeapAngle fit = fit_heap_angle(cut.positions, cut.radii, settings_for(0.005));
  ASSERT_TRUE(fit.angle_deg.has_value());
  EXPECT_NEAR(*fit.angle_deg, 30.0, 1.0);
  for (const SectorFit& s : fit.sectors) EXPECT_LT(s.flank_end_m, foot_m + 0.01);
}

TEST(HeapAngle, DoesNotDependOnTheGrainsOrder) {
  Pile pile = lattice_cone(33.0, 0.15, 0.006);
  const HeapAngle forward = fit_heap_angle(pile.positions, pile.radii, settings_for(0.006));
  std::reverse(pile.positions.begin(), pile.positions.end());
  std::reverse(pile.radii.begin(), pile.radii.end());
  const HeapAngle backward = fit_heap_angle(pile.positions, pile.radii, settings_for(0.006));
  ASSERT_TRUE(forward.angle_deg && backward.angle_deg);
  EXPECT_EQ(*forward.angle_deg, *backward.angle_deg);
  EXPECT_EQ(forward.profile_height_m, backward.profile_height_m);
}

TEST(HeapAngle, NoGrainsNoAngle) {
  const HeapAngle fit = fit_heap_angle({}, {}, settings_for(0.005));
  EXPECT_FALSE(fit.angle_deg.has_value());
  EXPECT_FALSE(fit.angle_std_deg.has_value());
  EXPECT_FALSE(fit.heap_radius_m.has_value());
  EXPECT_EQ(fit.heap_height_m, 0.0);
}

TEST(HeapAngle, BadSettingsNameTheSetting) {
  HeapFitSettings s = settings_for(0.005);
  s.bin_width_m = 0.0;
  s.flank_high_fraction = 0.1;
  try {
    fit_heap_angle({}, {}, s);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    ASSERT_EQ(e.errors().size(), 2u);
    EXPECT_EQ(e.errors()[0].pointer, "bin_width_m");
    EXPECT_EQ(e.errors()[1].pointer, "flank_high_fraction");
  }
}

}  // namespace
}  // namespace scree::repose
