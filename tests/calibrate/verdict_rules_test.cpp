// Each rule a named verdict must pass (calibrate/verdict_rules.hpp), on a report that triggers
// it, and a name that passes them all kept as it is.
#include <gtest/gtest.h>

#include <algorithm>

#include "calibrate/verdict_rules.hpp"

namespace scree::calibrate {
namespace {

// A named base_rolling_resistance (off 0, range 0-0.5) at `value` [lo, hi], W1 before/after.
CalibrationReport named_report(double value, double lo, double hi, double w1_before, double w1_after, bool shrank) {
  CalibrationReport r;
  r.kind = VerdictKind::named;
  r.effects = {"base_rolling_resistance"};
  r.reason = "screen";
  r.calibrated.push_back({"base_rolling_resistance", "", "effect", 0.0, value, lo, hi, false});
  r.gap_before.w1_m["all"] = SeedStat{w1_before, 0.01, 6};
  r.gap_after.w1_m["all"] = SeedStat{w1_after, 0.01, 6};
  r.gap_shrank = shrank;
  r.validated = true;
  r.chi2_after = 10.0;
  r.chi2_after_critical = 20.0;
  return r;
}

const VerdictRule& rule(const CalibrationReport& r, const std::string& name) {
  const auto it = std::find_if(r.rules.begin(), r.rules.end(), [&](const VerdictRule& v) { return v.rule == name; });
  EXPECT_NE(it, r.rules.end()) << name;
  return *it;
}

TEST(VerdictRules, AGoodNameIsKept) {
  CalibrationReport r = named_report(0.2, 0.14, 0.27, 0.10, 0.03, true);
  apply_verdict_rules(candidate_library(), r);
  EXPECT_EQ(r.kind, VerdictKind::named);
  EXPECT_EQ(r.effects, std::vector<std::string>{"base_rolling_resistance"});
  EXPECT_TRUE(r.refused_effects.empty());
  ASSERT_EQ(r.rules.size(), 5u);
  for (const VerdictRule& v : r.rules) EXPECT_TRUE(v.passed) << v.rule << ": " << v.detail;
}

// The negative control: named at its own off value, interval from it, the gap larger.
TEST(VerdictRules, ANameAtItsOffValueThatDoesNotShrinkTheGapIsNoDiscrepancy) {
  CalibrationReport r = named_report(0.0, 0.0, 0.096, 0.188, 0.230, false);
  apply_verdict_rules(candidate_library(), r);
  EXPECT_EQ(r.kind, VerdictKind::no_discrepancy);
  EXPECT_TRUE(r.effects.empty());
  EXPECT_EQ(r.refused_effects, std::vector<std::string>{"base_rolling_resistance"});
  EXPECT_FALSE(rule(r, "effect_off_value").passed);
  EXPECT_FALSE(rule(r, "interval_covers_off_value").passed);
  EXPECT_FALSE(rule(r, "gap_shrank").passed);
  EXPECT_NE(r.reason.find("effect_off_value"), std::string::npos) << r.reason;
}

TEST(VerdictRules, AnIntervalHoldingTheOffValueRefusesTheName) {
  CalibrationReport r = named_report(0.05, 0.0, 0.12, 0.10, 0.05, true);
  apply_verdict_rules(candidate_library(), r);
  EXPECT_EQ(r.kind, VerdictKind::unexplained);  // the gap shrank: something is there, not shown to be this
  EXPECT_TRUE(rule(r, "effect_off_value").passed);
  EXPECT_FALSE(rule(r, "interval_covers_off_value").passed);
  EXPECT_NE(r.rules.front().detail.find("0.05"), std::string::npos);
}

// The hidden rolling resistance: pinned at the top of the base's range.
TEST(VerdictRules, AValuePinnedAtARangeBoundIsNotAConfidentName) {
  CalibrationReport r = named_report(0.5, 0.13, 0.5, 0.079, 0.036, true);
  apply_verdict_rules(candidate_library(), r);
  EXPECT_EQ(r.kind, VerdictKind::unexplained);
  EXPECT_FALSE(rule(r, "range_bound").passed);
  EXPECT_TRUE(rule(r, "interval_covers_off_value").passed);
  EXPECT_NE(r.reason.find("range_bound"), std::string::npos) << r.reason;
}

TEST(VerdictRules, AGapThatDidNotShrinkRefusesTheName) {
  CalibrationReport r = named_report(0.2, 0.14, 0.27, 0.10, 0.104, false);
  apply_verdict_rules(candidate_library(), r);
  EXPECT_EQ(r.kind, VerdictKind::unexplained);
  EXPECT_FALSE(rule(r, "gap_shrank").passed);
  EXPECT_TRUE(rule(r, "range_bound").passed);
}

// The DEM's negative control (docs/calibration.md): named with W1 0.0501 -> 0.0499 m, far inside
// the seed band (sd 0.01 over 6 seeds each: band 2 sqrt(2 x 0.01^2 / 6) = 0.0115 m).
TEST(VerdictRules, AGapThatShrankLessThanItsSeedBandRefusesTheName) {
  CalibrationReport r = named_report(0.2, 0.14, 0.27, 0.0501, 0.0499, false);
  apply_verdict_rules(candidate_library(), r);
  EXPECT_EQ(r.kind, VerdictKind::unexplained);
  EXPECT_TRUE(r.effects.empty());
  EXPECT_FALSE(rule(r, "gap_shrank").passed);
  EXPECT_NE(rule(r, "gap_shrank").detail.find("band 0.0115"), std::string::npos) << rule(r, "gap_shrank").detail;
}

// DEM trial rolling2 2009 (docs/calibration.md): the right family, W1 0.088 -> 0.021 m, but the
// calibrated model's validation chi2 112 against a critical 18.8: part of the gap is explained,
// not all of it, so nothing is named with confidence.
TEST(VerdictRules, ACalibratedModelThatFailsItsValidationRefusesTheName) {
  CalibrationReport r = named_report(0.2, 0.14, 0.27, 0.088, 0.021, true);
  r.chi2_after = 112.0;
  r.chi2_after_critical = 18.8;
  apply_verdict_rules(candidate_library(), r);
  EXPECT_EQ(r.kind, VerdictKind::unexplained);
  EXPECT_TRUE(r.effects.empty());
  EXPECT_EQ(r.refused_effects, std::vector<std::string>{"base_rolling_resistance"});
  EXPECT_FALSE(rule(r, "validates").passed);
  EXPECT_TRUE(rule(r, "gap_shrank").passed);
  EXPECT_NE(rule(r, "validates").detail.find("112 > 18.8"), std::string::npos) << rule(r, "validates").detail;
}

// A name among a few screened effects says which effects of the library it did not consider.
TEST(VerdictRules, ANameFromARestrictedScreenSaysWhatWasNotScreened) {
  std::vector<Candidate> screened;
  for (const Candidate& c : candidate_library())
    if (c.id == "base_rolling_resistance" || c.id == "base_friction") screened.push_back(c);
  CalibrationReport r = named_report(0.2, 0.14, 0.27, 0.10, 0.03, true);
  apply_verdict_rules(screened, r);
  EXPECT_EQ(r.kind, VerdictKind::named);
  EXPECT_NE(r.reason.find("not screened: rolling_resistance, base_roughness"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("cohesion"), std::string::npos) << r.reason;
  EXPECT_EQ(r.reason.find("base_friction"), std::string::npos) << "base_friction was screened: " << r.reason;
  CalibrationReport whole = named_report(0.2, 0.14, 0.27, 0.10, 0.03, true);
  apply_verdict_rules(candidate_library(), whole);
  EXPECT_EQ(whole.reason.find("not screened"), std::string::npos) << whole.reason;
}

TEST(VerdictRules, OtherVerdictsAreLeftAlone) {
  CalibrationReport r = named_report(0.0, 0.0, 0.1, 0.2, 0.3, false);
  r.kind = VerdictKind::calibration_drift;
  apply_verdict_rules(candidate_library(), r);
  EXPECT_EQ(r.kind, VerdictKind::calibration_drift);
  EXPECT_TRUE(r.rules.empty());
}

}  // namespace
}  // namespace scree::calibrate
