// Crash safety at random points: the server is killed with SIGKILL hundreds of times at random
// moments — while clients submit jobs and calibrations, while workers claim jobs and write
// results, while the calibration runner queues its jobs, during migrations of an old database —
// and afterwards every accepted job (202 received) has finished with its result, none is
// duplicated, and PRAGMA integrity_check is ok. The runs are a stand-in for scree-sim that
// writes a result in tens of milliseconds, so that claims and result writes happen all the time.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <set>
#include <thread>

#include "server_harness.hpp"
#include "store/db.hpp"
#include "store/migrations.hpp"
#include "support/experiment_doc.hpp"

namespace scree::server::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// scree-sim run SPEC --out OUT ...: one progress line, 30-90 ms of "work", a result document.
std::string quick_sim(const TempDir& dir) {
  const auto path = dir.path() / "quick-sim";
  std::ofstream(path) << "#!/bin/sh\n"
                         "echo '{\"phase\":\"flowing\",\"fraction\":0.5,\"time_s\":0.1,\"end_time_s\":0.2}'\n"
                         "sleep 0.0$(( 3 + $$ % 7 ))\n"
                         "printf '{\"runout\":{\"front_x_m\":1.5,\"x95_m\":1.2,\"x99_m\":1.4},"
                         "\"stats\":{\"particles_moving\":3,\"wall_s\":0.05},"
                         "\"series\":{\"t_s\":[0,0.1],\"front_x_m\":[0,1.5]}}' > \"$4\"\n";
  fs::permissions(path, fs::perms::owner_all);
  return path.string();
}

// What the clients were told: the job id of each Idempotency-Key answered 202.
struct Ledger {
  std::mutex mutex;
  std::map<std::string, long long> accepted;  // key -> job or calibration id
  std::set<std::string> sent;                 // every key sent at least once
  int next = 0, calibrations = 0;
};

// Submits until the server goes away or `new_keys` new submissions were sent: keys not yet
// acknowledged first (the retry a client makes after a lost answer), then new ones; a few of
// them calibrations.
void submit_until_gone(int port, Ledger& ledger, int new_keys, const nlohmann::json& calibration) {
  std::mt19937 rng(static_cast<unsigned>(port));
  for (;;) {
    std::string key;
    {
      std::lock_guard lock(ledger.mutex);
      for (const std::string& k : ledger.sent)
        if (!ledger.accepted.count(k)) {
          key = k;
          break;
        }
      if (key.empty() && new_keys > 0) {
        --new_keys;
        const bool calibrate = ledger.calibrations < 4 && rng() % 16 == 0;
        ledger.calibrations += calibrate;
        key = (calibrate ? "cal-" : "job-") + std::to_string(ledger.next++);
      }
      if (key.empty()) return;
      ledger.sent.insert(key);
    }
    try {
      const bool is_calibration = key.rfind("cal-", 0) == 0;
      const HttpReply r = is_calibration ? post_json(port, "/v1/calibrations", calibration, {{"Idempotency-Key", key}})
                                         : post_json(port, "/v1/jobs", tiny_spec("crash-" + key, {"crash"}, 0.2),
                                                     {{"Idempotency-Key", key}});
      if (r.status == 202) {
        std::lock_guard lock(ledger.mutex);
        ledger.accepted[key] = r.json()["id"].get<long long>();
      }
    } catch (const std::exception&) {
      return;  // killed: the answer may be lost, the key is retried after the restart
    }
  }
}

// Starts scree-server on `db` and kills it after `after_ms`, listening or not (for migrations).
void kill_during_startup(const fs::path& db, int after_ms) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null_fd = ::open("/dev/null", O_WRONLY);
    ::dup2(null_fd, STDOUT_FILENO);
    ::dup2(null_fd, STDERR_FILENO);
    ::execl(SCREE_SERVER_PATH, SCREE_SERVER_PATH, "--db", db.c_str(), "--listen", "127.0.0.1:0", "--workers", "1",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(after_ms));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
}

// A database of schema version 3 with some jobs, for kills during its migration.
void make_old_database(const fs::path& db) {
  Db old(db.string(), false);
  migrate(old, 3);
  Transaction tx(old);
  for (int i = 0; i < 50; ++i)
    old.exec_script(
        "INSERT INTO jobs (name, status, spec, spec_sha256, created_at, updated_at) VALUES "
        "('old', 'succeeded', '{}', 'x', '2024-01-01T00:00:00.000Z', '2024-01-01T00:00:00.000Z')");
  tx.commit();
}

std::string integrity(const fs::path& db) {
  Db d(db.string(), true);
  Statement s = d.prepare("PRAGMA integrity_check");
  s.step();
  return s.text(0);
}

