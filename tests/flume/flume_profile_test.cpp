#include "flume/flume_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace scree {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

FlumeSpec paper_flume() { return FlumeSpec{}; }  // defaults: the paper's flume

TEST(FlumeProfile, PaperFlumeEndsAndVertices) {
  const FlumeProfile p(paper_flume());
  EXPECT_EQ(p.segment_count(), 3);
  EXPECT_DOUBLE_EQ(p.upstream_end_x_m(), -(0.5 + 2.0 + 1.5));
  EXPECT_DOUBLE_EQ(p.channel_end_x_m(), 3.0);
  EXPECT_TRUE(p.bed_point(0.0).isZero(1e-15));
  const Vec3 top_of_lower = p.bed_point(-1.5);
  EXPECT_NEAR(top_of_lower.x(), -1.5 * std::cos(17.5 * kDeg), 1e-12);
  EXPECT_NEAR(top_of_lower.z(), 1.5 * std::sin(17.5 * kDeg), 1e-12);
  const Vec3 gate = p.bed_point(-3.5);
  EXPECT_NEAR(gate.x(), top_of_lower.x() - 2.0 * std::cos(38.3 * kDeg), 1e-12);
  EXPECT_NEAR(gate.z(), top_of_lower.z() + 2.0 * std::sin(38.3 * kDeg), 1e-12);
  // continue_slope: the tank floor continues the upper slope.
  const Vec3 back = p.bed_point(-4.0);
  EXPECT_NEAR(back.x(), gate.x() - 0.5 * std::cos(38.3 * kDeg), 1e-12);
  EXPECT_NEAR(back.z(), gate.z() + 0.5 * std::sin(38.3 * kDeg), 1e-12);
  EXPECT_DOUBLE_EQ(p.angle_rad(kTankSegment), p.angle_rad(0));
  EXPECT_TRUE(p.segment_start_m(2).isZero(1e-15));
  EXPECT_DOUBLE_EQ(p.segment_start_x_m(1), -1.5);
  EXPECT_THROW(p.bed_normal(3), std::out_of_range);
  EXPECT_THROW(p.bed_normal(-2), std::out_of_range);
}

TEST(FlumeProfile, DirectionsAndNormalsAreOrthonormal) {
  const FlumeProfile p(paper_flume());
  for (int s = kTankSegment; s < p.segment_count(); ++s) {
    const Vec3 d = p.downstream_direction(s), n = p.bed_normal(s);
    EXPECT_NEAR(d.norm(), 1.0, 1e-14);
    EXPECT_NEAR(n.norm(), 1.0, 1e-14);
    EXPECT_NEAR(d.dot(n), 0.0, 1e-14);
    EXPECT_GT(n.z(), 0.0);
    EXPECT_GE(d.x(), 0.0);
    EXPECT_NEAR(std::atan2(-d.z(), d.x()), p.angle_rad(s), 1e-14);
  }
  EXPECT_NEAR(p.angle_rad(0), 38.3 * kDeg, 1e-14);
  EXPECT_NEAR(p.angle_rad(1), 17.5 * kDeg, 1e-14);
  EXPECT_EQ(p.angle_rad(2), 0.0);
}

TEST(FlumeProfile, PointsAboveAndBelowEachPieceMapBack) {
  const FlumeProfile p(paper_flume());
  // (x, expected piece): the middle and near the ends of the tank floor and every segment.
  const struct {
    double x_m;
    int segment;
  } cases[] = {{-3.95, kTankSegment},
               {-3.75, kTankSegment},
               {-3.4, 0},
               {-2.5, 0},
               {-1.6, 0},
               {-1.4, 1},
               {-0.75, 1},
               {-0.1, 1},
               {0.1, 2},
               {2.9, 2}};
  for (const auto& c : cases) {
    for (const double h : {0.04, 0.003, -0.02}) {
      const Vec3 q = p.bed_point(c.x_m) + h * p.bed_normal(c.segment) + 0.1 * Vec3::UnitY();
      const ChannelPoint cp = p.to_channel(q);
      EXPECT_NEAR(cp.x_m, c.x_m, 1e-12) << "x " << c.x_m << " h " << h;
      EXPECT_NEAR(cp.height_m, h, 1e-12) << "x " << c.x_m << " h " << h;
      EXPECT_EQ(cp.segment, c.segment) << "x " << c.x_m << " h " << h;
    }
  }
}

