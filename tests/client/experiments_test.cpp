// scree experiment add|list|show, scree compare and scree plot --experiment against a real server.
#include <gtest/gtest.h>

#include <sstream>

#include "server_fixture.hpp"

namespace scree::client::test {
namespace {

using ClientExperiments = ClientServerTest;

std::string add_experiment(const nlohmann::json& doc, const std::string& file) {
  const ClientRun run = ClientServerTest::experiment_add(doc, file);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return run.out.substr(0, run.out.find('\n'));
}

TEST_F(ClientExperiments, AddListAndShow) {
  const std::string id = add_experiment(experiment_doc(), "exp.json");
  ASSERT_FALSE(id.empty());
  EXPECT_GT(std::stoll(id), 0);
  nlohmann::json other = experiment_doc();
  other["lab"] = "other lab";
  other["name"] = "second";
  add_experiment(other, "exp2.json");

  const ClientRun list = client({"experiment", "list"});
  ASSERT_EQ(list.exit_code, 0) << list.err;
  EXPECT_EQ(list.out.rfind("ID  NAME", 0), 0u) << list.out;
  EXPECT_NE(list.out.find("phi_l 33 run 1"), std::string::npos) << list.out;
  EXPECT_NE(list.out.find("second"), std::string::npos) << list.out;
  const ClientRun by_lab = client({"--json", "experiment", "list", "--lab", "test lab"});
  ASSERT_EQ(by_lab.exit_code, 0) << by_lab.err;
  const auto items = nlohmann::json::parse(by_lab.out)["items"];
  ASSERT_EQ(items.size(), 1u) << by_lab.out;
  EXPECT_EQ(std::to_string(items[0]["id"].get<long long>()), id);

  const ClientRun show = client({"experiment", "show", id});
  ASSERT_EQ(show.exit_code, 0) << show.err;
  EXPECT_NE(show.out.find("lab       test lab"), std::string::npos) << show.out;
  EXPECT_NE(show.out.find("large 1 kg, small 2 kg"), std::string::npos) << show.out;
  EXPECT_NE(show.out.find("X_M   CUMULATIVE_all_%"), std::string::npos) << show.out;
  EXPECT_NE(show.out.find("-1.2"), std::string::npos) << show.out;
  const ClientRun json = client({"--json", "experiment", "show", id});
  EXPECT_EQ(nlohmann::json::parse(json.out)["runout_m"].get<double>(), -1.15);

  EXPECT_EQ(client({"experiment", "show", "424242"}).exit_code, 1);  // 404
  EXPECT_EQ(client({"experiment", "frobnicate"}).exit_code, 2);
}

TEST_F(ClientExperiments, InvalidExperimentIsShownFieldByField) {
  nlohmann::json bad = experiment_doc();
  bad["deposit"]["cumulative_percent"]["all"] = {50.0, 40.0, 80.0, 100.0};  // decreasing
  bad.erase("lab");
  const ClientRun run = experiment_add(bad, "bad.json");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("HTTP 422"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("\n  /deposit/cumulative_percent/all"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("\n  /lab: "), std::string::npos) << run.err;
}

TEST_F(ClientExperiments, CompareShowsTheGapTable) {
  ASSERT_EQ(finished_job().exit_code, 0) << finished_job().err;
  const std::string eid = add_experiment(experiment_doc(), "exp.json");
  const ClientRun run = client({"compare", finished_job_id(), eid});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("CURVE  RMSE_%"), std::string::npos) << run.out;
  for (const char* curve : {"\nall  ", "\nlarge  ", "\nsmall  "})
    EXPECT_NE(run.out.find(curve), std::string::npos) << curve;
  EXPECT_NE(run.out.find("\nfront   -1.15"), std::string::npos) << run.out;

  const ClientRun json = client({"--json", "compare", finished_job_id(), eid});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto doc = nlohmann::json::parse(json.out);
  EXPECT_EQ(doc["curves"]["all"]["points"], 4);
  EXPECT_GE(doc["curves"]["all"]["rmse_percent"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(doc["runout"]["measured_m"].get<double>(), -1.15);
  EXPECT_EQ(client({"compare", finished_job_id()}).exit_code, 2);
}

TEST_F(ClientExperiments, PlotOverlaysTheMeasuredCurves) {
  ASSERT_EQ(finished_job().exit_code, 0) << finished_job().err;
  const std::string eid = add_experiment(experiment_doc(), "exp.json");
  const std::string plain = (dir() / "plain.svg").string(), overlaid = (dir() / "measured.svg").string();
  ASSERT_EQ(client({"plot", finished_job_id(), "--out", plain}).exit_code, 0);
  const ClientRun run = client({"plot", finished_job_id(), "--experiment", eid, "--out", overlaid});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string a = read_file(plain), b = read_file(overlaid);
  EXPECT_TRUE(xml_elements_balanced(b));
  auto series = [](const std::string& svg) {
    std::size_t n = 0;
    for (std::size_t i = svg.find("class=\"series\""); i != std::string::npos; i = svg.find("class=\"series\"", i + 1))
      ++n;
    return n;
  };
  EXPECT_EQ(series(b), series(a) + 3) << "measured all, large and small";
  EXPECT_NE(b.find("phi_l 33 run 1"), std::string::npos);
}

}  // namespace
}  // namespace scree::client::test
