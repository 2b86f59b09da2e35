// The job validator: each rule rejects its bad field with the right pointer and message, all
// problems are reported at once, defaults are filled in, and to_json round-trips.
#include <gtest/gtest.h>

#include <string>

#include "spec/job_spec_json.hpp"
#include "spec_test_docs.hpp"

namespace scree {
namespace {

using nlohmann::json;

struct RuleCase {
  const char* rule;
  const char* at;       // pointer in the minimal document to set (or remove)
  const char* value;    // JSON text of the new value; nullptr removes the field
  const char* pointer;  // expected error pointer
  const char* message;  // expected error message
};

void PrintTo(const RuleCase& c, std::ostream* os) { *os << c.rule; }

class RuleTest : public testing::TestWithParam<RuleCase> {};

TEST_P(RuleTest, RejectsTheBadFieldWithItsPointer) {
  const RuleCase& c = GetParam();
  json doc = test::minimal_doc();
  const json::json_pointer at(c.at);
  if (c.value == nullptr) {
    doc[at.parent_pointer()].erase(at.back());
  } else if (at.empty()) {
    doc = json::parse(c.value);
  } else {
    doc[at] = json::parse(c.value);
  }
  const ParseResult result = parse_job_spec(doc);
  EXPECT_FALSE(result.spec.has_value());
  ASSERT_EQ(result.errors.size(), 1u) << format_field_errors(result.errors);
  EXPECT_EQ(result.errors[0].pointer, c.pointer);
  EXPECT_EQ(result.errors[0].message, c.message);
}

const char* const kSieve = R"({"name": "s", "mass_kg": 1, "distribution": "sieve", "sieve_classes": [
    {"diameter_min_m": 0.01, "diameter_max_m": 0.02, "mass_fraction": 0.5},
    {"diameter_min_m": 0.02, "diameter_max_m": 0.04, "mass_fraction": 0.5}]})";

