// Work has an owner: two labs share a server, each with a submit key; one lab's key may not cancel
// or replay the other's work (403, nothing changed), an admin key may; listings filter by owner;
// rows from before owners were recorded can be changed by an admin only.
#include <gtest/gtest.h>

#include <fstream>

#include "server_harness.hpp"
#include "store/job_store.hpp"
#include "store/migrations.hpp"
#include "store/store.hpp"
#include "support/experiment_doc.hpp"
#include "util/sha256.hpp"

namespace scree::server::test {
namespace {

const std::map<std::string, std::string> kLabA = {{"X-API-Key", "key-of-lab-a"}};
const std::map<std::string, std::string> kLabB = {{"Authorization", "Bearer key-of-lab-b"}};
const std::map<std::string, std::string> kAdmin = {{"X-API-Key", "key-of-the-admin"}};

std::map<std::string, std::string> with(std::map<std::string, std::string> h, const std::string& name,
                                        const std::string& value) {
  h[name] = value;
  return h;
}

void expect_forbidden(const HttpReply& r) {
  EXPECT_EQ(r.status, 403) << r.body;
  EXPECT_EQ(r.header("content-type"), "application/problem+json");
  EXPECT_EQ(r.json()["status"], 403);
}

class Ownership : public ::testing::Test {
 protected:
  Ownership() {
    std::ofstream(dir.path() / "keys") << sha256_hex("key-of-lab-a") << " submit lab-a\n"
                                       << sha256_hex("key-of-lab-b") << " submit lab-b\n"
                                       << sha256_hex("key-of-the-admin") << " admin operator\n";
  }
  std::vector<std::string> args() {
    return {"--api-keys", (dir.path() / "keys").string(), "--sim", sleeping_sim(dir), "--kill-grace-s", "0.1"};
  }
  // A resource as it is now, to compare before and after a refused write.
  nlohmann::json get(const std::string& path) { return http(server->port(), "GET", path).json(); }
  int port() const { return server->port(); }

