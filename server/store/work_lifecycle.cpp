#include "store/work_lifecycle.hpp"

namespace scree::server {

bool is_work_status(const std::string& s) {
  for (const char* k : kWorkStatuses)
    if (s == k) return true;
  return false;
}

namespace {

// SQL text from fixed fragments; table and column names come from WorkTable constants only.
std::string sql(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (std::string_view p : parts) out += p;
  return out;
}

}  // namespace

void read_work_row(const Statement& s, WorkRow& row) {
  row.id = s.int64("id");
  row.name = s.text("name");
  row.status = s.text("status");
  row.created_at = s.text("created_at");
  row.updated_at = s.text("updated_at");
  row.started_at = s.opt_text("started_at");
  row.finished_at = s.opt_text("finished_at");
  row.attempts = static_cast<int>(s.int64("attempts"));
  row.cancel_requested = s.int64("cancel_requested") != 0;
  row.error = s.opt_text("error");
  row.revision = s.int64("revision");
  row.owner = s.opt_text("owner_name");
}

std::optional<Owner> find_owner(Db& db, std::string_view table, std::int64_t id) {
  Statement s = db.prepare(sql({"SELECT owner_key, owner_name FROM ", table, " WHERE id = ?1"}));
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return Owner{s.opt_text("owner_key"), s.opt_text("owner_name")};
}

std::optional<InsertOutcome> find_idempotent(Db& db, const WorkTable& t, const std::optional<std::string>& key,
                                             const std::string& body_sha256, const Owner& owner) {
  if (!key) return std::nullopt;
  Statement s = db.prepare(
      sql({"SELECT id, owner_key, ", t.body_sha256, " AS body_sha256 FROM ", t.table, " WHERE idempotency_key = ?1"}));
  s.bind(1, *key);
  if (!s.step()) return std::nullopt;
  const std::int64_t id = s.int64("id");
  if (s.opt_text("owner_key") != owner.key_sha256) return InsertOutcome{InsertStatus::other_owner, id};
  const bool same = s.text("body_sha256") == body_sha256;
  return InsertOutcome{same ? InsertStatus::replayed : InsertStatus::key_conflict, id};
}

std::optional<std::int64_t> claim_next(Db& db, const WorkTable& t, const std::string& now) {
  Statement s = db.prepare(sql({"UPDATE ", t.table,
                                " SET status = 'running', started_at = ?1, updated_at = ?1, attempts = attempts + 1, "
                                "error = NULL, revision = revision + 1, ",
                                t.claim_reset, " WHERE id = (SELECT id FROM ", t.table,
                                " WHERE status = 'queued' ORDER BY ", t.claim_order, " LIMIT 1) RETURNING id"}));
  s.bind(1, now);
  if (!s.step()) return std::nullopt;
  const std::int64_t id = s.int64("id");
  s.run();
  return id;
}

void complete_running(Db& db, const WorkTable& t, std::int64_t id, const std::string& status,
                      const std::optional<std::string>& error, const std::string& now, std::string_view extra_set,
                      const std::function<void(Statement&)>& bind_extra) {
  Statement s =
      db.prepare(sql({"UPDATE ", t.table,
                      " SET status = CASE WHEN cancel_requested = 1 THEN 'cancelled' ELSE ?2 END, "
                      "error = CASE WHEN cancel_requested = 1 THEN NULL ELSE ?3 END, "
                      "finished_at = CASE WHEN ?2 = 'queued' AND cancel_requested = 0 THEN NULL ELSE ?4 END, ",
                      extra_set, extra_set.empty() ? "" : ", ",
                      "updated_at = ?4, revision = revision + 1 WHERE id = ?1 AND status = 'running'"}));
  s.bind(1, id).bind(2, status).bind(3, error).bind(4, now);
  if (bind_extra) bind_extra(s);
  s.run();
}

CancelResult request_cancel(Db& db, const WorkTable& t, std::int64_t id, const std::string& now) {
  Statement q = db.prepare(
      sql({"SELECT status, (", t.runs_while_queued, ") AS runs_while_queued FROM ", t.table, " WHERE id = ?1"}));
  q.bind(1, id);
  if (!q.step()) return {CancelOutcome::not_found, ""};
  const std::string status = q.text("status");
  if (status == "queued" && q.int64("runs_while_queued") == 0) {
    Statement u = db.prepare(sql({"UPDATE ", t.table,
                                  " SET status = 'cancelled', cancel_requested = 1, finished_at = ?2, updated_at = ?2, "
                                  "revision = revision + 1 WHERE id = ?1"}));
    u.bind(1, id).bind(2, now);
    u.run();
    return {CancelOutcome::cancelled, status};
  }
  if (status == "running" || status == "queued") {
    Statement u = db.prepare(
        sql({"UPDATE ", t.table, " SET cancel_requested = 1, updated_at = ?2, revision = revision + 1 WHERE id = ?1"}));
    u.bind(1, id).bind(2, now);
    u.run();
    return {CancelOutcome::cancel_requested, status};
  }
  return {CancelOutcome::already_final, status};
}

int requeue_running(Db& db, const WorkTable& t, const std::string& now) {
  Statement c = db.prepare(sql({"UPDATE ", t.table,
                                " SET status = 'cancelled', finished_at = ?1, updated_at = ?1, revision = revision + 1 "
                                "WHERE status = 'running' AND cancel_requested = 1"}));
  c.bind(1, now);
  c.run();
  Statement s = db.prepare(sql({"UPDATE ", t.table,
                                " SET status = 'queued', started_at = NULL, updated_at = ?1, revision = revision + 1 "
                                "WHERE status = 'running'"}));
  s.bind(1, now);
  s.run();
  return db.changes();
}

std::map<std::string, std::int64_t> count_by_status(Db& db, const WorkTable& t) {
  std::map<std::string, std::int64_t> out;
  for (const char* k : kWorkStatuses) out[k] = 0;
  Statement s = db.prepare(sql({"SELECT status, count(*) AS n FROM ", t.table, " GROUP BY status"}));
  while (s.step()) out[s.text("status")] = s.int64("n");
  return out;
}

}  // namespace scree::server