INSTANTIATE_TEST_SUITE_P(
    Rules, RuleTest,
    testing::Values(
        RuleCase{"document_not_object", "", "[1]", "", "must be an object"},
        RuleCase{"species_required", "/species", nullptr, "/species", "required"},
        RuleCase{"species_not_empty", "/species", "[]", "/species", "must have at least one species"},
        RuleCase{"species_array", "/species", "{}", "/species", "must be an array"},
        RuleCase{"species_entry_object", "/species/0", "3", "/species/0", "must be an object"},
        RuleCase{"unknown_top_level", "/nmae", "\"x\"", "/nmae", "unknown field"},
        RuleCase{"unknown_nested", "/flume/segmentz", "[]", "/flume/segmentz", "unknown field"},
        RuleCase{"unknown_key_escaped", "/run/a~1b", "1", "/run/a~1b", "unknown field"},
        RuleCase{"name_non_empty", "/name", "\"\"", "/name", "must be a non-empty string"},
        RuleCase{"name_string", "/name", "7", "/name", "must be a string"},
        RuleCase{"tags_strings", "/tags", "[\"a\", 2]", "/tags/1", "must be a non-empty string"},
        RuleCase{"species_name_required", "/species/0/name", nullptr, "/species/0/name", "required"},
        RuleCase{"species_name_pattern", "/species/0/name", "\"big one\"", "/species/0/name",
                 "must match [A-Za-z0-9_-]+ (letters, digits, '_' and '-', not empty)"},
        RuleCase{"species_names_unique", "/species/1",
                 R"({"name": "small", "mass_kg": 1, "diameter_min_m": 0.04, "diameter_max_m": 0.06})",
                 "/species/1/name", "must be unique: \"small\" is also the name of /species/0"},
        RuleCase{"mass_positive", "/species/0/mass_kg", "0", "/species/0/mass_kg", "must be > 0"},
        RuleCase{"mass_number", "/species/0/mass_kg", "\"60\"", "/species/0/mass_kg", "must be a number"},
        RuleCase{"density_positive", "/species/0/density_kg_m3", "-2650", "/species/0/density_kg_m3", "must be > 0"},
        RuleCase{"diameter_positive", "/species/0/diameter_min_m", "0", "/species/0/diameter_min_m", "must be > 0"},
        RuleCase{"diameter_min_below_max", "/species/0/diameter_min_m", "0.02", "/species/0/diameter_min_m",
                 "must be < diameter_max_m (0.02)"},
        RuleCase{"uniform_needs_range", "/species/0/diameter_max_m", nullptr, "/species/0/diameter_max_m", "required"},
        RuleCase{"distribution_choice", "/species/0/distribution", "\"lognormal\"", "/species/0/distribution",
                 "must be one of \"uniform\", \"sieve\""},
        RuleCase{"uniform_no_classes", "/species/0/sieve_classes",
                 R"([{"diameter_min_m": 0.01, "diameter_max_m": 0.02, "mass_fraction": 1}])",
                 "/species/0/sieve_classes", "must be empty unless distribution is \"sieve\""},
        RuleCase{"sieve_needs_classes", "/species/0/distribution", "\"sieve\"", "/species/0/sieve_classes",
                 "required (distribution \"sieve\")"},
        RuleCase{"sieve_classes_not_empty", "/species/0",
                 R"({"name": "s", "mass_kg": 1, "distribution": "sieve", "sieve_classes": []})",
                 "/species/0/sieve_classes", "must have at least one class (distribution \"sieve\")"},
        RuleCase{"material_modulus_positive", "/material/youngs_modulus_pa", "0", "/material/youngs_modulus_pa",
                 "must be > 0"},
        RuleCase{"poisson_range", "/material/poisson_ratio", "0.5", "/material/poisson_ratio", "must be in (-1, 0.5)"},
        RuleCase{"species_poisson_range", "/species/0/material", R"({"poisson_ratio": -1})",
                 "/species/0/material/poisson_ratio", "must be in (-1, 0.5)"},
        RuleCase{"species_material_unknown", "/species/0/material", R"({"density": 1})", "/species/0/material/density",
                 "unknown field"},
        RuleCase{"shape_clump_in_library", "/species/0/shape", R"({"clump": "cube"})", "/species/0/shape/clump",
                 "names no clump shape of the library (sphere, elongated, rod, flat, angular)"},
        RuleCase{"shape_one_of_two", "/species/0/shape",
                 R"({"clump": "rod", "spheres": [{"center_m": [0, 0, 0], "radius_m": 1}]})", "/species/0/shape",
                 "must give exactly one of clump (a library shape: sphere, elongated, rod, flat, angular) and spheres "
                 "(a shape of one's own)"},
        RuleCase{"shape_spheres_one_body", "/species/0/shape",
                 R"({"spheres": [{"center_m": [0, 0, 0], "radius_m": 1}, {"center_m": [1.97, 0, 0], "radius_m": 1}]})",
                 "/species/0/shape/spheres/1",
                 "does not overlap the rest of the clump by at least 5 % of the smaller radius: the spheres would not "
                 "make one body"},
        RuleCase{"shape_sphere_radius_positive", "/species/0/shape",
                 R"({"spheres": [{"center_m": [0, 0, 0], "radius_m": 0}]})", "/species/0/shape/spheres/0/radius_m",
                 "must be > 0"},
        RuleCase{"shape_sphere_centre_finite", "/species/0/shape",
                 R"({"spheres": [{"center_m": [0, "x", 0], "radius_m": 1}]})", "/species/0/shape/spheres/0/center_m/1",
                 "must be a finite number (m)"},
        RuleCase{"restitution_above_zero", "/contact/flow_base/restitution", "0", "/contact/flow_base/restitution",
                 "must be in (0, 1]"},
        RuleCase{"restitution_at_most_one", "/contact/flow_flow/restitution", "1.01", "/contact/flow_flow/restitution",
                 "must be in (0, 1]"},
        RuleCase{"friction_non_negative", "/contact/flow_wall/friction", "-0.1", "/contact/flow_wall/friction",
                 "must be >= 0"},
        RuleCase{"rolling_friction_non_negative", "/contact/flow_flow/rolling_friction", "-1",
                 "/contact/flow_flow/rolling_friction", "must be >= 0"},
        RuleCase{"rolling_model_choice", "/contact/rolling_model", "\"epsd3\"", "/contact/rolling_model",
                 "must be one of \"none\", \"cdt\", \"epsd\", \"epsd2\""},
        RuleCase{"damping_choice", "/contact/damping", "\"exact\"", "/contact/damping",
                 "must be one of \"exact_no_pull\", \"exact_pull\", \"liggghts\", \"liggghts_no_pull\""},
        RuleCase{"tangential_coulomb_choice", "/contact/tangential_coulomb", "\"spring\"",
                 "/contact/tangential_coulomb", "must be one of \"spring_and_dashpot\", \"spring_only\""},
        RuleCase{"history_projection_choice", "/contact/history_projection", "\"rotate\"",
                 "/contact/history_projection", "must be one of \"keep_length\", \"liggghts\""},
        RuleCase{"rayleigh_fraction_range", "/run/rayleigh_fraction", "0.6", "/run/rayleigh_fraction",
                 "must be in (0, 0.5]"},
        RuleCase{"rayleigh_fraction_positive", "/run/rayleigh_fraction", "0", "/run/rayleigh_fraction",
                 "must be in (0, 0.5]"},
        RuleCase{"integrator_choice", "/run/integrator", "\"verlet\"", "/run/integrator",
                 "must be one of \"synchronized_verlet\", \"velocity_verlet\", \"synchronized_implicit_damping\""},
        RuleCase{"flume_object", "/flume", "\"long\"", "/flume", "must be an object"},
        RuleCase{"width_number", "/flume/width_m", "\"wide\"", "/flume/width_m", "must be a number"},
        RuleCase{"width_positive", "/flume/width_m", "0", "/flume/width_m", "must be > 0"},
        RuleCase{"side_wall_positive", "/flume/side_wall_height_m", "-1", "/flume/side_wall_height_m", "must be > 0"},
        RuleCase{"segments_not_empty", "/flume/segments", "[]", "/flume/segments", "must have at least one segment"},
        RuleCase{"segment_length_required", "/flume/segments", R"([{"angle_deg": 0}])", "/flume/segments/0/length_m",
                 "required"},
        RuleCase{"segment_angle_range", "/flume/segments", R"([{"length_m": 1, "angle_deg": 90}, {"length_m": 3}])",
                 "/flume/segments/0/angle_deg", "must be in [0, 90)"},
        RuleCase{"last_segment_horizontal", "/flume/segments",
                 R"([{"length_m": 1, "angle_deg": 30}, {"length_m": 3, "angle_deg": 5}])",
                 "/flume/segments/1/angle_deg",
                 "must be 0: the last segment is the horizontal runout channel (x = 0 at its start)"},
        RuleCase{"tank_length_positive", "/flume/tank/length_m", "0", "/flume/tank/length_m", "must be > 0"},
        RuleCase{"tank_floor_choice", "/flume/tank/floor", "\"flat\"", "/flume/tank/floor",
                 "must be one of \"continue_slope\", \"horizontal\""},
        RuleCase{"gate_time_non_negative", "/flume/tank/gate_open_time_s", "-1", "/flume/tank/gate_open_time_s",
                 "must be >= 0"},
        RuleCase{"base_kind_choice", "/flume/base/kind", "\"spheres\"", "/flume/base/kind",
                 "must be one of \"particles\", \"flat\""},
        RuleCase{"base_diameter_positive", "/flume/base/diameter_m", "0", "/flume/base/diameter_m", "must be > 0"},
        RuleCase{"seed_non_negative", "/run/seed", "-1", "/run/seed", "must be a non-negative integer"},
        RuleCase{"seed_integer", "/run/seed", "1.5", "/run/seed", "must be a non-negative integer"},
        RuleCase{"seed_fits_64_bits", "/run/seed", "18446744073709551616", "/run/seed",
                 "must be a non-negative integer"},
        RuleCase{"end_time_positive", "/run/end_time_s", "0", "/run/end_time_s", "must be > 0"},
        RuleCase{"time_step_non_negative", "/run/time_step_s", "-1e-6", "/run/time_step_s", "must be >= 0"},
        RuleCase{"output_interval_positive", "/run/output_interval_s", "0", "/run/output_interval_s", "must be > 0"},
        RuleCase{"output_interval_within_run", "/run/output_interval_s", "11", "/run/output_interval_s",
                 "must be <= end_time_s (10)"},
        RuleCase{"at_rest_speed_positive", "/run/at_rest/max_speed_m_s", "0", "/run/at_rest/max_speed_m_s",
                 "must be > 0"},
        RuleCase{"deposit_bin_positive", "/observables/deposit_bin_width_m", "0", "/observables/deposit_bin_width_m",
                 "must be > 0"},
        RuleCase{"segregation_bin_positive", "/observables/segregation_bin_width_m", "-0.5",
                 "/observables/segregation_bin_width_m", "must be > 0"},
        RuleCase{"stations_numbers", "/observables/stations_x_m", "[1, null]", "/observables/stations_x_m/1",
                 "must be a finite number"}),
    [](const testing::TestParamInfo<RuleCase>& info) { return std::string(info.param.rule); });

