#include "report/axis_ticks.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "report/svg_text.hpp"

namespace scree::svg {
namespace {

std::vector<double> values(const AxisLayout& axis) {
  std::vector<double> v;
  for (const Tick& t : axis.major) v.push_back(t.value);
  return v;
}

TEST(AxisTicks, NiceNumbers) {
  EXPECT_DOUBLE_EQ(nice_number(0.13, true), 0.1);
  EXPECT_DOUBLE_EQ(nice_number(2.7, true), 2.0);
  EXPECT_DOUBLE_EQ(nice_number(3.2, true), 5.0);
  EXPECT_DOUBLE_EQ(nice_number(7.5, true), 10.0);
  EXPECT_DOUBLE_EQ(nice_number(3.2, false), 5.0);
  EXPECT_DOUBLE_EQ(nice_number(2.0, false), 2.0);
}

TEST(AxisTicks, LinearTicksWidenToNiceEnds) {
  const AxisLayout axis = make_axis(Scale::linear, 0.13, 9.7);
  EXPECT_DOUBLE_EQ(axis.min, 0.0);
  EXPECT_DOUBLE_EQ(axis.max, 10.0);
  EXPECT_EQ(values(axis), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(axis.major[1].text, "2");
  EXPECT_TRUE(axis.minor.empty());
}

TEST(AxisTicks, LinearLabelsHaveTheDecimalsOfTheStep) {
  // Range 0.73: step 0.2 (Heckbert: nice(nice(0.73) / 5)), ends widened to -0.6 and 0.4.
  const AxisLayout axis = make_axis(Scale::linear, -0.42, 0.31);
  EXPECT_NEAR(axis.min, -0.6, 1e-12);
  EXPECT_NEAR(axis.max, 0.4, 1e-12);
  ASSERT_EQ(axis.major.size(), 6u);
  EXPECT_EQ(axis.major.front().text,
            "\xE2\x88\x92"
            "0.6");
  EXPECT_EQ(axis.major.back().text, "0.4");
  bool has_zero = false;
  for (const Tick& t : axis.major) has_zero = has_zero || t.text == "0.0";
  EXPECT_TRUE(has_zero);  // never "-0.0"
}

TEST(AxisTicks, FixedLimitsAreKept) {
  const AxisLayout axis = make_axis(Scale::linear, 3.0, 40.0, 0.0, 100.0);
  EXPECT_DOUBLE_EQ(axis.min, 0.0);
  EXPECT_DOUBLE_EQ(axis.max, 100.0);
  EXPECT_EQ(values(axis), (std::vector<double>{0, 20, 40, 60, 80, 100}));
}

TEST(AxisTicks, DegenerateAndEmptyRanges) {
  const AxisLayout one = make_axis(Scale::linear, 5.0, 5.0);
  EXPECT_LT(one.min, 5.0);
  EXPECT_GT(one.max, 5.0);
  const AxisLayout none = make_axis(Scale::linear, NAN, NAN);
  EXPECT_DOUBLE_EQ(none.min, 0.0);
  EXPECT_DOUBLE_EQ(none.max, 1.0);
  const AxisLayout log_none = make_axis(Scale::log10, NAN, NAN);
  EXPECT_DOUBLE_EQ(log_none.min, 1.0);
  EXPECT_DOUBLE_EQ(log_none.max, 10.0);
}

TEST(AxisTicks, LogTicksArePowersOfTen) {
  const AxisLayout axis = make_axis(Scale::log10, 3e-4, 2.0);
  EXPECT_DOUBLE_EQ(axis.min, 1e-4);
  EXPECT_DOUBLE_EQ(axis.max, 10.0);
  ASSERT_EQ(axis.major.size(), 6u);
  for (const Tick& t : axis.major) {
    const double exponent = std::log10(t.value);
    EXPECT_NEAR(exponent, std::round(exponent), 1e-12);
    EXPECT_EQ(t.text, "10");
    EXPECT_EQ(t.exponent, format_label(std::round(exponent), 0));
  }
  EXPECT_TRUE(axis.minor.empty());  // five decades: no minor ticks
  EXPECT_NEAR(axis.fraction(1e-2), 0.4, 1e-12);
  const AxisLayout four = make_axis(Scale::log10, 3e-3, 2.0);
  EXPECT_EQ(four.major.size(), 5u);
  EXPECT_EQ(four.minor.size(), 4u * 8u);  // 2..9 in each of the four decades
  EXPECT_DOUBLE_EQ(four.minor.front(), 2e-3);
}

TEST(AxisTicks, ManyDecadesThinOutTheTicks) {
  const AxisLayout axis = make_axis(Scale::log10, 1e-12, 1.0);
  EXPECT_LE(axis.major.size(), 9u);
  EXPECT_TRUE(axis.minor.empty());
  for (const Tick& t : axis.major) EXPECT_NEAR(std::log10(t.value), std::round(std::log10(t.value)), 1e-12);
}

}  // namespace
}  // namespace scree::svg
