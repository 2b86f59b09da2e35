// The repose section of the job spec: every rule rejects its bad field at its pointer with a
// message that says what is allowed, each scenario rejects the other's sections, every problem
// is reported at once, and to_json round-trips.
#include <gtest/gtest.h>

#include <string>

#include "spec/job_spec_json.hpp"

namespace scree {
namespace {

using nlohmann::json;

// One species of 10-20 mm grains: the automatic cylinder is 0.2 m wide.
json minimal_repose() {
  return json::parse(R"({"scenario": "repose",
    "species": [{"name": "small", "mass_kg": 10, "diameter_min_m": 0.01, "diameter_max_m": 0.02}]})");
}

struct RuleCase {
  const char* rule;
  const char* at;       // pointer to set in the minimal repose document
  const char* value;    // JSON text of the value
  const char* pointer;  // expected error pointer
  const char* message;  // expected error message
};

void PrintTo(const RuleCase& c, std::ostream* os) { *os << c.rule; }

class ReposeRuleTest : public testing::TestWithParam<RuleCase> {};

TEST_P(ReposeRuleTest, RejectsTheBadFieldWithItsPointer) {
  const RuleCase& c = GetParam();
  json doc = minimal_repose();
  doc[json::json_pointer(c.at)] = json::parse(c.value);
  const ParseResult result = parse_job_spec(doc);
  EXPECT_FALSE(result.spec.has_value());
  ASSERT_EQ(result.errors.size(), 1u) << format_field_errors(result.errors);
  EXPECT_EQ(result.errors[0].pointer, c.pointer);
  EXPECT_EQ(result.errors[0].message, c.message);
}

INSTANTIATE_TEST_SUITE_P(
    Rules, ReposeRuleTest,
    testing::Values(
        RuleCase{"scenario_enum", "/scenario", "\"heap\"", "/scenario", "must be one of \"flume\", \"repose\""},
        RuleCase{"scenario_string", "/scenario", "1", "/scenario", "must be a string"},
        RuleCase{"repose_object", "/repose", "[]", "/repose", "must be an object"},
        RuleCase{"flume_under_repose", "/flume", "{}", "/flume",
                 "allowed only with \"scenario\": \"flume\" (a repose test has no flume)"},
        RuleCase{"observables_under_repose", "/observables", "{}", "/observables",
                 "allowed only with \"scenario\": \"flume\" (a repose test has no flume)"},
        RuleCase{"unknown_field", "/repose/cylinder_diamter_m", "0.2", "/repose/cylinder_diamter_m", "unknown field"},
        RuleCase{"cylinder_diameter_negative", "/repose/cylinder_diameter_m", "-0.1", "/repose/cylinder_diameter_m",
                 "must be >= 0"},
        RuleCase{"cylinder_smaller_than_grains", "/repose/cylinder_diameter_m", "0.03", "/repose/cylinder_diameter_m",
                 "must be >= 2 x the largest grain diameter (0.04 m), or 0 (automatic: 10 x); a heap needs many "
                 "grains across"},
        RuleCase{"cylinder_smaller_than_one_grain", "/repose/cylinder_diameter_m", "0.015",
                 "/repose/cylinder_diameter_m",
                 "must be >= 2 x the largest grain diameter (0.04 m), or 0 (automatic: 10 x); a heap needs many "
                 "grains across"},
        RuleCase{"cylinder_height_negative", "/repose/cylinder_height_m", "-1", "/repose/cylinder_height_m",
                 "must be >= 0"},
        RuleCase{"cylinder_lower_than_a_grain", "/repose/cylinder_height_m", "0.01", "/repose/cylinder_height_m",
                 "must be >= the largest grain diameter (0.02 m), or 0 (automatic: as tall as the loose fill)"},
        RuleCase{"sides_too_few", "/repose/cylinder_sides", "7", "/repose/cylinder_sides",
                 "must be an integer in [8, 128]"},
        RuleCase{"sides_too_many", "/repose/cylinder_sides", "129", "/repose/cylinder_sides",
                 "must be an integer in [8, 128]"},
        RuleCase{"sides_integer", "/repose/cylinder_sides", "12.5", "/repose/cylinder_sides",
                 "must be a non-negative integer"},
        RuleCase{"lift_speed_negative", "/repose/lift_speed_m_s", "-0.05", "/repose/lift_speed_m_s", "must be >= 0"},
        RuleCase{"lift_speed_number", "/repose/lift_speed_m_s", "\"fast\"", "/repose/lift_speed_m_s",
                 "must be a number"},
        RuleCase{"plate_negative", "/repose/plate_diameter_m", "-1", "/repose/plate_diameter_m", "must be >= 0"},
        RuleCase{"plate_not_wider_than_cylinder", "/repose/plate_diameter_m", "0.2", "/repose/plate_diameter_m",
                 "must be > the cylinder diameter (0.2 m), or 0 (automatic: 4 x the cylinder)"},
        RuleCase{"base_kind", "/repose/base/kind", "\"rough\"", "/repose/base/kind",
                 "must be one of \"particles\", \"flat\""},
        RuleCase{"base_diameter_positive", "/repose/base/diameter_m", "0", "/repose/base/diameter_m", "must be > 0"},
        RuleCase{"base_coarser_than_the_heap", "/repose/base/diameter_m", "0.06", "/repose/base/diameter_m",
                 "must be <= a quarter of the cylinder diameter (0.05 m): the plate's roughness must be finer than "
                 "the heap"},
        RuleCase{"base_unknown", "/repose/base/roughness", "1", "/repose/base/roughness", "unknown field"},
        RuleCase{"sectors_too_few", "/repose/fit/sectors", "1", "/repose/fit/sectors", "must be an integer in [2, 64]"},
        RuleCase{"sectors_too_many", "/repose/fit/sectors", "65", "/repose/fit/sectors",
                 "must be an integer in [2, 64]"},
        RuleCase{"bin_width_negative", "/repose/fit/bin_width_m", "-0.01", "/repose/fit/bin_width_m", "must be >= 0"},
        RuleCase{"flank_low_range", "/repose/fit/flank_low_fraction", "1", "/repose/fit/flank_low_fraction",
                 "must be in [0, 1)"},
        RuleCase{"flank_high_range", "/repose/fit/flank_high_fraction", "0", "/repose/fit/flank_high_fraction",
                 "must be in (0, 1]"},
        RuleCase{"flank_high_above_low", "/repose/fit/flank_high_fraction", "0.1", "/repose/fit/flank_high_fraction",
                 "must be > flank_low_fraction (0.15): the flank lies between them"},
        RuleCase{"fit_unknown", "/repose/fit/method", "\"eyeball\"", "/repose/fit/method", "unknown field"}));

TEST(ReposeSpec, TheReposeSectionIsAnErrorUnderTheFlume) {
  json doc = minimal_repose();
  doc.erase("scenario");
  doc["repose"] = {{"lift_speed_m_s", 0.05}};
  const ParseResult result = parse_job_spec(doc);
  ASSERT_EQ(result.errors.size(), 1u) << format_field_errors(result.errors);
  EXPECT_EQ(result.errors[0].pointer, "/repose");
  EXPECT_EQ(result.errors[0].message, "allowed only with \"scenario\": \"repose\"");
  doc["scenario"] = "flume";
  EXPECT_FALSE(parse_job_spec(doc).spec.has_value());
}

TEST(ReposeSpec, EveryProblemIsReportedAtOnce) {
  json doc = minimal_repose();
  doc["flume"] = json::object();
  doc["repose"] = {{"cylinder_sides", 3},
                   {"lift_speed_m_s", -1},
                   {"base", {{"kind", "rough"}}},
                   {"fit", {{"flank_low_fraction", 0.9}, {"flank_high_fraction", 0.5}}}};
  doc["species"][0]["mass_kg"] = -1;
  const ParseResult result = parse_job_spec(doc);
  std::vector<std::string> pointers;
  for (const FieldError& e : result.errors) pointers.push_back(e.pointer);
  EXPECT_EQ(pointers,
            (std::vector<std::string>{"/species/0/mass_kg", "/repose/cylinder_sides", "/repose/lift_speed_m_s",
                                      "/repose/base/kind", "/repose/fit/flank_high_fraction", "/flume"}))
      << format_field_errors(result.errors);
}

// Sizes against the grains are checked only on valid species: a broken species is one error, not
// a cascade of size complaints.
TEST(ReposeSpec, SizeRulesWaitForValidSpecies) {
  json doc = minimal_repose();
  doc["species"][0]["diameter_max_m"] = 0.005;  // below diameter_min_m
  doc["repose"] = {{"cylinder_diameter_m", 0.001}};
  const ParseResult result = parse_job_spec(doc);
  ASSERT_EQ(result.errors.size(), 1u) << format_field_errors(result.errors);
  EXPECT_EQ(result.errors[0].pointer, "/species/0/diameter_min_m");
}

TEST(ReposeSpec, TheLargestSpeciesSetsTheSizeRules) {
  json doc = minimal_repose();
  doc["species"].push_back({{"name", "large"}, {"mass_kg", 30}, {"diameter_min_m", 0.04}, {"diameter_max_m", 0.06}});
  doc["repose"] = {{"cylinder_diameter_m", 0.1}};
  const ParseResult result = parse_job_spec(doc);
  ASSERT_EQ(result.errors.size(), 1u) << format_field_errors(result.errors);
  EXPECT_EQ(result.errors[0].pointer, "/repose/cylinder_diameter_m");
  EXPECT_NE(result.errors[0].message.find("(0.12 m)"), std::string::npos) << result.errors[0].message;
}

TEST(ReposeSpec, MinimalDocumentGetsTheDefaults) {
  const ParseResult result = parse_job_spec(minimal_repose());
  ASSERT_TRUE(result.spec.has_value()) << format_field_errors(result.errors);
  const JobSpec& spec = *result.spec;
  EXPECT_EQ(spec.scenario, "repose");
  EXPECT_EQ(spec.repose, ReposeSpec{});
  EXPECT_EQ(spec.repose.cylinder_sides, 24u);
  EXPECT_EQ(spec.repose.lift_speed_m_s, 0.1);
  EXPECT_EQ(spec.repose.base.kind, "particles");
  EXPECT_EQ(spec.repose.fit.sectors, 8u);
  EXPECT_EQ(spec.repose.fit.flank_low_fraction, 0.15);
  EXPECT_EQ(spec.repose.fit.flank_high_fraction, 0.85);
  const json doc = to_json(spec);
  EXPECT_EQ(doc["scenario"], "repose");
  EXPECT_TRUE(doc.contains("repose"));
  EXPECT_FALSE(doc.contains("flume"));
  EXPECT_FALSE(doc.contains("observables"));
}

TEST(ReposeSpec, AFlumeDocumentSaysItsScenarioAndHasNoReposeSection) {
  json doc = minimal_repose();
  doc.erase("scenario");
  const ParseResult result = parse_job_spec(doc);
  ASSERT_TRUE(result.spec.has_value());
  EXPECT_EQ(result.spec->scenario, "flume");
  const json out = to_json(*result.spec);
  EXPECT_EQ(out["scenario"], "flume");
  EXPECT_FALSE(out.contains("repose"));
  EXPECT_TRUE(out.contains("flume"));
}

TEST(ReposeSpec, RoundTripsThroughToJson) {
  json doc = minimal_repose();
  doc["repose"] = json::parse(R"({"cylinder_diameter_m": 0.25, "cylinder_height_m": 0.3, "cylinder_sides": 32,
      "lift_speed_m_s": 0, "plate_diameter_m": 0.9, "base": {"kind": "flat", "diameter_m": 0.02},
      "fit": {"sectors": 12, "bin_width_m": 0.02, "flank_low_fraction": 0.2, "flank_high_fraction": 0.8}})");
  doc["contact"] = {{"preset", "liggghts-3.8"}};
  const ParseResult first = parse_job_spec(doc);
  ASSERT_TRUE(first.spec.has_value()) << format_field_errors(first.errors);
  EXPECT_EQ(first.spec->repose.cylinder_sides, 32u);
  EXPECT_EQ(first.spec->repose.base.kind, "flat");
  EXPECT_EQ(first.spec->contact.tangential_coulomb, "spring_only");  // the preset applies as for the flume
  const ParseResult second = parse_job_spec(to_json(*first.spec));
  ASSERT_TRUE(second.spec.has_value()) << format_field_errors(second.errors);
  EXPECT_EQ(*second.spec, *first.spec);
}

}  // namespace
}  // namespace scree
