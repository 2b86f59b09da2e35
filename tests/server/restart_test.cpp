// kill -9 with one job running and one queued: after a restart both run to the end.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "server_harness.hpp"

namespace scree::server::test {
namespace {

TEST(Restart, KilledServerLosesNothing) {
  TempDir dir;
  const auto db = dir.path() / "restart.db";
  long long running = 0, queued = 0;
  {
    ServerProcess server{{db, 1}};
    running = post_json(server.port(), "/v1/jobs", tiny_spec("was-running", {}, 3.0)).json()["id"].get<long long>();
    queued = post_json(server.port(), "/v1/jobs", tiny_spec("was-queued")).json()["id"].get<long long>();
    ASSERT_EQ(wait_for_status(server.port(), running, {"running"})["status"], "running");
    EXPECT_EQ(http(server.port(), "GET", "/v1/jobs/" + std::to_string(queued)).json()["status"], "queued");
    server.kill9();
  }
  ServerProcess server{{db, 1}};
  const auto a = wait_for_status(server.port(), running, {"succeeded", "failed", "cancelled"});
  const auto b = wait_for_status(server.port(), queued, {"succeeded", "failed", "cancelled"});
  EXPECT_EQ(a["status"], "succeeded") << a.dump();
  EXPECT_EQ(b["status"], "succeeded") << b.dump();
  EXPECT_EQ(a["attempts"], 2);  // started once before the kill, once after
  EXPECT_EQ(b["attempts"], 1);
  EXPECT_EQ(http(server.port(), "GET", "/v1/jobs/" + std::to_string(running) + "/result").status, 200);
}

// A run cut off by kill -9 resumes from its newest checkpoint after the restart, and its result
// is the uninterrupted run's (the engine is deterministic; scree-sim --resume, docs/reliability.md).
TEST(Restart, AKilledRunResumesFromItsCheckpointWithTheSameResult) {
  constexpr double kFlowTimeS = 4.0;
  TempDir dir;
  const auto db = dir.path() / "resume.db";
  const std::vector<std::string> often = {"--checkpoint-every-s", "0.1"};
  long long id = 0;
  {
    ServerProcess server{{db, 1, often}};
    // 4 s of flow, not ended early by the at-rest test: long enough that the run cannot end
    // between the progress report seen at 0.35 s and the kill, however fast the machine (at
    // 1.2 s an idle CI machine finished the whole run, 0.65 s of wall time, before the kill
    // landed; with the at-rest test on, a faster engine ended the 4 s run at rest at 2.7 s).
    id = post_json(server.port(), "/v1/jobs", tiny_spec_flowing("resumed", kFlowTimeS)).json()["id"].get<long long>();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    for (;;) {
      const nlohmann::json job = http(server.port(), "GET", "/v1/jobs/" + std::to_string(id)).json();
      const nlohmann::json p = job.value("progress", nlohmann::json::object());
      if (p.value("phase", nlohmann::json()) == "flowing" && p.value("time_s", nlohmann::json(0.0)).is_number() &&
          p["time_s"].get<double>() >= 0.35)
        break;
      ASSERT_NE(job["status"], "succeeded") << "the run ended before it could be killed: " << job.dump();
      ASSERT_LT(std::chrono::steady_clock::now(), deadline) << job.dump();
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    server.kill9();
  }
  EXPECT_TRUE(
      std::filesystem::exists(dir.path() / "resume.db.work" / "checkpoints" / ("job-" + std::to_string(id) + ".ckpt")));
  ServerProcess server{{db, 1, often}};
  const auto done = wait_for_status(server.port(), id, {"succeeded", "failed", "cancelled"}, 240.0);
  ASSERT_EQ(done["status"], "succeeded") << done.dump();
  const nlohmann::json resumed = http(server.port(), "GET", "/v1/jobs/" + std::to_string(id) + "/result").json();
  ASSERT_TRUE(resumed["stats"]["resumed_at_s"].is_number()) << resumed["stats"].dump();
  EXPECT_GE(resumed["stats"]["resumed_at_s"].get<double>(), 0.1);
  EXPECT_FALSE(
      std::filesystem::exists(dir.path() / "resume.db.work" / "checkpoints" / ("job-" + std::to_string(id) + ".ckpt")))
      << "the checkpoint of an ended job is removed";

  const long long again = post_json(server.port(), "/v1/jobs", tiny_spec_flowing("uninterrupted", kFlowTimeS))
                              .json()["id"]
                              .get<long long>();
  ASSERT_EQ(wait_for_status(server.port(), again, {"succeeded", "failed"}, 240.0)["status"], "succeeded");
  const nlohmann::json whole = http(server.port(), "GET", "/v1/jobs/" + std::to_string(again) + "/result").json();
  EXPECT_TRUE(whole["stats"]["resumed_at_s"].is_null());
  EXPECT_EQ(resumed["deposit"], whole["deposit"]);
  EXPECT_EQ(resumed["runout"], whole["runout"]);
  EXPECT_EQ(resumed["series"], whole["series"]);
}

TEST(Restart, GracefulStopRequeuesTheRunningJob) {
  TempDir dir;
  const auto db = dir.path() / "graceful.db";
  long long id = 0;
  {
    ServerProcess server{{db, 1}};
    id = post_json(server.port(), "/v1/jobs", tiny_spec("interrupted", {}, 30.0)).json()["id"].get<long long>();
    ASSERT_EQ(wait_for_status(server.port(), id, {"running"})["status"], "running");
    EXPECT_EQ(server.terminate(), 0);
  }
  // Nothing runs it now: open the file directly through a server with no free worker time.
  ServerProcess server{{db, 1}};
  const auto job = http(server.port(), "GET", "/v1/jobs/" + std::to_string(id)).json();
  EXPECT_TRUE(job["status"] == "queued" || job["status"] == "running") << job.dump();
  const int cancel = http(server.port(), "DELETE", "/v1/jobs/" + std::to_string(id)).status;
  EXPECT_TRUE(cancel == 200 || cancel == 202) << cancel;
  EXPECT_EQ(wait_for_status(server.port(), id, {"cancelled"})["status"], "cancelled");
}

}  // namespace
}  // namespace scree::server::test