// Sieve rules need a valid sieve species to start from.
struct SieveCase {
  const char* rule;
  const char* at;  // relative to /species/0
  const char* value;
  const char* pointer;
  const char* message;
};

class SieveRuleTest : public testing::TestWithParam<SieveCase> {};

TEST_P(SieveRuleTest, RejectsTheBadFieldWithItsPointer) {
  const SieveCase& c = GetParam();
  json doc = test::minimal_doc();
  doc["species"][0] = json::parse(kSieve);
  ASSERT_TRUE(parse_job_spec(doc).spec.has_value());
  doc["species"][0][json::json_pointer(c.at)] = json::parse(c.value);
  const ParseResult result = parse_job_spec(doc);
  ASSERT_EQ(result.errors.size(), 1u) << format_field_errors(result.errors);
  EXPECT_EQ(result.errors[0].pointer, c.pointer);
  EXPECT_EQ(result.errors[0].message, c.message);
}

INSTANTIATE_TEST_SUITE_P(
    Sieve, SieveRuleTest,
    testing::Values(
        SieveCase{"overlap", "/sieve_classes/1/diameter_min_m", "0.015", "/species/0/sieve_classes/1/diameter_min_m",
                  "must be >= diameter_max_m (0.02) of sieve class 0: classes must not overlap"},
        SieveCase{"overlap_unsorted", "/sieve_classes/0",
                  R"({"diameter_min_m": 0.03, "diameter_max_m": 0.05, "mass_fraction": 0.5})",
                  "/species/0/sieve_classes/0/diameter_min_m",
                  "must be >= diameter_max_m (0.04) of sieve class 1: classes must not overlap"},
        SieveCase{"fractions_sum_to_one", "/sieve_classes/1/mass_fraction", "0.4", "/species/0/sieve_classes",
                  "mass fractions must sum to 1 (within 1e-6); they sum to 0.9"},
        SieveCase{"fraction_range", "/sieve_classes/1/mass_fraction", "-0.5",
                  "/species/0/sieve_classes/1/mass_fraction", "must be in [0, 1]"},
        SieveCase{"class_min_below_max", "/sieve_classes/1/diameter_max_m", "0.02",
                  "/species/0/sieve_classes/1/diameter_min_m", "must be < diameter_max_m (0.02)"},
        SieveCase{"class_fields_required", "/sieve_classes/1", R"({"diameter_min_m": 0.02, "diameter_max_m": 0.04})",
                  "/species/0/sieve_classes/1/mass_fraction", "required"},
        SieveCase{"envelope_min", "/diameter_min_m", "0.005", "/species/0/diameter_min_m",
                  "must equal the smallest sieve class diameter_min_m (0.01), or be omitted"},
        SieveCase{"envelope_max", "/diameter_max_m", "0.05", "/species/0/diameter_max_m",
                  "must equal the largest sieve class diameter_max_m (0.04), or be omitted"}),
    [](const testing::TestParamInfo<SieveCase>& info) { return std::string(info.param.rule); });

