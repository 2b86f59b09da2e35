// The store on a temporary file: migrations, the job life cycle, idempotency, crash recovery
// and the runout query, without HTTP.
#include <gtest/gtest.h>

#include <filesystem>
#include <tuple>

#include "store/calibration_store.hpp"
#include "store/experiment_store.hpp"
#include "store/job_store.hpp"
#include "store/migrations.hpp"
#include "store/result_store.hpp"
#include "store/spec_hash.hpp"
#include "store/store.hpp"

namespace scree::server {
namespace {

struct TempDb {
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("scree-store-test-" + std::to_string(::getpid()) + "-" +
                                                ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDb() { std::filesystem::create_directories(dir); }
  ~TempDb() { std::filesystem::remove_all(dir); }
  std::string path() const { return (dir / "t.db").string(); }
};

NewJob job(const std::string& name, double large_kg, double small_kg, std::optional<std::string> key = {}) {
  return {name,
          "{\"name\":\"" + name + "\"}",
          "sha-" + name,
          std::move(key),
          {"t1"},
          {{"large", large_kg}, {"small", small_kg}},
          "",
          {},
          std::nullopt};
}

TEST(Store, MigratesToTheCurrentVersionAndReopens) {
  TempDb t;
  { Store s(t.path()); }
  Store s(t.path());
  const int version = s.read([](Db& db) {
    Statement q = db.prepare("PRAGMA user_version");
    q.step();
    return static_cast<int>(q.int64(0));
  });
  EXPECT_EQ(version, schema_version());
}

TEST(Store, JobLifeCycleAndRecovery) {
  TempDb t;
  Store s(t.path());
  const auto a = s.write([](Db& db) { return insert_job(db, job("a", 1, 2), "2024-01-01T00:00:00.000Z"); });
  const auto b = s.write([](Db& db) { return insert_job(db, job("b", 1, 1), "2024-01-01T00:00:01.000Z"); });
  EXPECT_EQ(a.status, InsertStatus::created);
  const auto claimed = s.write([](Db& db) { return claim_next_job(db, "2024-01-01T00:00:02.000Z"); });
  ASSERT_TRUE(claimed);
  EXPECT_EQ(claimed->id, a.id);         // oldest first
  EXPECT_EQ(claimed->queued_after, 1);  // b still waits (the worker pool sizes threads by it)
  // A crash now: recovery puts the running job back in the queue.
  EXPECT_EQ(s.write([](Db& db) { return requeue_running(db, kJobs, "2024-01-01T00:00:03.000Z"); }), 1);
  auto counts = s.read([](Db& db) { return count_by_status(db, kJobs); });
  EXPECT_EQ(counts["queued"], 2);
  EXPECT_EQ(counts["running"], 0);
  // Cancel of a queued job is immediate; of a final job, refused.
  EXPECT_EQ(s.write([&](Db& db) { return request_cancel(db, kJobs, b.id, "t"); }).outcome, CancelOutcome::cancelled);
  EXPECT_EQ(s.write([&](Db& db) { return request_cancel(db, kJobs, b.id, "t"); }).outcome,
            CancelOutcome::already_final);
  EXPECT_EQ(s.write([&](Db& db) { return request_cancel(db, kJobs, 999, "t"); }).outcome, CancelOutcome::not_found);
}

TEST(Store, IdempotencyKeyReplaysSameBodyAndFlagsAnother) {
  TempDb t;
  Store s(t.path());
  const auto first = s.write([](Db& db) { return insert_job(db, job("a", 1, 2, "k1"), "t"); });
  const auto again = s.write([](Db& db) { return insert_job(db, job("a", 1, 2, "k1"), "t"); });
  const auto other = s.write([](Db& db) { return insert_job(db, job("b", 1, 2, "k1"), "t"); });
  EXPECT_EQ(again.status, InsertStatus::replayed);
  EXPECT_EQ(again.id, first.id);
  EXPECT_EQ(other.status, InsertStatus::key_conflict);
  EXPECT_EQ(s.read([](Db& db) { return count_by_status(db, kJobs); })["queued"], 1);
}

TEST(Store, RunoutFiltersBySpeciesFractionAndSorts) {
  TempDb t;
  Store s(t.path());
  // Three finished jobs with large-species fractions 0.2, 0.5, 0.8 and x95 3, 1, 2 m.
  const double large[] = {1, 5, 8}, small[] = {4, 5, 2}, x95[] = {3, 1, 2};
  for (int i = 0; i < 3; ++i) {
    s.write([&](Db& db) {
      const auto id = insert_job(db, job("j" + std::to_string(i), large[i], small[i]), "t").id;
      claim_next_job(db, "t");
      store_result(db, id,
                   {{"runout", {{"front_x_m", x95[i] + 0.1}, {"x95_m", x95[i]}, {"x99_m", x95[i] + 0.05}}},
                    {"series", {{"t_s", {0.0, 0.1}}, {"front_x_m", {nullptr, 1.0}}}}},
                   "t");
      complete_job(db, id, "succeeded", std::nullopt, "t");
    });
  }
  RunoutFilter f;
  f.species = "large";
  f.min_fraction = 0.3;
  f.sort_column = "x95_m";
  f.descending = false;
  const auto rows = s.read([&](Db& db) { return query_runout(db, f); });
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(*rows[0].x95_m, 1.0);
  EXPECT_DOUBLE_EQ(*rows[1].x95_m, 2.0);
  EXPECT_NEAR(rows[0].species_fraction.at("large"), 0.5, 1e-12);
  const auto series_rows = s.read([](Db& db) {
    Statement q = db.prepare("SELECT count(*) FROM series");
    q.step();
    return q.int64(0);
  });
  EXPECT_EQ(series_rows, 6);
}

}  // namespace
}  // namespace scree::server

namespace scree::server {
namespace {

TEST(CalibrationStore, SpecHashIgnoresNameAndTagsButNotTheSeed) {
  const nlohmann::json a = {{"name", "a"}, {"tags", {"x"}}, {"run", {{"seed", 1}}}};
  nlohmann::json b = a;
  b["name"] = "b";
  b["tags"] = {"y", "z"};
  EXPECT_EQ(spec_hash(a), spec_hash(b));
  b["run"]["seed"] = 2;
  EXPECT_NE(spec_hash(a), spec_hash(b));
}

TEST(CalibrationStore, CacheLookupCancelAndRecovery) {
  TempDb t;
  Store s(t.path());
  const std::string now = "2024-01-01T00:00:00.000Z";
  NewJob first = job("sim", 1, 1);
  first.spec_hash = "h1";
  NewJob second = job("sim-again", 1, 1);
  second.spec_hash = "h1";
  const auto j1 = s.write([&](Db& db) { return insert_job(db, first, now); });
  // A queued job is found (to be waited for) until a succeeded one exists.
  auto hit = s.read([](Db& db) { return find_job_by_spec_hash(db, "h1"); });
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->id, j1.id);
  EXPECT_EQ(hit->status, "queued");
  const auto j2 = s.write([&](Db& db) { return insert_job(db, second, now); });
  s.write([&](Db& db) {
    claim_next_job(db, now);  // j1
    claim_next_job(db, now);  // j2
    complete_job(db, j2.id, "succeeded", std::nullopt, now);
  });
  hit = s.read([](Db& db) { return find_job_by_spec_hash(db, "h1"); });
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->id, j2.id);
  EXPECT_EQ(hit->status, "succeeded");
  EXPECT_FALSE(s.read([](Db& db) { return find_job_by_spec_hash(db, "h2"); }));

