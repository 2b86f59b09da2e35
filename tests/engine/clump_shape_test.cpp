// Mass properties and sieve sizes of clumps against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bodies/clump_shape.hpp"

namespace scree {
namespace {

constexpr double kPi = std::numbers::pi;

ClumpShape two_spheres(double radius_m, double distance_m) {
  ClumpShape s;
  s.center_m = {Vec3(-0.5 * distance_m, 0, 0), Vec3(0.5 * distance_m, 0, 0)};
  s.radius_m = {radius_m, radius_m};
  return s;
}

TEST(ClumpShape, TwoTouchingSpheresHaveTheClosedFormVolumeAndInertia) {
  const double r = 0.01;
  // Touching (distance 2r, overlap zero) is not one body; just overlapping by a hair is, and its
  // mass properties differ from the touching pair's by far less than the tolerance.
  const ClumpMassProperties m = clump_mass_properties(two_spheres(r, 1.9 * r));
  const double vs = 4.0 / 3.0 * kPi * r * r * r;
  const double d = 0.95 * r;  // each centre's distance from the middle
  const double lens = kPi * (4 * r + 1.9 * r) * std::pow(2 * r - 1.9 * r, 2) / 12.0;
  EXPECT_NEAR(m.volume_m3, 2 * vs - lens, 2e-4 * vs);
  EXPECT_NEAR(m.center_of_mass_m.norm(), 0.0, 1e-9);
  // Axial: two spheres' 2/5 r^2 each; across: parallel-axis theorem (Goldstein sec. 5.3). The
  // lens (a 0.12 % sliver of volume on the axis at the middle) changes them by < 0.1 %.
  EXPECT_NEAR(m.principal_moments_m5.x(), 2 * 0.4 * vs * r * r, 2e-3 * 2 * 0.4 * vs * r * r);
  const double across = 2 * (0.4 * vs * r * r + vs * d * d);
  EXPECT_NEAR(m.principal_moments_m5.y(), across, 2e-3 * across);
  EXPECT_NEAR(m.principal_moments_m5.z(), across, 2e-3 * across);
  // The long axis is the principal axis of the smallest moment.
  EXPECT_NEAR(std::abs(m.principal_axes.col(0).x()), 1.0, 1e-9);
}

TEST(ClumpShape, AnOverlapIsCountedOnce) {
  const double r = 1.0, dist = 1.0;
  const ClumpMassProperties m = clump_mass_properties(two_spheres(r, dist));
  // The lens of two spheres of radius r at distance d: pi (4r + d)(2r - d)^2 / 12 (Weisstein,
  // "Sphere-Sphere Intersection", MathWorld).
  const double lens = kPi * (4 * r + dist) * std::pow(2 * r - dist, 2) / 12.0;
  const double expected = 2 * 4.0 / 3.0 * kPi - lens;
  EXPECT_NEAR(m.volume_m3, expected, 2e-4 * expected);
  EXPECT_LT(m.volume_m3, 0.9 * 2 * 4.0 / 3.0 * kPi);  // the sum of the spheres' is 18 % more
}

TEST(ClumpShape, TheOffsetsAreAboutTheCentreOfMassInThePrincipalFrame) {
  ClumpShape s;  // two unequal spheres off the origin
  s.center_m = {Vec3(1, 2, 3), Vec3(1.6, 2.8, 3)};
  s.radius_m = {1.0, 0.5};
  const ClumpMassProperties m = clump_mass_properties(s);
  // Reassembled from the principal frame, the members sit where they were.
  for (std::size_t k = 0; k < 2; ++k)
    EXPECT_LT((m.center_of_mass_m + m.principal_axes * m.member_offset_m[k] - s.center_m[k]).norm(), 1e-12);
  EXPECT_NEAR(m.principal_axes.determinant(), 1.0, 1e-12);
  // The centre of mass lies on the line of centres, nearer the large sphere.
  const Vec3 axis = (s.center_m[1] - s.center_m[0]).normalized();
  const Vec3 rel = m.center_of_mass_m - s.center_m[0];
  EXPECT_LT((rel - rel.dot(axis) * axis).norm(), 1e-6);
  EXPECT_GT(rel.dot(axis), 0.0);
  EXPECT_LT(rel.dot(axis), 0.5);
}

TEST(ClumpShape, SieveSizesMatchTheirOutlines) {
  EXPECT_NEAR(clump_sieve_diameter_m(clump_library_shape("sphere", "")), 2.0, 1e-12);
  // Rods pass end on, through a hole of their width.
  EXPECT_NEAR(clump_sieve_diameter_m(clump_library_shape("elongated", "")), 2.0, 1e-6);
  EXPECT_NEAR(clump_sieve_diameter_m(clump_library_shape("rod", "")), 2.0, 1e-6);
  // The flat triangle passes edge on: its three discs seen side on span the triangle's height
  // (1.5 x the circumradius 0.8) plus one radius at each side: 2 x (0.6 + 1).
  EXPECT_NEAR(clump_sieve_diameter_m(clump_library_shape("flat", "")), 3.2, 1e-5);
  // The tetrahedron: between its width across two opposite edges and its outline face on.
  const double tetra = clump_sieve_diameter_m(clump_library_shape("angular", ""));
  EXPECT_GT(tetra, 2.0 + 2 * 0.8 / std::sqrt(3.0) - 1e-6);
  EXPECT_LT(tetra, 2.0 + 2 * 0.8);
  const ClumpShape scaled = scaled_to_sieve_diameter(clump_library_shape("angular", ""), 0.05);
  EXPECT_NEAR(clump_sieve_diameter_m(scaled), 0.05, 1e-8);
}

TEST(ClumpShape, ABadShapeIsRefusedAtItsPointer) {
  ClumpShape apart = two_spheres(1.0, 2.0);  // touching is not joined
  FieldErrors e = validate_clump_shape(apart, "/species/0/shape");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].pointer, "/species/0/shape/spheres/1");
  ClumpShape bad = two_spheres(1.0, 1.0);
  bad.radius_m[0] = std::nan("");
  bad.center_m[1].z() = std::numeric_limits<double>::infinity();
  e = validate_clump_shape(bad, "");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].pointer, "/spheres/0/radius_m");
  EXPECT_EQ(e[1].pointer, "/spheres/1/center_m");
  ClumpShape zero = two_spheres(1.0, 1.0);
  zero.radius_m[1] = 0.0;
  EXPECT_EQ(validate_clump_shape(zero, "")[0].pointer, "/spheres/1/radius_m");
  EXPECT_FALSE(validate_clump_shape(ClumpShape{}, "").empty());
  EXPECT_THROW(clump_mass_properties(apart), InvalidInput);
  try {
    clump_library_shape("cube", "/species/1/shape");
    FAIL();
  } catch (const InvalidInput& err) {
    EXPECT_EQ(err.errors()[0].pointer, "/species/1/shape");
    EXPECT_NE(std::string(err.what()).find("angular"), std::string::npos);
  }
}

}  // namespace
}  // namespace scree