  TempDir dir;
  std::unique_ptr<ServerProcess> server;
};

TEST_F(Ownership, AnotherLabsKeyCannotCancelOrReplayAJob) {
  server = std::make_unique<ServerProcess>(ServerConfig{dir.path() / "jobs.db", 1, args()});
  const auto spec = tiny_spec("lab-a-run", {}, 30.0);
  const HttpReply sub = post_json(port(), "/v1/jobs", spec, with(kLabA, "Idempotency-Key", "a-1"));
  ASSERT_EQ(sub.status, 202) << sub.body;
  EXPECT_EQ(sub.json()["owner"], "lab-a");
  const std::string job = "/v1/jobs/" + std::to_string(sub.json()["id"].get<long long>());
  ASSERT_EQ(wait_for_status(port(), sub.json()["id"], {"running"})["status"], "running");
  const nlohmann::json before = get(job);

  expect_forbidden(http(port(), "POST", job + ":cancel", "", kLabB));
  expect_forbidden(http(port(), "DELETE", job, "", kLabB));
  // The same Idempotency-Key from the other lab neither replays lab A's job nor makes a new one.
  expect_forbidden(post_json(port(), "/v1/jobs", spec, with(kLabB, "Idempotency-Key", "a-1")));
  const nlohmann::json after = get(job);
  EXPECT_EQ(after["status"], "running");
  EXPECT_EQ(after["cancel_requested"], false);
  EXPECT_EQ(after["updated_at"], before["updated_at"]);
  EXPECT_EQ(get("/v1/jobs")["items"].size(), 1u);

  // Lab B's own job, listed apart; the admin may cancel anyone's.
  const HttpReply b = post_json(port(), "/v1/jobs", tiny_spec("lab-b-run", {}, 30.0), kLabB);
  ASSERT_EQ(b.status, 202) << b.body;
  EXPECT_EQ(get("/v1/jobs?owner=lab-a")["items"].size(), 1u);
  EXPECT_EQ(get("/v1/jobs?owner=lab-b")["items"][0]["name"], "lab-b-run");
  EXPECT_EQ(get("/v1/jobs?owner=nobody")["items"].size(), 0u);
  const std::string job_b = "/v1/jobs/" + std::to_string(b.json()["id"].get<long long>());
  EXPECT_EQ(http(port(), "DELETE", job_b, "", kAdmin).status, 200);  // queued: cancelled at once
  const int own = http(port(), "POST", job + ":cancel", "", kLabA).status;
  EXPECT_TRUE(own == 200 || own == 202) << own;
  EXPECT_EQ(wait_for_status(port(), sub.json()["id"], {"cancelled"})["status"], "cancelled");
}

TEST_F(Ownership, AnotherLabsKeyCannotCancelOrReplayACalibration) {
  server = std::make_unique<ServerProcess>(ServerConfig{dir.path() / "calibrations.db", 1, args()});
  const HttpReply exp = post_json(port(), "/v1/experiments", ::scree::test::experiment_doc(), kLabA);
  ASSERT_EQ(exp.status, 201) << exp.body;
  EXPECT_EQ(exp.json()["owner"], "lab-a");
  EXPECT_EQ(get("/v1/experiments?owner=lab-a")["items"].size(), 1u);
  EXPECT_EQ(get("/v1/experiments?owner=lab-b")["items"].size(), 0u);
  const nlohmann::json request = {{"experiment_id", exp.json()["id"]},
                                  {"base", tiny_spec("base", {}, 30.0)},
                                  {"candidates", {"rolling_resistance"}},
                                  {"seeds", 2}};
  const HttpReply sub = post_json(port(), "/v1/calibrations", request, with(kLabA, "Idempotency-Key", "c-1"));
  ASSERT_EQ(sub.status, 202) << sub.body;
  EXPECT_EQ(sub.json()["owner"], "lab-a");
  const std::string cal = "/v1/calibrations/" + std::to_string(sub.json()["id"].get<long long>());
  const nlohmann::json before = get(cal);

  expect_forbidden(http(port(), "POST", cal + ":cancel", "", kLabB));
  expect_forbidden(http(port(), "DELETE", cal, "", kLabB));
  expect_forbidden(post_json(port(), "/v1/calibrations", request, with(kLabB, "Idempotency-Key", "c-1")));
  const nlohmann::json after = get(cal);
  EXPECT_EQ(after["cancel_requested"], false);
  EXPECT_NE(after["status"], "cancelled");
  EXPECT_EQ(get("/v1/calibrations")["items"].size(), 1u);
  EXPECT_EQ(get("/v1/calibrations?owner=lab-b")["items"].size(), 0u);
  // Its jobs are lab A's too: lab B cannot cancel them either.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  nlohmann::json jobs;
  do {
    jobs = get(cal + "/jobs")["items"];
  } while (jobs.empty() && std::chrono::steady_clock::now() < deadline);
  ASSERT_FALSE(jobs.empty());
  EXPECT_EQ(jobs[0]["owner"], "lab-a");
  expect_forbidden(http(port(), "DELETE", "/v1/jobs/" + std::to_string(jobs[0]["id"].get<long long>()), "", kLabB));

  const int own = http(port(), "DELETE", cal, "", kLabA).status;
  EXPECT_TRUE(own == 200 || own == 202) << own;
}

TEST_F(Ownership, RowsFromBeforeOwnersAreTheAdminsToChange) {
  const auto db = dir.path() / "old.db";
  long long id = 0;
  {
    // A database of schema version 3 (before owners) with a queued job.
    Db old(db.string(), false);
    migrate(old, 3);
    Transaction tx(old);
    old.exec_script(
        "INSERT INTO jobs (name, status, spec, spec_sha256, created_at, updated_at) "
        "VALUES ('old', 'queued', '{}', 'x', '2024-01-01T00:00:00.000Z', '2024-01-01T00:00:00.000Z')");
    id = old.last_insert_rowid();
    tx.commit();
  }
  server = std::make_unique<ServerProcess>(ServerConfig{db, 1, args()});
  const std::string job = "/v1/jobs/" + std::to_string(id);
  EXPECT_TRUE(get(job)["owner"].is_null());
  const HttpReply refused = http(port(), "DELETE", job, "", kLabA);
  expect_forbidden(refused);
  EXPECT_NE(refused.json()["detail"].get<std::string>().find("no recorded owner"), std::string::npos);
  EXPECT_EQ(get(job)["cancel_requested"], false);
  const int admin = http(port(), "DELETE", job, "", kAdmin).status;
  EXPECT_TRUE(admin == 200 || admin == 202) << admin;
  EXPECT_EQ(wait_for_status(port(), id, {"cancelled"})["status"], "cancelled");
}

}  // namespace
}  // namespace scree::server::test
