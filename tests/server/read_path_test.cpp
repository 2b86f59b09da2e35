// The read path under load: prepared statements cached per connection, reads that never wait for
// the writer, and the read cache (answers kept until the next write, ETags and 304).
#include <gtest/gtest.h>

#include <sqlite3.h>

#include <chrono>
#include <thread>

#include "api/read_cache.hpp"
#include "store/job_store.hpp"
#include "store/store.hpp"
#include "support/temp_dir.hpp"

namespace scree::server {
namespace {

using Clock = std::chrono::steady_clock;

int prepared_statements(Db& db) {
  int n = 0;
  for (sqlite3_stmt* s = sqlite3_next_stmt(db.handle(), nullptr); s; s = sqlite3_next_stmt(db.handle(), s)) ++n;
  return n;
}

TEST(StatementCache, TheSameSqlIsPreparedOnceAndNestedUseStillWorks) {
  scree::test::TempDir dir;
  Db db((dir.path() / "s.db").string(), false);
  db.exec_script("CREATE TABLE t (x INTEGER); INSERT INTO t VALUES (1), (2), (3);");
  const auto count = [&] {
    Statement s = db.prepare("SELECT count(*) AS n FROM t WHERE x > ?1");
    s.bind(1, 1);
    s.step();
    return s.int64("n");
  };
  EXPECT_EQ(count(), 2);
  const int after_first = prepared_statements(db);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(count(), 2);
  EXPECT_EQ(prepared_statements(db), after_first);  // reused, bindings cleared each time
  // The same text while it is in use: a second, separate statement.
  Statement outer = db.prepare("SELECT x FROM t ORDER BY x");
  ASSERT_TRUE(outer.step());
  Statement inner = db.prepare("SELECT x FROM t ORDER BY x");
  ASSERT_TRUE(inner.step());
  EXPECT_EQ(outer.int64("x"), 1);
  ASSERT_TRUE(outer.step());
  EXPECT_EQ(outer.int64("x"), 2);
  EXPECT_EQ(inner.int64("x"), 1);
}

TEST(ReadPath, ReadsDoNotWaitForTheWriter) {
  scree::test::TempDir dir;
  Store store((dir.path() / "r.db").string());
  std::thread writer([&] { store.write([](Db&) { std::this_thread::sleep_for(std::chrono::milliseconds(600)); }); });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the writer holds its lock now
  const auto t = Clock::now();
  const auto counts = store.read([](Db& db) { return count_by_status(db, kJobs); });
  const double read_s = std::chrono::duration<double>(Clock::now() - t).count();
  writer.join();
  EXPECT_EQ(counts.at("queued"), 0);
  EXPECT_LT(read_s, 0.2) << "a read waited " << read_s << " s for the writer";
}

Request get(const std::string& path, std::multimap<std::string, std::string> query = {},
            std::map<std::string, std::string> headers = {}) {
  Request r;
  r.method = "GET";
  r.path = path;
  r.query = std::move(query);
  r.headers = std::move(headers);
  return r;
}

TEST(ReadCache, AnswersFromMemoryUntilTheNextWriteAndRevalidatesWithETags) {
  scree::test::TempDir dir;
  Store store((dir.path() / "c.db").string());
  ReadCache cache;
  int computed = 0;
  const auto compute = [&] {
    ++computed;
    return nlohmann::json{{"jobs", store.read([](Db& db) { return count_by_status(db, kJobs).at("queued"); })}};
  };
  const Response a = cache.answer(get("/v1/runout", {{"limit", "5"}}), store, compute);
  const Response b = cache.answer(get("/v1/runout", {{"limit", "5"}}), store, compute);
  EXPECT_EQ(computed, 1);
  EXPECT_EQ(a.body, b.body);
  std::string etag;
  for (const auto& [k, v] : a.headers)
    if (k == "ETag") etag = v;
  ASSERT_FALSE(etag.empty());
  // Another query is another answer.
  cache.answer(get("/v1/runout", {{"limit", "6"}}), store, compute);
  EXPECT_EQ(computed, 2);
  // A client with the ETag gets 304 and no body.
  const Response c = cache.answer(get("/v1/runout", {{"limit", "5"}}, {{"if-none-match", etag}}), store, compute);
  EXPECT_EQ(c.status, 304);
  EXPECT_TRUE(c.body.empty());
  // A write that does not change the answer: recomputed, same ETag, still 304.
  store.write([](Db& db) { db.exec_script("CREATE TABLE unrelated (x)"); });
  const Response d = cache.answer(get("/v1/runout", {{"limit", "5"}}, {{"if-none-match", etag}}), store, compute);
  EXPECT_EQ(computed, 3);
  EXPECT_EQ(d.status, 304);
  // A write that changes it: a new body and ETag.
  store.write([](Db& db) { insert_job(db, NewJob{"j", "{}", "sha", std::nullopt, {}, {}, "", {}, {}}, "t"); });
  const Response e = cache.answer(get("/v1/runout", {{"limit", "5"}}, {{"if-none-match", etag}}), store, compute);
  EXPECT_EQ(e.status, 200);
  EXPECT_EQ(nlohmann::json::parse(e.body)["jobs"], 1);
}

TEST(ReadCache, KeysCannotBeImitatedByParameterBytes) {
  EXPECT_NE(read_cache_key(get("/v1/jobs", {{"a", "1&b=2"}})),
            read_cache_key(get("/v1/jobs", {{"a", "1"}, {"b", "2"}})));
  EXPECT_NE(read_cache_key(get("/v1/jobs", {{"a=1", ""}})), read_cache_key(get("/v1/jobs", {{"a", "1"}})));
  EXPECT_EQ(read_cache_key(get("/v1/jobs", {{"b", "2"}, {"a", "1"}})),
            read_cache_key(get("/v1/jobs", {{"a", "1"}, {"b", "2"}})));
}

}  // namespace
}  // namespace scree::server