TEST(JobSpecParse, SieveSpeciesDerivesItsDiameterRange) {
  json doc = test::minimal_doc();
  doc["species"][0] = json::parse(kSieve);
  doc["species"][0]["sieve_classes"][1]["mass_fraction"] = 0.5 + 0.5e-6;  // within tolerance
  const ParseResult result = parse_job_spec(doc);
  ASSERT_TRUE(result.spec.has_value()) << format_field_errors(result.errors);
  EXPECT_EQ(result.spec->species[0].diameter_min_m, 0.01);
  EXPECT_EQ(result.spec->species[0].diameter_max_m, 0.04);
  ASSERT_EQ(result.spec->species[0].sieve_classes.size(), 2u);
  EXPECT_EQ(result.spec->species[0].sieve_classes[1].diameter_min_m, 0.02);
}

TEST(JobSpecParse, CollectsEveryErrorAtOnce) {
  json doc = test::minimal_doc();
  doc["species"][0]["diameter_min_m"] = 0.03;
  doc["species"][1] = {{"name", "small"}, {"mass_kg", -1}};
  doc["contact"]["flow_base"]["restitution"] = 2;
  doc["flume"]["segmentz"] = 1;
  doc["run"]["seed"] = "one";
  const ParseResult result = parse_job_spec(doc);
  EXPECT_FALSE(result.spec.has_value());
  for (const char* pointer :
       {"/species/0/diameter_min_m", "/species/1/mass_kg", "/species/1/diameter_min_m", "/species/1/diameter_max_m",
        "/species/1/name", "/contact/flow_base/restitution", "/flume/segmentz", "/run/seed"}) {
    EXPECT_TRUE(test::has_error_at(result.errors, pointer)) << pointer << "\n" << format_field_errors(result.errors);
  }
  EXPECT_EQ(result.errors.size(), 8u) << format_field_errors(result.errors);
}