  // Two calibrations share j1 (running); cancelling one leaves j1 to the other.
  const auto experiment = s.write([&](Db& db) {
    return insert_experiment(db, {0, "e", "lab", "2024-01-01", 1.0, "{}", now, {}});
  });
  const auto c1 = s.write([&](Db& db) {
    return insert_calibration(db, {"c1", experiment, "{}", "r1", std::string("k"), {}}, now);
  });
  const auto c2 = s.write([&](Db& db) {
    return insert_calibration(db, {"c2", experiment, "{}", "r2", std::nullopt, {}}, now);
  });
  EXPECT_EQ(s.write([&](Db& db) {
               return insert_calibration(db, {"c1", experiment, "{}", "r1", std::string("k"), {}}, now);
             }).status,
            InsertStatus::replayed);
  EXPECT_EQ(s.write([&](Db& db) {
               return insert_calibration(db, {"c1", experiment, "{}", "other", std::string("k"), {}}, now);
             }).status,
            InsertStatus::key_conflict);
  s.write([&](Db& db) {
    EXPECT_EQ(claim_next_calibration(db, now)->id, c1.id);
    EXPECT_EQ(claim_next_calibration(db, now)->id, c2.id);
    link_calibration_job(db, c1.id, j1.id);
    link_calibration_job(db, c1.id, j1.id);  // idempotent
    link_calibration_job(db, c1.id, j2.id);
    link_calibration_job(db, c2.id, j1.id);
  });
  EXPECT_EQ(s.read([&](Db& db) { return calibration_job_ids(db, c1.id); }), (std::vector<std::int64_t>{j1.id, j2.id}));
  const auto cancel1 = s.write([&](Db& db) { return request_calibration_cancel(db, c1.id, now); });
  EXPECT_EQ(cancel1.outcome, CancelOutcome::cancel_requested);
  EXPECT_TRUE(cancel1.jobs_to_cancel.empty());  // j1 is c2's too; j2 has finished
  EXPECT_TRUE(s.read([&](Db& db) { return calibration_cancel_requested(db, c1.id); }));
  const auto cancel2 = s.write([&](Db& db) { return request_calibration_cancel(db, c2.id, now); });
  EXPECT_EQ(cancel2.jobs_to_cancel, std::vector<std::int64_t>{j1.id});  // c1 is being cancelled

