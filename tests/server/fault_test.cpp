// An SQLite I/O error (a VFS shim that fails writes on demand) gives 503, and the database
// passes PRAGMA integrity_check afterwards and takes writes again.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>

#include "server_harness.hpp"

namespace scree::server::test {
namespace {

std::string integrity(const std::filesystem::path& db) {
  sqlite3* h = nullptr;
  sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(h, "PRAGMA integrity_check", -1, &s, nullptr);
  std::string out = sqlite3_step(s) == SQLITE_ROW ? reinterpret_cast<const char*>(sqlite3_column_text(s, 0)) : "?";
  sqlite3_finalize(s);
  sqlite3_close(h);
  return out;
}

TEST(Fault, IoErrorGives503AndAnIntactDatabase) {
  TempDir dir;
  const auto db = dir.path() / "fault.db";
  ServerProcess server{{db, 1, {"--fault-injection"}}};
  const int port = server.port();
  ASSERT_EQ(post_json(port, "/v1/jobs", tiny_spec("before", {}, 30.0)).status, 202);

  const auto trigger = std::filesystem::path(db.string() + ".fail-writes");
  std::ofstream(trigger) << "on";
  const HttpReply failed = post_json(port, "/v1/jobs", tiny_spec("during"));
  EXPECT_EQ(failed.status, 503) << failed.body;
  EXPECT_EQ(failed.header("content-type"), "application/problem+json");
  EXPECT_FALSE(failed.header("retry-after").empty());
  EXPECT_EQ(http(port, "GET", "/v1/jobs").status, 200);  // reads still work
  std::filesystem::remove(trigger);

  EXPECT_EQ(integrity(db), "ok");
  const auto list = http(port, "GET", "/v1/jobs").json();
  ASSERT_EQ(list["items"].size(), 1u);  // the failed submission left nothing behind
  EXPECT_EQ(list["items"][0]["name"], "before");
  const HttpReply after = post_json(port, "/v1/jobs", tiny_spec("after", {}, 30.0));
  EXPECT_EQ(after.status, 202) << after.body;
  // The listing held in a variable: a range-for over a member of the temporary json() would
  // outlive that temporary (ASan: heap-use-after-free).
  const auto jobs = http(port, "GET", "/v1/jobs").json();
  for (const auto& j : jobs["items"]) http(port, "DELETE", "/v1/jobs/" + std::to_string(j["id"].get<long long>()));
}

TEST(Fault, FullDiskGives503AndTheServerGoesOnOnceThereIsRoom) {
  TempDir dir;
  const auto db = dir.path() / "full.db";
  ServerProcess server{{db, 1, {"--fault-injection", "--sim", sleeping_sim(dir), "--kill-grace-s", "0.1"}}};
  const int port = server.port();
  const auto trigger = std::filesystem::path(db.string() + ".fail-writes");
  std::ofstream(trigger) << "full";
  const HttpReply full = post_json(port, "/v1/jobs", tiny_spec("full", {}, 30.0));
  EXPECT_EQ(full.status, 503) << full.body;
  EXPECT_FALSE(full.header("retry-after").empty());
  EXPECT_EQ(http(port, "GET", "/healthz").status, 200);
  std::filesystem::remove(trigger);
  EXPECT_EQ(integrity(db), "ok");
  EXPECT_EQ(http(port, "GET", "/v1/jobs").json()["items"].size(), 0u);
  const HttpReply after = post_json(port, "/v1/jobs", tiny_spec("after", {}, 30.0));
  ASSERT_EQ(after.status, 202) << after.body;
  EXPECT_EQ(wait_for_status(port, after.json()["id"], {"running"})["status"], "running");
}

}  // namespace
}  // namespace scree::server::test