TEST(JobSpecParse, MinimalDocumentGetsThePaperDefaults) {
  const ParseResult result = parse_job_spec(test::minimal_doc());
  ASSERT_TRUE(result.spec.has_value()) << format_field_errors(result.errors);
  JobSpec expected;
  SpeciesSpec small;
  small.name = "small";
  small.mass_kg = 60.0;
  small.diameter_min_m = 0.01;
  small.diameter_max_m = 0.02;
  expected.species = {small};
  EXPECT_EQ(*result.spec, expected);
  // Spot checks against the source study, in case the struct defaults drift.
  const JobSpec& s = *result.spec;
  EXPECT_EQ(s.material.youngs_modulus_pa, 1e9);
  EXPECT_EQ(s.material.poisson_ratio, 0.25);
  EXPECT_EQ(s.contact.flow_flow.friction, 0.5);
  EXPECT_EQ(s.contact.flow_base.friction, 0.18);
  EXPECT_EQ(s.contact.flow_flow.rolling_friction, 0.2);
  EXPECT_EQ(s.contact.flow_flow.restitution, 0.2);
  EXPECT_EQ(s.flume.base.diameter_m, 0.01);
  ASSERT_EQ(s.flume.segments.size(), 3u);
  EXPECT_EQ(s.flume.segments[0].angle_deg, 38.3);
  EXPECT_EQ(s.flume.segments[1].length_m, 1.5);
  EXPECT_EQ(s.flume.segments[2].angle_deg, 0.0);
  EXPECT_EQ(s.species[0].density_kg_m3, 2650.0);
  EXPECT_FALSE(s.species[0].material.has_value());
}