  // A crash: c1 (cancel pending) ends cancelled, c2 too; a plain running one is queued again.
  const auto c3 = s.write([&](Db& db) {
    return insert_calibration(db, {"c3", experiment, "{}", "r3", std::nullopt, {}}, now);
  });
  s.write([&](Db& db) { claim_next_calibration(db, now); });
  EXPECT_EQ(s.write([&](Db& db) { return requeue_running(db, kCalibrations, now); }), 1);
  EXPECT_EQ(s.read([&](Db& db) { return find_calibration(db, c1.id); })->status, "cancelled");
  const auto again = s.read([&](Db& db) { return find_calibration(db, c3.id); });
  EXPECT_EQ(again->status, "queued");
  EXPECT_EQ(again->attempts, 1);
  // The runner's outcome; a finished calibration cannot be cancelled.
  s.write([&](Db& db) {
    claim_next_calibration(db, now);
    complete_calibration(db, c3.id, {"succeeded", std::nullopt, "{\"kind\":\"named\"}", "{}", "# r", "{}"}, now);
  });
  const auto done = s.read([&](Db& db) { return find_calibration(db, c3.id); });
  EXPECT_EQ(done->status, "succeeded");
  EXPECT_EQ(done->attempts, 2);
  EXPECT_EQ(done->progress.stage, std::optional<std::string>("done"));
  EXPECT_EQ(s.read([&](Db& db) { return find_calibration_report(db, c3.id); })->report_markdown, "# r");
  EXPECT_EQ(s.write([&](Db& db) { return request_calibration_cancel(db, c3.id, now); }).outcome,
            CancelOutcome::already_final);
}

}  // namespace
}  // namespace scree::server

namespace scree::server {
namespace {

TEST(CalibrationStore, OlderJobsGetTheirSpecHashAtStart) {
  TempDb t;
  Store s(t.path());
  const auto old = s.write([](Db& db) { return insert_job(db, job("old", 1, 1), "2024-01-01T00:00:00.000Z"); });
  EXPECT_FALSE(s.read([](Db& db) { return find_job_by_spec_hash(db, spec_hash(nlohmann::json{{"name", "other"}})); }));
  EXPECT_EQ(s.write([](Db& db) { return backfill_spec_hashes(db); }), 1);
  EXPECT_EQ(s.write([](Db& db) { return backfill_spec_hashes(db); }), 0);
  // {"name":"old"} without its name is the same simulation as {"name":"other"}.
  const auto hit = s.read([](Db& db) {
    return find_job_by_spec_hash(db, spec_hash(nlohmann::json{{"name", "other"}}));
  });
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->id, old.id);
}

}  // namespace
}  // namespace scree::server

namespace scree::server {
namespace {

TEST(Statement, ReadsColumnsByNameWhateverTheirOrder) {
  TempDb t;
  Store s(t.path());
  const auto [a, b, c] = s.read([](Db& db) {
    Statement q = db.prepare("SELECT 'x' AS label, 2.5 AS value_m, NULL AS missing");
    q.step();
    return std::tuple{q.text("label"), q.real("value_m"), q.opt_text("missing")};
  });
  EXPECT_EQ(a, "x");
  EXPECT_DOUBLE_EQ(b, 2.5);
  EXPECT_FALSE(c.has_value());
  // The same names, the columns in another order, give the same values.
  const double value = s.read([](Db& db) {
    Statement q = db.prepare("SELECT NULL AS missing, 2.5 AS value_m, 'x' AS label");
    q.step();
    return q.real("value_m");
  });
  EXPECT_DOUBLE_EQ(value, 2.5);
  EXPECT_THROW(s.read([](Db& db) {
    Statement q = db.prepare("SELECT 1 AS one");
    q.step();
    return q.int64("two");
  }),
               std::logic_error);
}

}  // namespace
}  // namespace scree::server
