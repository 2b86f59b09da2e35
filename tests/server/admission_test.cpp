// Admission control: a job whose estimate is over a limit is refused (422) with the estimate, the
// limit and a pointer to the field most responsible, and nothing is stored; a key's queued and
// running jobs together have a limit too. And each run's hard limits: a run that outgrows its
// address space or its wall-clock limit fails with a message that names the limit.
#include <gtest/gtest.h>

#include <fstream>

#include "jobs/run_limits.hpp"
#include "server_harness.hpp"
#include "support/experiment_doc.hpp"
#include "util/sha256.hpp"

namespace scree::server::test {
namespace {

bool has_pointer(const nlohmann::json& problem, const std::string& pointer) {
  for (const auto& e : problem.value("errors", nlohmann::json::array()))
    if (e.value("pointer", "") == pointer) return true;
  return false;
}

void expect_refused(const HttpReply& r, const std::string& pointer) {
  ASSERT_EQ(r.status, 422) << r.body;
  const nlohmann::json doc = r.json();
  EXPECT_TRUE(has_pointer(doc, pointer)) << "want " << pointer << " in " << r.body;
  EXPECT_TRUE(doc["estimate"]["moving_grains"].is_number()) << r.body;
  EXPECT_TRUE(doc["estimate"]["memory_bytes"].is_number()) << r.body;
  EXPECT_TRUE(doc["estimate"]["cpu_hours"].is_number()) << r.body;
  EXPECT_TRUE(doc["limits"]["max_grains"].is_number()) << r.body;
}

class Admission : public ::testing::Test {
 protected:
  TempDir dir;
  ServerProcess server{{dir.path() / "admission.db", 1, {"--sim", sleeping_sim(dir)}}};  // machine defaults
  int port() const { return server.port(); }
  std::size_t job_count() { return http(port(), "GET", "/v1/jobs").json()["items"].size(); }
};

TEST_F(Admission, TheThreeSpecsOfTheIssueAreRefusedWithTheirEstimates) {
  // 2 kg of 10-20 um grains: about 1e11 grains.
  auto dust = tiny_spec("dust");
  dust["species"][1]["diameter_min_m"] = 10e-6;
  dust["species"][1]["diameter_max_m"] = 20e-6;
  const HttpReply a = post_json(port(), "/v1/jobs", dust);
  expect_refused(a, "/species/1/diameter_min_m");
  EXPECT_GT(a.json()["estimate"]["moving_grains"].get<double>(), 1e11);
  // 1e5 kg of grains.
  auto heavy = tiny_spec("heavy");
  heavy["species"][1]["mass_kg"] = 1e5;
  const HttpReply b = post_json(port(), "/v1/jobs", heavy);
  expect_refused(b, "/species/1/mass_kg");
  EXPECT_GT(b.json()["estimate"]["moving_grains"].get<double>(), 5e6);
  // An end time of 1e9 s.
  const HttpReply c = post_json(port(), "/v1/jobs", tiny_spec("forever", {}, 1e9));
  expect_refused(c, "/run/end_time_s");
  EXPECT_GT(c.json()["estimate"]["cpu_hours"].get<double>(), 1e5);
  EXPECT_NE(c.json()["errors"][0]["message"].get<std::string>().find("CPU-hours"), std::string::npos);
  EXPECT_EQ(job_count(), 0u);
  // The validator says the same, and shows the estimate of a spec it accepts.
  expect_refused(post_json(port(), "/v1/jobs:validate", dust), "/species/1/diameter_min_m");
  const HttpReply ok = post_json(port(), "/v1/jobs:validate", tiny_spec("fine"));
  ASSERT_EQ(ok.status, 200) << ok.body;
  EXPECT_NEAR(ok.json()["estimate"]["moving_grains"].get<double>(), 175, 5);
  // A calibration whose base is over the limits: the pointer is under /base.
  const HttpReply exp = post_json(port(), "/v1/experiments", ::scree::test::experiment_doc());
  ASSERT_EQ(exp.status, 201) << exp.body;
  const nlohmann::json request = {
      {"experiment_id", exp.json()["id"]}, {"base", heavy}, {"candidates", {"rolling_resistance"}}};
  expect_refused(post_json(port(), "/v1/calibrations", request), "/base/species/1/mass_kg");
  EXPECT_EQ(http(port(), "GET", "/v1/calibrations").json()["items"].size(), 0u);
}

TEST_F(Admission, AcceptedJobsShowTheirEstimate) {
  const HttpReply r = post_json(port(), "/v1/jobs", tiny_spec("fine", {}, 30.0));
  ASSERT_EQ(r.status, 202) << r.body;
  const nlohmann::json e = r.json()["estimate"];
  EXPECT_NEAR(e["moving_grains"].get<double>(), 175, 5);
  EXPECT_GT(e["memory_bytes"].get<double>(), 0);
  EXPECT_GT(e["cpu_hours"].get<double>(), 0);
}

TEST(AdmissionPerKey, AKeysQueuedAndRunningJobsShareOneLimit) {
  TempDir dir;
  std::ofstream(dir.path() / "keys") << sha256_hex("a") << " submit lab-a\n" << sha256_hex("b") << " submit lab-b\n";
  // Each 30 s tiny job is estimated at about 0.0047 CPU-hours (the default step, 0.3 T_R): one
  // fits in 0.007, two do not.
  ServerProcess server{{dir.path() / "key.db",
                        1,
                        {"--sim", sleeping_sim(dir), "--api-keys", (dir.path() / "keys").string(),
                         "--max-key-cpu-hours", "0.007", "--kill-grace-s", "0.1"}}};
  const int port = server.port();
  const auto spec = tiny_spec("share", {}, 30.0);
  const HttpReply first = post_json(port, "/v1/jobs", spec, {{"X-API-Key", "a"}});
  ASSERT_EQ(first.status, 202) << first.body;
  const HttpReply second = post_json(port, "/v1/jobs", spec, {{"X-API-Key", "a"}});
  expect_refused(second, "/run/end_time_s");
  EXPECT_NE(second.json()["detail"].get<std::string>().find("key"), std::string::npos) << second.body;
  EXPECT_EQ(post_json(port, "/v1/jobs", spec, {{"X-API-Key", "b"}}).status, 202);  // the other lab's own limit
  // Once lab A's job has left the queue, lab A may submit again.
  const long long id = first.json()["id"].get<long long>();
  http(port, "DELETE", "/v1/jobs/" + std::to_string(id), "", {{"X-API-Key", "a"}});
  ASSERT_EQ(wait_for_status(port, id, {"cancelled"})["status"], "cancelled");
  EXPECT_EQ(post_json(port, "/v1/jobs", spec, {{"X-API-Key", "a"}}).status, 202);
}

TEST(RunLimits, ARunPastItsWallClockLimitFailsAndSaysSo) {
  TempDir dir;
  ServerProcess server{
      {dir.path() / "wall.db",
       1,
       {"--sim", sleeping_sim(dir), "--job-wall-floor-s", "1", "--job-wall-factor", "0", "--kill-grace-s", "0.2"}}};
  const auto id = post_json(server.port(), "/v1/jobs", tiny_spec("slow", {}, 30.0)).json()["id"].get<long long>();
  const nlohmann::json job = wait_for_status(server.port(), id, {"failed", "succeeded", "cancelled"}, 20.0);
  EXPECT_EQ(job["status"], "failed") << job.dump();
  EXPECT_NE(job["error"].get<std::string>().find("wall-clock limit of 1 s"), std::string::npos) << job.dump();
}

TEST(RunLimits, ARunThatOutgrowsItsMemoryLimitFailsAndSaysSo) {
  if (!kAddressSpaceLimitUsable) GTEST_SKIP() << "a sanitizer build runs without the address-space limit";
  TempDir dir;
  // The real engine, limited to 100 MiB of address space; a base of 1 mm spheres needs ~300 MiB.
  ServerProcess server{
      {dir.path() / "memory.db", 1, {"--job-memory-floor-bytes", "104857600", "--job-memory-factor", "0"}}};
  auto spec = tiny_spec("fine-base", {}, 0.05);
  spec["flume"]["base"]["diameter_m"] = 0.001;
  const HttpReply r = post_json(server.port(), "/v1/jobs", spec);
  ASSERT_EQ(r.status, 202) << r.body;
  const nlohmann::json job = wait_for_status(server.port(), r.json()["id"], {"failed", "succeeded"}, 60.0);
  EXPECT_EQ(job["status"], "failed") << job.dump();
  EXPECT_NE(job["error"].get<std::string>().find("memory limit of 100 MiB"), std::string::npos) << job.dump();
  // The server is untouched and runs the next job.
  const HttpReply next = post_json(server.port(), "/v1/jobs", tiny_spec("next", {}, 0.05));
  EXPECT_EQ(wait_for_status(server.port(), next.json()["id"], {"succeeded", "failed"}, 60.0)["status"], "succeeded");
}

}  // namespace
}  // namespace scree::server::test