TEST(JobSpecParse, SpeciesMaterialOverrideInheritsOmittedFields) {
  json doc = test::minimal_doc();
  doc["material"] = {{"youngs_modulus_pa", 3e9}, {"poisson_ratio", 0.3}};
  doc["species"][0]["material"] = {{"poisson_ratio", 0.1}};
  const ParseResult result = parse_job_spec(doc);
  ASSERT_TRUE(result.spec.has_value()) << format_field_errors(result.errors);
  ASSERT_TRUE(result.spec->species[0].material.has_value());
  EXPECT_EQ(result.spec->species[0].material->youngs_modulus_pa, 3e9);
  EXPECT_EQ(result.spec->species[0].material->poisson_ratio, 0.1);
}

TEST(JobSpecParse, SeedAcceptsFull64BitsAndIntegralFloats) {
  json doc = test::minimal_doc();
  doc["run"]["seed"] = json::parse("18446744073709551615");
  ASSERT_TRUE(parse_job_spec(doc).spec.has_value());
  EXPECT_EQ(parse_job_spec(doc).spec->run.seed, 18446744073709551615ULL);
  doc["run"]["seed"] = json::parse("3.0");
  ASSERT_TRUE(parse_job_spec(doc).spec.has_value());
  EXPECT_EQ(parse_job_spec(doc).spec->run.seed, 3u);
}

TEST(JobSpecJson, RoundTripsAFullSpec) {
  const JobSpec spec = test::full_spec();
  const ParseResult direct = parse_job_spec(to_json(spec));
  ASSERT_TRUE(direct.spec.has_value()) << format_field_errors(direct.errors);
  EXPECT_EQ(*direct.spec, spec);
  const ParseResult through_text = parse_job_spec_text(to_json(spec).dump());
  ASSERT_TRUE(through_text.spec.has_value()) << format_field_errors(through_text.errors);
  EXPECT_EQ(*through_text.spec, spec);
}

TEST(JobSpecJson, RoundTripsTheMinimalSpec) {
  const JobSpec spec = *parse_job_spec(test::minimal_doc()).spec;
  const json doc = to_json(spec);
  EXPECT_EQ(doc["flume"]["segments"].size(), 3u);
  EXPECT_FALSE(doc["species"][0].contains("material"));
  const ParseResult again = parse_job_spec(doc);
  ASSERT_TRUE(again.spec.has_value()) << format_field_errors(again.errors);
  EXPECT_EQ(*again.spec, spec);
}

TEST(JobSpecText, MalformedJsonIsOneErrorAtTheRoot) {
  const ParseResult result = parse_job_spec_text("{\"species\": [\n  {\"name\": }");
  EXPECT_FALSE(result.spec.has_value());
  ASSERT_EQ(result.errors.size(), 1u);
  EXPECT_EQ(result.errors[0].pointer, "");
  EXPECT_EQ(result.errors[0].message.rfind("malformed JSON: parse error at line 2, column 12", 0), 0u)
      << result.errors[0].message;
}

// A number beyond a double is an out_of_range exception in nlohmann, not a parse_error: it once
// escaped parse_job_spec_text and `scree-sim validate` aborted (found by FuzzMutationRun.JobSpec).
TEST(JobSpecText, ANumberBeyondADoubleIsMalformedJsonNotACrash) {
  const ParseResult result = parse_job_spec_text("{\"run\": {\"end_time_s\": 1e309}}");
  EXPECT_FALSE(result.spec.has_value());
  ASSERT_EQ(result.errors.size(), 1u);
  EXPECT_EQ(result.errors[0].pointer, "");
  EXPECT_EQ(result.errors[0].message, "malformed JSON: number overflow parsing '1e309'");
}

TEST(JobSpecText, ValidTextParses) {
  const ParseResult result = parse_job_spec_text(test::minimal_doc().dump());
  ASSERT_TRUE(result.spec.has_value()) << format_field_errors(result.errors);
  EXPECT_EQ(result.spec->species[0].name, "small");
}

}  // namespace
}  // namespace scree

