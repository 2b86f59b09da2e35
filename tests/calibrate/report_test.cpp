// The calibration report: its JSON against schemas/calibration.schema.json, the keys scripts rely
// on, the Markdown report and its figures, and the scree-sim calibrate command line.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "../observables/schema_check.hpp"
#include "calibrate/report_json.hpp"
#include "calibrate/report_markdown.hpp"
#include "spec/job_spec_json.hpp"
#include "trial_runner.hpp"

namespace scree::calibrate {
namespace {

nlohmann::json load_schema() {
  std::ifstream in(SCREE_CALIBRATION_SCHEMA_PATH);
  return nlohmann::json::parse(in);
}

TEST(CalibrationReport, JsonFollowsTheSchemaAndCarriesTheFixedKeys) {
  testing::Trial t;
  t.hidden = "cohesion";
  t.value = 2e4;
  t.index = 1;
  const testing::TrialOutcome o = testing::run_trial(t);
  const nlohmann::json j = to_json(o.report);
  scree::testing::SchemaCheck check(load_schema());
  const auto problems = check.check(j);
  for (const auto& p : problems) ADD_FAILURE() << p;
  EXPECT_EQ(j["verdict"]["kind"], "named");
  EXPECT_EQ(j["verdict"]["effects"], nlohmann::json::array({"cohesion"}));
  EXPECT_TRUE(j["verdict"]["values"]["cohesion"]["value"].is_number());
  for (const char* gap : {"gap_before", "gap_after"}) {
    for (const char* curve : {"all", "large", "small"}) {
      EXPECT_TRUE(j[gap]["w1_m"][curve].is_number()) << gap << " " << curve;
      EXPECT_TRUE(j[gap]["rmse_percent"][curve].is_number()) << gap << " " << curve;
    }
    EXPECT_TRUE(j[gap]["runout_error_m"].is_number());
  }
  EXPECT_LT(j["gap_after"]["w1_m"]["all"].get<double>(), 0.5 * j["gap_before"]["w1_m"]["all"].get<double>());
  EXPECT_TRUE(j["noise"]["default_flagged"].get<bool>());
}

TEST(CalibrationReport, MarkdownHasTheVerdictTablesAndFigures) {
  testing::Trial t;
  t.index = 8;
  t.holdout = false;
  const testing::TrialOutcome o = testing::run_trial(t);
  const MarkdownReport md = render_markdown(o.report, "r");
  EXPECT_NE(md.markdown.find("**Verdict: "), std::string::npos);
  EXPECT_NE(md.markdown.find("## Candidates"), std::string::npos);
  EXPECT_NE(md.markdown.find("## Provenance"), std::string::npos);
  ASSERT_EQ(md.files.size(), 2u);
  for (const auto& [name, svg] : md.files) {
    EXPECT_NE(md.markdown.find(name), std::string::npos) << name;
    EXPECT_NE(svg.find("<svg"), std::string::npos);
  }
}

TEST(CalibrateCli, WritesTheReportsAndRejectsUnknownCandidates) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("scree_cal_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  testing::Trial t;
  t.hidden = "cohesion";
  t.value = 2e4;
  const MeasuredExperiment m = testing::synthetic_data(t, testing::standin_base(), 4242);
  nlohmann::json exp = {{"name", "cli trial"}, {"lab", "synthetic"}, {"date", "2026-12-15"}, {"runout_m", m.runout_m}};
  exp["deposit"] = {{"x_m", m.deposit.x_m}, {"cumulative_percent", m.deposit.cumulative_percent}};
  std::ofstream(dir / "exp.json") << exp.dump();
  std::ofstream(dir / "job.json") << to_json(testing::standin_base()).dump();
  const std::string base = std::string(SCREE_SIM_PATH) + " calibrate --experiment " + (dir / "exp.json").string() +
                           " --base " + (dir / "job.json").string() + " --simulator standin --out " +
                           (dir / "report.json").string();
  ASSERT_EQ(std::system((base + " --threads 2 > /dev/null").c_str()), 0);
  std::ifstream in(dir / "report.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["verdict"]["kind"], "named");
  EXPECT_EQ(j["verdict"]["effects"][0], "cohesion");
  EXPECT_TRUE(std::filesystem::exists(dir / "report.md"));
  EXPECT_TRUE(std::filesystem::exists(dir / "report-curves.svg"));
  const int bad = std::system((base + " --candidates cohesion,viscosity 2> " + (dir / "err.txt").string()).c_str());
  EXPECT_EQ(WEXITSTATUS(bad), 2);
  std::ifstream err(dir / "err.txt");
  const std::string text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("/candidates/1"), std::string::npos) << text;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace scree::calibrate