TEST(FlumeProfile, BedPointIsTheInverseOnTheBed) {
  const FlumeProfile p(paper_flume());
  for (double x = -4.0; x <= 3.0; x += 0.0625) {
    const ChannelPoint cp = p.to_channel(p.bed_point(x));
    EXPECT_NEAR(cp.x_m, x, 1e-12);
    EXPECT_NEAR(cp.height_m, 0.0, 1e-12);
    // At a junction either piece is right; elsewhere the piece that holds x.
    const int s = p.segment_at(x);
    const bool junction = s + 1 < p.segment_count() && std::abs(x - p.segment_start_x_m(s + 1)) < 1e-12;
    if (junction) {
      EXPECT_TRUE(cp.segment == s || cp.segment == s + 1) << x;
    } else {
      EXPECT_EQ(cp.segment, s) << x;
    }
  }
  EXPECT_EQ(p.segment_at(-3.9), kTankSegment);
  EXPECT_EQ(p.segment_at(-2.0), 0);
  EXPECT_EQ(p.segment_at(-1.0), 1);
  EXPECT_EQ(p.segment_at(1.0), 2);
}

TEST(FlumeProfile, EndsAreExtended) {
  const FlumeProfile p(paper_flume());
  // A grain that left the channel, past its open end, and a point behind the back wall.
  ChannelPoint out = p.to_channel(Vec3(3.4, 0.0, 0.05));
  EXPECT_NEAR(out.x_m, 3.4, 1e-12);
  EXPECT_NEAR(out.height_m, 0.05, 1e-12);
  EXPECT_EQ(out.segment, 2);
  const Vec3 behind =
      p.bed_point(-4.0) - 0.1 * p.downstream_direction(kTankSegment) + 0.02 * p.bed_normal(kTankSegment);
  ChannelPoint back = p.to_channel(behind);
  EXPECT_NEAR(back.x_m, -4.1, 1e-12);
  EXPECT_NEAR(back.height_m, 0.02, 1e-12);
  EXPECT_EQ(back.segment, kTankSegment);
  EXPECT_NEAR(p.bed_point(3.5).x(), 3.5, 1e-12);
}

TEST(FlumeProfile, HorizontalTankFloorAndConvexKinkVertex) {
  FlumeSpec spec;
  spec.tank.floor = "horizontal";
  const FlumeProfile p(spec);
  EXPECT_EQ(p.angle_rad(kTankSegment), 0.0);
  const Vec3 gate = p.bed_point(-3.5);
  const Vec3 back = p.bed_point(-4.0);
  EXPECT_NEAR(back.x(), gate.x() - 0.5, 1e-12);
  EXPECT_NEAR(back.z(), gate.z(), 1e-12);
  // Above the convex kink (horizontal -> 38.3 deg) the closest bed point is the vertex itself.
  const Vec3 m = (p.bed_normal(kTankSegment) + p.bed_normal(0)).normalized();
  const ChannelPoint above = p.to_channel(gate + 0.05 * m);
  EXPECT_NEAR(above.x_m, -3.5, 1e-12);
  EXPECT_NEAR(above.height_m, 0.05, 1e-12);
  // Below the vertex (inside the ground), the height is negative.
  const ChannelPoint below = p.to_channel(gate - 0.01 * Vec3::UnitZ());
  EXPECT_LT(below.height_m, 0.0);
  EXPECT_GT(below.height_m, -0.01 - 1e-12);
}

TEST(FlumeProfile, ConcaveKinkPicksTheNearerPiece) {
  const FlumeProfile p(paper_flume());
  // Just above the 38.3 -> 17.5 deg kink, slightly downstream: the lower segment is nearer.
  const Vec3 q = p.bed_point(-1.45) + 0.01 * p.bed_normal(1);
  const ChannelPoint cp = p.to_channel(q);
  EXPECT_EQ(cp.segment, 1);
  EXPECT_NEAR(cp.x_m, -1.45, 1e-12);
  EXPECT_NEAR(cp.height_m, 0.01, 1e-12);
}

TEST(FlumeProfile, InvalidSpecsNameTheField) {
  FlumeSpec spec;
  spec.segments[1].length_m = 0.0;
  spec.tank.floor = "sloped";
  const FieldErrors e = validate_flume_layout(spec);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].pointer, "/flume/segments/1/length_m");
  EXPECT_EQ(e[1].pointer, "/flume/tank/floor");
  EXPECT_THROW(FlumeProfile{spec}, InvalidInput);
  FlumeSpec no_segments;
  no_segments.segments.clear();
  ASSERT_FALSE(validate_flume_layout(no_segments).empty());
  EXPECT_EQ(validate_flume_layout(no_segments)[0].pointer, "/flume/segments");
  EXPECT_TRUE(validate_flume_layout(paper_flume()).empty());
}

}  // namespace
}  // namespace scree