namespace scree {
namespace {

TEST(ModelPreset, Liggghts38SetsEveryChoiceWhereTheCodesDiffer) {
  nlohmann::json doc = test::minimal_doc();
  doc["contact"] = {{"preset", "liggghts-3.8"}};
  const ParseResult r = parse_job_spec(doc);
  ASSERT_TRUE(r.spec) << format_field_errors(r.errors);
  EXPECT_EQ(r.spec->contact.damping, "liggghts");
  EXPECT_EQ(r.spec->contact.tangential_coulomb, "spring_only");
  EXPECT_EQ(r.spec->contact.history_projection, "liggghts");
  EXPECT_EQ(r.spec->contact.rolling_model, "epsd2");
  EXPECT_EQ(r.spec->run.integrator, "velocity_verlet");
  // The coefficients are not model choices: the spec's (here the defaults) stay.
  EXPECT_EQ(r.spec->contact.flow_base.friction, 0.18);
  const ParseResult again = parse_job_spec(to_json(*r.spec));
  ASSERT_TRUE(again.spec) << format_field_errors(again.errors);
  EXPECT_EQ(*again.spec, *r.spec);
}

TEST(ModelPreset, ScreeLeavesTheDefaults) {
  const ParseResult r = parse_job_spec(test::minimal_doc());
  ASSERT_TRUE(r.spec);
  EXPECT_EQ(r.spec->contact.preset, "scree");
  EXPECT_EQ(r.spec->contact.damping, "exact_no_pull");
  EXPECT_EQ(r.spec->run.integrator, "synchronized_implicit_damping");
  EXPECT_EQ(effective_rayleigh_fraction(r.spec->run), 0.3);
}

// The automatic step's fraction follows the integrator unless the spec gives one; the preset's
// standard velocity Verlet keeps LIGGGHTS's 0.2.
TEST(RunSpec, TheAutomaticStepIsTheIntegratorsOwnFractionUnlessGiven) {
  RunSpec run;
  EXPECT_EQ(run.rayleigh_fraction, 0.0);
  EXPECT_EQ(effective_rayleigh_fraction(run), kImplicitDampingRayleighFraction);
  for (const char* scheme : {"synchronized_verlet", "velocity_verlet"}) {
    run.integrator = scheme;
    EXPECT_EQ(effective_rayleigh_fraction(run), kDefaultRayleighFraction) << scheme;
  }
  run.rayleigh_fraction = 0.15;
  EXPECT_EQ(effective_rayleigh_fraction(run), 0.15);
  nlohmann::json doc = test::minimal_doc();
  doc["contact"] = {{"preset", "liggghts-3.8"}};
  const ParseResult preset = parse_job_spec(doc);
  ASSERT_TRUE(preset.spec) << format_field_errors(preset.errors);
  EXPECT_EQ(effective_rayleigh_fraction(preset.spec->run), 0.2);
  EXPECT_FALSE(to_json(*preset.spec)["run"].contains("rayleigh_fraction"));
}

TEST(ModelPreset, AnExplicitChoiceThatContradictsItIsAnErrorAtItsPointer) {
  nlohmann::json doc = test::minimal_doc();
  doc["contact"] = {{"preset", "liggghts-3.8"}, {"damping", "exact_no_pull"}, {"tangential_coulomb", "spring_only"}};
  doc["run"] = {{"integrator", "synchronized_verlet"}};
  const ParseResult r = parse_job_spec(doc);
  EXPECT_FALSE(r.spec);
  ASSERT_EQ(r.errors.size(), 2u) << format_field_errors(r.errors);
  EXPECT_EQ(r.errors[0].pointer, "/contact/damping");
  EXPECT_NE(r.errors[0].message.find("conflicts with contact.preset \"liggghts-3.8\""), std::string::npos);
  EXPECT_EQ(r.errors[1].pointer, "/run/integrator");
}

TEST(ModelPreset, UnknownPresetIsRejected) {
  nlohmann::json doc = test::minimal_doc();
  doc["contact"] = {{"preset", "yade"}};
  const ParseResult r = parse_job_spec(doc);
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].pointer, "/contact/preset");
}

}  // namespace
}  // namespace scree
