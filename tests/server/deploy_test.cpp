// What a real installation relies on: the configuration file, an online backup that restores,
// and upgrades (a newer server migrates an older database; an older one refuses a newer file).
#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "server_harness.hpp"
#include "store/db.hpp"
#include "store/migrations.hpp"
#include "util/sha256.hpp"

namespace scree::server::test {
namespace {

long long pragma_integer(const std::filesystem::path& db_path, const char* pragma) {
  Db db(db_path.string(), true);
  Statement s = db.prepare(pragma);
  s.step();
  return s.int64(0);
}

TEST(Deploy, ConfigFileSetsFlagsAndTheCommandLineWins) {
  TempDir dir;
  const auto config = dir.path() / "scree-server.conf";
  std::ofstream(config) << "# a test configuration\nmax-body-bytes = 2048\nprogress-interval-s = 0.5\n"
                           "listen = 127.0.0.1:1   # overridden by the harness's --listen\n";
  ServerProcess server{{dir.path() / "conf.db", 1, {"--config", config.string()}}};
  // The harness passes --listen 127.0.0.1:0 after the file: the command line won.
  EXPECT_NE(server.port(), 1);
  const std::string big(4096, ' ');
  EXPECT_EQ(http(server.port(), "POST", "/v1/jobs", big, {{"Content-Type", "application/json"}}).status, 413);
  EXPECT_EQ(post_json(server.port(), "/v1/jobs", tiny_spec("fits")).status, 202);
}

TEST(Deploy, BadConfigFileIsRefusedWithFileAndLine) {
  TempDir dir;
  const auto config = dir.path() / "bad.conf";
  std::ofstream(config) << "workers = 2\nworkers = many\nno-such-setting = 1\n";
  std::string err;
  EXPECT_EQ(run_server_to_exit({"--config", config.string(), "--db", (dir.path() / "x.db").string()}, &err), 2);
  EXPECT_NE(err.find(config.string() + ":2/--workers"), std::string::npos) << err;
  EXPECT_NE(err.find(config.string() + ":3/--no-such-setting"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x.db"));  // refused before touching anything
}

TEST(Deploy, OnlineBackupWhileServingRestoresEveryAcceptedJob) {
  TempDir dir;
  const auto db_path = dir.path() / "live.db";
  const auto copy_path = dir.path() / "backup.db";
  std::vector<long long> before;
  {
    ServerProcess server{{db_path, 1}};
    for (int i = 0; i < 5; ++i)
      before.push_back(post_json(server.port(), "/v1/jobs", tiny_spec("b" + std::to_string(i), {}, 30.0))
                           .json()["id"]
                           .get<long long>());
    ASSERT_EQ(wait_for_status(server.port(), before[0], {"running"})["status"], "running");
    // Writers keep going while the backup runs.
    std::atomic<bool> done{false};
    std::thread writer([&] {
      for (int i = 0; !done && i < 200; ++i) post_json(server.port(), "/v1/jobs", tiny_spec("during", {}, 30.0));
    });
    std::string err;
    const int rc = run_server_to_exit({"backup", "--db", db_path.string(), "--out", copy_path.string()}, &err);
    done = true;
    writer.join();
    ASSERT_EQ(rc, 0) << err;
  }
  ASSERT_TRUE(std::filesystem::exists(copy_path));
  EXPECT_FALSE(std::filesystem::exists(copy_path.string() + ".partial"));
  EXPECT_EQ(pragma_integer(copy_path, "PRAGMA user_version"), schema_version());

  // Restore: a server started on the copy knows every job accepted before the backup began.
  ServerProcess restored{{copy_path, 1}};
  for (long long id : before) {
    const HttpReply r = http(restored.port(), "GET", "/v1/jobs/" + std::to_string(id));
    EXPECT_EQ(r.status, 200) << "job " << id << " missing from the restored copy";
  }
  Db db(copy_path.string(), true);
  Statement check = db.prepare("PRAGMA integrity_check");
  check.step();
  EXPECT_EQ(check.text(0), "ok");
}

TEST(Deploy, BackupOfAMissingDatabaseFailsAndWritesNothing) {
  TempDir dir;
  std::string err;
  EXPECT_EQ(
      run_server_to_exit(
          {"backup", "--db", (dir.path() / "none.db").string(), "--out", (dir.path() / "copy.db").string()}, &err),
      1);
  EXPECT_NE(err.find("no database"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "copy.db"));
  EXPECT_EQ(run_server_to_exit({"backup", "--db"}, &err), 2);
}

// Every older schema version: a database written at that version (here: its first version's
// tables, with a queued job as an old server stored it) is migrated by this server, and the old
// job still runs.
TEST(Deploy, NewerServerMigratesAnOlderDatabase) {
  for (int version = 1; version <= schema_version(); ++version) {
    SCOPED_TRACE("from schema version " + std::to_string(version));
    TempDir dir;
    const auto db_path = dir.path() / "old.db";
    const std::string spec = tiny_spec("old-job").dump();
    {
      Db db(db_path.string(), false);
      migrate(db, version);
      Statement ins = db.prepare(
          "INSERT INTO jobs (name, status, spec, spec_sha256, created_at, updated_at) "
          "VALUES ('old-job', 'queued', ?1, ?2, '2026-01-01T00:00:00.000Z', '2026-01-01T00:00:00.000Z')");
      ins.bind(1, spec).bind(2, sha256_hex(spec));
      ins.run();
    }
    ASSERT_EQ(pragma_integer(db_path, "PRAGMA user_version"), version);
    ServerProcess server{{db_path, 1}};
    EXPECT_EQ(pragma_integer(db_path, "PRAGMA user_version"), schema_version());
    EXPECT_EQ(wait_for_status(server.port(), 1, {"succeeded", "failed"})["status"], "succeeded");
  }
}

TEST(Deploy, OlderServerRefusesANewerDatabaseAndLeavesItAlone) {
  TempDir dir;
  const auto db_path = dir.path() / "future.db";
  {
    Db db(db_path.string(), false);
    migrate(db);
    db.exec_script("PRAGMA user_version = " + std::to_string(schema_version() + 1));
  }
  std::string err;
  EXPECT_NE(run_server_to_exit({"--db", db_path.string(), "--listen", "127.0.0.1:0"}, &err), 0);
  EXPECT_NE(err.find("newer than this server"), std::string::npos) << err;
  EXPECT_EQ(pragma_integer(db_path, "PRAGMA user_version"), schema_version() + 1);
}

}  // namespace
}  // namespace scree::server::test
