// The client without a server: validate, usage errors, help, unreachable server.
#include <gtest/gtest.h>

#include <fstream>

#include "client_harness.hpp"

namespace scree::client::test {
namespace {

TEST(ClientOffline, ValidateAcceptsAGoodSpecAndNamesTheBadField) {
  TempDir dir;
  const ClientRun good = scree({"validate", write_json(dir.path(), "good.json", tiny_spec("ok-spec"))});
  EXPECT_EQ(good.exit_code, 0) << good.err;
  EXPECT_NE(good.out.find("valid job spec \"ok-spec\""), std::string::npos) << good.out;

  nlohmann::json bad = tiny_spec("bad");
  bad["run"]["end_time_s"] = -1.0;
  bad["species"][0]["mass_kg"] = "heavy";
  const std::string path = write_json(dir.path(), "bad.json", bad);
  const ClientRun run = scree({"validate", path});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("/run/end_time_s: "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("/species/0/mass_kg: "), std::string::npos) << run.err;

  const ClientRun json = scree({"validate", path, "--json"});
  EXPECT_EQ(json.exit_code, 2);
  const auto doc = nlohmann::json::parse(json.out);
  EXPECT_FALSE(doc["valid"].get<bool>());
  ASSERT_GE(doc["errors"].size(), 2u);
  bool found = false;
  for (const auto& e : doc["errors"]) found = found || e["pointer"] == "/run/end_time_s";
  EXPECT_TRUE(found) << json.out;
}

TEST(ClientOffline, ValidateReportsMalformedJsonAndMissingFile) {
  TempDir dir;
  const std::string path = (dir.path() / "broken.json").string();
  std::ofstream(path) << "{\"name\": ";
  const ClientRun broken = scree({"validate", path});
  EXPECT_EQ(broken.exit_code, 2);
  EXPECT_NE(broken.err.find("(document): "), std::string::npos) << broken.err;
  EXPECT_EQ(scree({"validate", (dir.path() / "missing.json").string()}).exit_code, 2);
}

TEST(ClientOffline, UsageErrorsExitTwoAndHelpExitsZero) {
  EXPECT_EQ(scree({"frobnicate"}).exit_code, 2);
  EXPECT_EQ(scree({}).exit_code, 2);
  EXPECT_EQ(scree({"status"}).exit_code, 2);
  EXPECT_EQ(scree({"status", "abc"}).exit_code, 2);
  EXPECT_EQ(scree({"list", "--bogus"}).exit_code, 2);
  EXPECT_EQ(scree({"result", "1", "--part", "everything"}).exit_code, 2);
  EXPECT_EQ(scree({"--server", "ftp://example.org", "list"}).exit_code, 2);

  const ClientRun help = scree({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  for (const char* cmd : {"submit", "status", "list", "cancel", "wait", "result", "runout", "plot", "experiment add",
                          "experiment list", "experiment show", "compare", "validate"})
    EXPECT_NE(help.out.find(cmd), std::string::npos) << cmd;
  const ClientRun submit_help = scree({"submit", "--help"});
  EXPECT_EQ(submit_help.exit_code, 0);
  EXPECT_NE(submit_help.out.find("usage: scree submit JOB.json"), std::string::npos) << submit_help.out;
}

TEST(ClientOffline, UnreachableServerExitsThree) {
  const ClientRun run = scree({"--server", "http://127.0.0.1:1", "list"});
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_NE(run.err.find("server unreachable at http://127.0.0.1:1"), std::string::npos) << run.err;
  TempDir dir;
  EXPECT_EQ(
      scree({"--server", "http://127.0.0.1:1", "submit", write_json(dir.path(), "j.json", tiny_spec("x"))}).exit_code,
      3);
}

}  // namespace
}  // namespace scree::client::test