TEST(CrashSafety, KilledAtRandomMomentsHundredsOfTimesNoAcceptedJobIsLostOrDuplicated) {
  TempDir dir;
  const fs::path db = dir.path() / "crash.db";
  const std::vector<std::string> args = {"--sim", quick_sim(dir), "--kill-grace-s", "0.1"};
  Ledger ledger;
  nlohmann::json calibration;
  {
    ServerProcess first{{db, 2, args}};
    const HttpReply exp = post_json(first.port(), "/v1/experiments", ::scree::test::experiment_doc());
    ASSERT_EQ(exp.status, 201) << exp.body;
    calibration = {{"experiment_id", exp.json()["id"]},
                   {"base", tiny_spec("crash-base", {}, 0.2)},
                   {"candidates", {"rolling_resistance"}},
                   {"seeds", 2}};
  }
  const fs::path old_db = dir.path() / "old.db";
  make_old_database(old_db);

  std::mt19937 rng(20261217);
  const auto started = Clock::now();
  int kills = 0, migration_kills = 0;
  while (kills < 100 || (kills < 300 && Clock::now() - started < std::chrono::seconds(30))) {
    if (kills % 10 == 9) {  // during a migration (or just before, or just after, it)
      kill_during_startup(old_db, static_cast<int>(rng() % 40));
      ++migration_kills;
      ++kills;
      continue;
    }
    ServerProcess server{{db, 2, args}};
    const int new_keys = static_cast<int>(rng() % 3);
    std::thread client([&] { submit_until_gone(server.port(), ledger, new_keys, calibration); });
    std::this_thread::sleep_for(std::chrono::milliseconds(rng() % 250));
    server.kill9();
    ++kills;
    client.join();
  }
  ASSERT_GE(kills, 100);

  // A last start: every key a client sent is retried (a client whose answer was lost does so),
  // then everything accepted runs to the end.
  ServerProcess server{{db, 2, args}};
  const int port = server.port();
  submit_until_gone(port, ledger, 0, calibration);
  EXPECT_EQ(ledger.accepted.size(), ledger.sent.size());
  std::set<long long> job_ids;
  for (const auto& [key, id] : ledger.accepted) {
    if (key.rfind("cal-", 0) == 0) {
      const auto c = http(port, "GET", "/v1/calibrations/" + std::to_string(id));
      EXPECT_EQ(c.status, 200) << key;
      continue;
    }
    EXPECT_TRUE(job_ids.insert(id).second) << "two keys got job " << id;
    const nlohmann::json job = wait_for_status(port, id, {"succeeded", "failed", "cancelled"}, 60.0);
    EXPECT_EQ(job["status"], "succeeded") << key << ": " << job.dump();
    EXPECT_EQ(job["name"], "crash-" + key);
    EXPECT_EQ(http(port, "GET", "/v1/jobs/" + std::to_string(id) + "/result").status, 200) << key;
  }
  // No job twice: the jobs of the clients are exactly the accepted ones.
  const auto listed = http(port, "GET", "/v1/jobs?tag=crash&limit=500").json()["items"];
  EXPECT_EQ(listed.size(), job_ids.size());
  for (const auto& j : listed) EXPECT_EQ(job_ids.count(j["id"].get<long long>()), 1u) << j.dump();
  // Calibrations end too (their stand-in results carry no deposit: failed is a final state).
  for (const auto& [key, id] : ledger.accepted)
    if (key.rfind("cal-", 0) == 0) {
      const auto deadline = Clock::now() + std::chrono::seconds(60);
      nlohmann::json c;
      do {
        c = http(port, "GET", "/v1/calibrations/" + std::to_string(id)).json();
      } while (c["status"] != "succeeded" && c["status"] != "failed" && Clock::now() < deadline &&
               (std::this_thread::sleep_for(std::chrono::milliseconds(100)), true));
      EXPECT_TRUE(c["status"] == "succeeded" || c["status"] == "failed") << c.dump();
    }
  EXPECT_EQ(server.terminate(), 0);
  EXPECT_EQ(integrity(db), "ok");

  // The old database, killed during its migrations, migrates and keeps its rows.
  {
    ServerProcess migrated{{old_db, 1, args}};
    EXPECT_EQ(http(migrated.port(), "GET", "/v1/jobs?limit=500").json()["items"].size(), 50u);
  }
  EXPECT_EQ(integrity(old_db), "ok");
  // Runs killed with the server leave no working directories behind once it is restarted.
  std::size_t stale = 0;
  // (DB.work/checkpoints/ is not a run directory: it keeps the checkpoints runs resume from.)
  for (const auto& entry : fs::directory_iterator(fs::path(db.string() + ".work")))
    stale += entry.is_directory() && entry.path().filename() != "checkpoints";
  EXPECT_EQ(stale, 0u);
  std::cout << kills << " kills (" << migration_kills << " during migrations), " << ledger.accepted.size()
            << " accepted submissions\n";
}

}  // namespace
}  // namespace scree::server::test
