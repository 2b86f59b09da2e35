// scree calibrate and scree calibration status|list|report|cancel against a real server that
// runs the reduced DEM flume (a handful of short scree-sim jobs; labelled slow).
#include <gtest/gtest.h>

#include "server_fixture.hpp"
#include "support/reduced_flume.hpp"

namespace scree::client::test {
namespace {

using ClientCalibrations = ClientServerTest;

// The reduced DEM flume of tests/support (rolling resistance off).
nlohmann::json reduced_flume() { return ::scree::test::reduced_flume_spec(); }

// A made-up measured deposit of the reduced flume: the grains stop between x = 0 and 0.5 m.
nlohmann::json measured() {
  const nlohmann::json base = reduced_flume();
  return {{"name", "reduced flume, made-up deposit"},
          {"lab", "test"},
          {"date", "2026-12-15"},
          {"flume", base["flume"]},
          {"species", base["species"]},
          {"deposit",
           {{"x_m", {-0.1, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6}},
            {"cumulative_percent",
             {{"all", {0.0, 10.0, 35.0, 60.0, 80.0, 92.0, 100.0, 100.0}},
              {"grains", {0.0, 10.0, 35.0, 60.0, 80.0, 92.0, 100.0, 100.0}}}}}},
          {"runout_m", 0.5}};
}

std::vector<std::string> small_options() {
  return {"--candidates",      "rolling_resistance",
          "--seeds",           "2",
          "--design-levels",   "2",
          "--existing-levels", "1",
          "--probe-multiples", "3"};
}

TEST_F(ClientCalibrations, BadInputIsAUsageErrorWithTheServersPointers) {
  const std::string base = write_json(dir(), "base.json", reduced_flume());
  const std::string exp = write_json(dir(), "measured.json", measured());
  EXPECT_EQ(client({"calibrate", exp}).exit_code, 2);  // no --base
  const ClientRun unknown = client({"calibrate", "4242", "--base", base});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("HTTP 422"), std::string::npos) << unknown.err;
  EXPECT_NE(unknown.err.find("\n  /experiment_id: no experiment 4242"), std::string::npos) << unknown.err;
  const ClientRun candidate =
      client({"calibrate", exp, "--base", base, "--candidates", "rolling_resistance,telekinesis"});
  EXPECT_EQ(candidate.exit_code, 2);
  EXPECT_NE(candidate.err.find("\n  /candidates/1: unknown candidate 'telekinesis'"), std::string::npos)
      << candidate.err;
  nlohmann::json bad = reduced_flume();
  bad["run"]["end_time_s"] = -1;
  const ClientRun base_error = client({"calibrate", exp, "--base", write_json(dir(), "bad.json", bad)});
  EXPECT_EQ(base_error.exit_code, 2);
  EXPECT_NE(base_error.err.find("\n  /base/run/end_time_s: "), std::string::npos) << base_error.err;
  // A joint fit: every EXPERIMENT needs its --base; the second's errors carry /joint/0/...
  const ClientRun unpaired = client({"calibrate", exp, exp, "--base", base});
  EXPECT_EQ(unpaired.exit_code, 2);
  EXPECT_NE(unpaired.err.find("every EXPERIMENT needs its --base"), std::string::npos) << unpaired.err;
  const ClientRun joint_error =
      client({"calibrate", exp, "4242", "--base", base, "--base", base, "--candidates", "rolling_resistance"});
  EXPECT_EQ(joint_error.exit_code, 2);
  EXPECT_NE(joint_error.err.find("\n  /joint/0/experiment_id: no experiment 4242"), std::string::npos)
      << joint_error.err;
  nlohmann::json other_friction = reduced_flume();
  other_friction["contact"]["flow_base"]["friction"] = 0.31;
  const ClientRun not_shared =
      client({"calibrate", exp, exp, "--base", base, "--base", write_json(dir(), "other.json", other_friction),
              "--candidates", "rolling_resistance"});
  EXPECT_EQ(not_shared.exit_code, 2);
  EXPECT_NE(not_shared.err.find("\n  /joint/0/base: base_friction"), std::string::npos) << not_shared.err;
  EXPECT_EQ(client({"calibration", "status", "x"}).exit_code, 2);
  EXPECT_EQ(client({"calibration", "status", "999"}).exit_code, 1);  // 404
  EXPECT_EQ(client({"calibration", "frobnicate"}).exit_code, 2);
  const ClientRun list = client({"calibration", "list"});
  EXPECT_EQ(list.exit_code, 0) << list.err;
  EXPECT_EQ(list.out.rfind("ID  NAME  EXPERIMENT  STATUS  SIMULATIONS  VERDICT  CREATED", 0), 0u) << list.out;
}

TEST_F(ClientCalibrations, CalibrateWaitWritesBothReports) {
  const std::string base = write_json(dir(), "base.json", reduced_flume());
  const std::string exp = write_json(dir(), "measured.json", measured());
  const std::string out = (dir() / "report.json").string(), md = (dir() / "report.md").string();
  std::vector<std::string> args = {"calibrate", exp, "--base", base};
  for (const std::string& o : small_options()) args.push_back(o);
  for (const char* o : {"--wait", "--out", out.c_str(), "--report-md", md.c_str()}) args.push_back(o);
  const ClientRun run = client(args);
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const std::string id = run.out.substr(0, run.out.find('\n'));
  ASSERT_FALSE(id.empty());
  EXPECT_NE(run.out.find("calibration " + id + " succeeded: "), std::string::npos) << run.out;
  // Progress on stderr, plain lines (not a terminal), ending with the final state.
  EXPECT_NE(run.err.find("experiment "), std::string::npos) << run.err;  // the file was stored first
  EXPECT_NE(run.err.find("calibration " + id + " running (baseline)"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("calibration " + id + " succeeded  "), std::string::npos) << run.err;

  const nlohmann::json report = nlohmann::json::parse(read_file(out));
  const std::string kind = report["verdict"]["kind"].get<std::string>();
  EXPECT_TRUE(kind == "named" || kind == "ambiguous" || kind == "unexplained" || kind == "no_discrepancy" ||
              kind == "calibration_drift")
      << kind;
  EXPECT_TRUE(report["gap_before"]["w1_m"].contains("all"));
  EXPECT_NE(read_file(md).find("report-curves.svg"), std::string::npos);
  EXPECT_NE(read_file(dir() / "report-curves.svg").find("<svg"), std::string::npos);
  EXPECT_NE(read_file(dir() / "report-residual.svg").find("<svg"), std::string::npos);

  const ClientRun status = client({"calibration", "status", id});
  EXPECT_EQ(status.exit_code, 0) << status.err;
  EXPECT_NE(status.out.find("status         succeeded"), std::string::npos) << status.out;
  EXPECT_NE(status.out.find("verdict        " + kind), std::string::npos) << status.out;
  const ClientRun list = client({"--json", "calibration", "list", "--status", "succeeded"});
  ASSERT_EQ(list.exit_code, 0) << list.err;
  EXPECT_EQ(std::to_string(nlohmann::json::parse(list.out)["items"][0]["id"].get<long long>()), id);
  const ClientRun json_report = client({"calibration", "report", id});
  ASSERT_EQ(json_report.exit_code, 0) << json_report.err;
  EXPECT_EQ(nlohmann::json::parse(json_report.out)["verdict"], report["verdict"]);
  const ClientRun md_report = client({"calibration", "report", id, "--format", "md"});
  EXPECT_EQ(md_report.out, read_file(md));
  const ClientRun cancel = client({"calibration", "cancel", id});
  EXPECT_EQ(cancel.exit_code, 1);  // 409: already finished
  EXPECT_NE(cancel.err.find("HTTP 409"), std::string::npos) << cancel.err;

  // The same again without waiting: the id; every simulation comes from the cache.
  std::vector<std::string> again = {"calibrate", exp, "--base", base};
  for (const std::string& o : small_options()) again.push_back(o);
  const ClientRun second = client(again);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  const std::string id2 = second.out.substr(0, second.out.find('\n'));
  const ClientRun waited = client({"--json", "calibration", "wait", id2});
  ASSERT_EQ(waited.exit_code, 0) << waited.err;
  const nlohmann::json c = nlohmann::json::parse(waited.out);
  EXPECT_EQ(c["progress"]["jobs_submitted"], 0) << waited.out;
  EXPECT_EQ(c["verdict"]["kind"], kind);
}

}  // namespace
}  // namespace scree::client::test
