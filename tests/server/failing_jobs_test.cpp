// A job that fails — the engine rejects it at run time, or scree-sim crashes — is marked failed
// with a useful message, and the worker goes on with the next job.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "server_harness.hpp"

namespace scree::server::test {
namespace {

TEST(FailingJobs, EngineRejectionIsFailedWithItsMessageAndTheNextJobRuns) {
  TempDir dir;
  ServerProcess server{{dir.path() / "fail.db", 1}};
  // Passes the schema, but the engine refuses a step above half the Rayleigh time when it
  // builds the simulation (exit code 2 of scree-sim).
  auto spec = tiny_spec("too-coarse-step", {}, 0.3);
  spec["run"]["time_step_s"] = 1e-3;
  const auto bad = post_json(server.port(), "/v1/jobs", spec);
  ASSERT_EQ(bad.status, 202) << bad.body;
  const auto good = post_json(server.port(), "/v1/jobs", tiny_spec("after-the-failure", {}, 0.3));
  const auto bad_job = wait_for_status(server.port(), bad.json()["id"].get<long long>(), {"succeeded", "failed"});
  EXPECT_EQ(bad_job["status"], "failed");
  ASSERT_TRUE(bad_job["error"].is_string());
  EXPECT_NE(bad_job["error"].get<std::string>().find("time_step_s"), std::string::npos) << bad_job["error"];
  EXPECT_EQ(
      http(server.port(), "GET", "/v1/jobs/" + std::to_string(bad.json()["id"].get<long long>()) + "/result").status,
      409);
  EXPECT_EQ(wait_for_status(server.port(), good.json()["id"].get<long long>(), {"succeeded", "failed"})["status"],
            "succeeded");
}

TEST(FailingJobs, CrashedRunIsFailedWithTheSignalAndStderr) {
  TempDir dir;
  const auto fake_sim = dir.path() / "crashing-sim";
  {
    std::ofstream script(fake_sim);
    script << "#!/bin/sh\necho 'particle 17 left the domain with a non-finite velocity' >&2\nkill -SEGV $$\n";
  }
  ::chmod(fake_sim.c_str(), 0755);
  ServerProcess server{{dir.path() / "crash.db", 1, {"--sim", fake_sim.string()}}};
  std::vector<long long> ids;
  for (int i = 0; i < 2; ++i)
    ids.push_back(post_json(server.port(), "/v1/jobs", tiny_spec("crash", {}, 0.3)).json()["id"].get<long long>());
  for (long long id : ids) {
    const auto job = wait_for_status(server.port(), id, {"succeeded", "failed"});
    ASSERT_EQ(job["status"], "failed");
    const std::string error = job["error"].get<std::string>();
    EXPECT_NE(error.find("signal 11"), std::string::npos) << error;
    EXPECT_NE(error.find("non-finite velocity"), std::string::npos) << error;
  }
  EXPECT_EQ(http(server.port(), "GET", "/healthz").status, 200);
}

}  // namespace
}  // namespace scree::server::test
