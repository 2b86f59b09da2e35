#include "report/experiment_document.hpp"

#include <gtest/gtest.h>

namespace scree::report {
namespace {

nlohmann::json measured() {
  return {
      {"name", "exp"},
      {"lab", "lab"},
      {"species", {{{"name", "large"}, {"mass_kg", 20.0}}, {{"name", "small"}, {"mass_kg", 40.0}}}},
      {"deposit", {{"x_m", {0.0, 0.2}}, {"cumulative_percent", {{"all", {10.0, nullptr}}, {"large", {0.0, 50.0}}}}}},
      {"runout_m", 1.25}};
}

TEST(ExperimentDocument, ParsesOneOrMany) {
  ExperimentParse parsed = parse_experiments(measured());
  ASSERT_TRUE(parsed.errors.empty());
  ASSERT_EQ(parsed.experiments.size(), 1u);
  const Experiment& e = parsed.experiments[0];
  EXPECT_EQ(e.name, "exp");
  ASSERT_TRUE(e.mass_fraction_large);
  EXPECT_NEAR(*e.mass_fraction_large, 1.0 / 3.0, 1e-12);
  EXPECT_EQ(e.runout_m, 1.25);
  EXPECT_EQ(e.x_m, (std::vector<double>{0.0, 0.2}));
  EXPECT_EQ(e.cumulative_percent.at("all"), (svg::Values{10.0, std::nullopt}));
  EXPECT_EQ(e.cumulative_percent.at("large"), (svg::Values{0.0, 50.0}));
  parsed = parse_experiments(nlohmann::json::array({measured(), measured()}));
  EXPECT_EQ(parsed.experiments.size(), 2u);
}

TEST(ExperimentDocument, WithoutSpeciesPhiIsUnknown) {
  nlohmann::json doc = measured();
  doc.erase("species");
  const ExperimentParse parsed = parse_experiments(doc);
  ASSERT_EQ(parsed.experiments.size(), 1u);
  EXPECT_FALSE(parsed.experiments[0].mass_fraction_large);
}

TEST(ExperimentDocument, ReportsBadFieldsWithPointers) {
  nlohmann::json bad = measured();
  bad["species"][1]["mass_kg"] = -1.0;
  bad["deposit"]["cumulative_percent"]["a/b"] = {1.0};
  bad["runout_m"] = "far";
  const ExperimentParse parsed = parse_experiments(nlohmann::json::array({bad}));
  EXPECT_TRUE(parsed.experiments.empty());
  ASSERT_EQ(parsed.errors.size(), 3u);
  EXPECT_EQ(parsed.errors[0].pointer, "/0/species/1/mass_kg");
  EXPECT_EQ(parsed.errors[1].pointer, "/0/runout_m");
  EXPECT_EQ(parsed.errors[2].pointer, "/0/deposit/cumulative_percent/a~1b");
  EXPECT_EQ(parse_experiments(nlohmann::json::object()).errors.at(0).pointer, "/deposit");
  EXPECT_EQ(parse_experiments(nlohmann::json(3)).errors.at(0).pointer, "");
}

}  // namespace
}  // namespace scree::report
