#include "observables/series_recorder.hpp"

#include <limits>

#include <gtest/gtest.h>

#include "synthetic_grains.hpp"

namespace scree {
namespace {

using testing::SyntheticGrains;

SyntheticGrains mixed_layer(double shift_m) {
  SyntheticGrains g;
  for (int i = 0; i < 50; ++i) {
    const double x = shift_m + i * 0.01;
    g.add(x, 0.03, 0.05, 0.02, 0, 1.0);    // large on top
    g.add(x, 0.005, 0.01, 0.005, 1, 1.0);  // small below
  }
  return g;
}

TEST(SeriesRecorder, RecordsEqualLengthColumnsAndStationRows) {
  SeriesSettings settings;
  settings.station_x_m = {0.1, 2.0};
  settings.segregation = SegregationPair{0, 1};
  SeriesRecorder recorder(settings);
  for (int t = 0; t < 3; ++t) {
    const auto g = mixed_layer(0.1 * t);
    recorder.record(0.5 * t, BulkState{1.0 + t, 2.0, 3.0}, g.sample());
  }
  const Series& s = recorder.series();
  ASSERT_EQ(s.size(), 3u);
  for (const std::size_t n :
       {s.kinetic_energy_mean_j.size(), s.coordination_number.size(), s.coordination_number_all.size(),
        s.front_x_m.size(), s.segregation_alpha_mean.size(), s.segregation_alpha_std.size()})
    EXPECT_EQ(n, 3u);
  EXPECT_EQ(s.t_s[2], 1.0);
  EXPECT_EQ(s.kinetic_energy_mean_j[1], 2.0);
  ASSERT_TRUE(s.front_x_m[2].has_value());
  EXPECT_NEAR(*s.front_x_m[2], 0.2 + 0.49, 1e-12);
  ASSERT_TRUE(s.segregation_alpha_mean[0].has_value());
  EXPECT_GT(*s.segregation_alpha_mean[0], 0.5);  // large grains above the small ones
  ASSERT_EQ(s.stations.size(), 2u);
  EXPECT_EQ(s.stations[0].x_m, 0.1);
  EXPECT_EQ(s.stations[0].depth_m.size(), 3u);
  EXPECT_NEAR(s.stations[0].depth_m[0], 0.05, 1e-12);
  EXPECT_EQ(s.stations[1].depth_m[0], 0.0);
  EXPECT_FALSE(s.stations[1].velocity_m_s[0].has_value());
  EXPECT_NEAR(*s.stations[0].velocity_m_s[0], 1.0, 1e-12);
}

TEST(SeriesRecorder, AbsentValuesStayEmpty) {
  SeriesRecorder recorder(SeriesSettings{});  // no segregation pair, no stations
  SyntheticGrains empty;
  recorder.record(0.0, BulkState{}, empty.sample());
  const auto g = mixed_layer(0.0);
  recorder.record(0.1, BulkState{}, g.sample());
  const Series& s = recorder.series();
  EXPECT_FALSE(s.front_x_m[0].has_value());
  EXPECT_TRUE(s.front_x_m[1].has_value());
  EXPECT_FALSE(s.segregation_alpha_mean[1].has_value());
  EXPECT_FALSE(s.segregation_alpha_std[1].has_value());
  EXPECT_TRUE(s.stations.empty());
}

TEST(SeriesRecorder, RejectsBadSettingsWithAPointer) {
  SeriesSettings settings;
  settings.station_x_m = {0.0, std::numeric_limits<double>::infinity()};
  settings.segregation = SegregationPair{1, 1};
  try {
    SeriesRecorder recorder(settings);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    ASSERT_EQ(e.errors().size(), 2u);
    EXPECT_EQ(e.errors()[0].pointer, "/station_x_m/1");
    EXPECT_EQ(e.errors()[1].pointer, "/segregation");
  }
}

}  // namespace
}  // namespace scree
