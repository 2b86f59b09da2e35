#include <gtest/gtest.h>

#include "api/experiment_validation.hpp"
#include "experiment_doc.hpp"

namespace scree::server {
namespace {

bool has_pointer(const FieldErrors& errors, const std::string& pointer) {
  for (const auto& e : errors)
    if (e.pointer == pointer) return true;
  return false;
}

TEST(ExperimentValidation, AcceptsAValidDocument) {
  const FieldErrors errors = validate_experiment(test::experiment_doc());
  EXPECT_TRUE(errors.empty()) << format_field_errors(errors);
}

TEST(ExperimentValidation, ReportsEveryProblemWithItsPointer) {
  nlohmann::json doc = test::experiment_doc();
  doc.erase("lab");
  doc["date"] = "13/05/2021";
  doc["deposit"]["x_m"][2] = -1.45;                            // below the previous edge
  doc["deposit"]["cumulative_percent"]["all"][1] = 120.0;      // over 100 %
  doc["deposit"]["cumulative_percent"]["medium"] = {1, 2, 3};  // no such species
  doc["species"][0]["diameter_min_m"] = -0.01;                 // the job spec parser's rule
  doc["surprise"] = true;
  const FieldErrors errors = validate_experiment(doc);
  EXPECT_TRUE(has_pointer(errors, "/lab"));
  EXPECT_TRUE(has_pointer(errors, "/date"));
  EXPECT_TRUE(has_pointer(errors, "/deposit/x_m/2"));
  EXPECT_TRUE(has_pointer(errors, "/deposit/cumulative_percent/all/1"));
  EXPECT_TRUE(has_pointer(errors, "/deposit/cumulative_percent/medium"));
  EXPECT_TRUE(has_pointer(errors, "/species/0/diameter_min_m")) << format_field_errors(errors);
  EXPECT_TRUE(has_pointer(errors, "/surprise"));
}

TEST(ExperimentValidation, ChecksRepeatsAndCurveLengths) {
  nlohmann::json doc = test::experiment_doc();
  doc["repeats"] = {{{"x_m", {0.1, 0.2}}, {"cumulative_percent", {{"all", {10.0}}}}}};
  const FieldErrors errors = validate_experiment(doc);
  EXPECT_TRUE(has_pointer(errors, "/repeats/0/cumulative_percent/all")) << format_field_errors(errors);
}

}  // namespace
}  // namespace scree::server
