#include "store/calibration_store.hpp"

namespace scree::server {

namespace {

constexpr const char* kColumns =
    "id, name, status, experiment_id, created_at, updated_at, started_at, finished_at, attempts, cancel_requested, "
    "stage, simulations_done, simulations_total, jobs_submitted, cache_hits, verdict, error, revision";

CalibrationRow read_row(const Statement& s) {
  CalibrationRow c;
  c.id = s.int64(0);
  c.name = s.text(1);
  c.status = s.text(2);
  c.experiment_id = s.int64(3);
  c.created_at = s.text(4);
  c.updated_at = s.text(5);
  c.started_at = s.opt_text(6);
  c.finished_at = s.opt_text(7);
  c.attempts = static_cast<int>(s.int64(8));
  c.cancel_requested = s.int64(9) != 0;
  c.progress.stage = s.opt_text(10);
  c.progress.simulations_done = s.int64(11);
  c.progress.simulations_total = s.int64(12);
  c.progress.jobs_submitted = s.int64(13);
  c.progress.cache_hits = s.int64(14);
  c.verdict = s.opt_text(15);
  c.error = s.opt_text(16);
  c.revision = s.int64(17);
  return c;
}

}  // namespace

CalibrationInsertOutcome insert_calibration(Db& db, const NewCalibration& c, const std::string& now) {
  if (c.idempotency_key) {
    Statement s = db.prepare("SELECT id, request_sha256 FROM calibrations WHERE idempotency_key = ?1");
    s.bind(1, *c.idempotency_key);
    if (s.step())
      return {s.text(1) == c.request_sha256 ? CalibrationInsertStatus::replayed : CalibrationInsertStatus::key_conflict,
              s.int64(0)};
  }
  Statement ins = db.prepare(
      "INSERT INTO calibrations (name, status, experiment_id, request, request_sha256, idempotency_key, created_at, "
      "updated_at) VALUES (?1, 'queued', ?2, ?3, ?4, ?5, ?6, ?6)");
  ins.bind(1, c.name).bind(2, c.experiment_id).bind(3, c.request).bind(4, c.request_sha256);
  ins.bind(5, c.idempotency_key).bind(6, now);
  ins.run();
  return {CalibrationInsertStatus::created, db.last_insert_rowid()};
}

std::optional<CalibrationRow> find_calibration(Db& db, std::int64_t id) {
  Statement s = db.prepare(std::string("SELECT ") + kColumns + ", request FROM calibrations WHERE id = ?1");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  CalibrationRow c = read_row(s);
  c.request = s.text(18);
  return c;
}

std::vector<CalibrationRow> list_calibrations(Db& db, const CalibrationFilter& f) {
  Statement s = db.prepare(std::string("SELECT ") + kColumns +
                           " FROM calibrations WHERE (?1 IS NULL OR status = ?1) AND (?2 IS NULL OR experiment_id = ?2)"
                           " AND (?3 IS NULL OR id < ?3) ORDER BY id DESC LIMIT ?4");
  s.bind(1, f.status);
  if (f.experiment_id) s.bind(2, *f.experiment_id);
  if (f.before_id) s.bind(3, *f.before_id);
  s.bind(4, f.limit);
  std::vector<CalibrationRow> out;
  while (s.step()) out.push_back(read_row(s));
  return out;
}

std::optional<ClaimedCalibration> claim_next_calibration(Db& db, const std::string& now) {
  Statement s = db.prepare(
      "UPDATE calibrations SET status = 'running', started_at = ?1, updated_at = ?1, attempts = attempts + 1, "
      "stage = NULL, simulations_done = 0, simulations_total = 0, jobs_submitted = 0, cache_hits = 0, error = NULL, "
      "revision = revision + 1 "
      "WHERE id = (SELECT id FROM calibrations WHERE status = 'queued' ORDER BY id LIMIT 1) RETURNING id, request");
  s.bind(1, now);
  if (!s.step()) return std::nullopt;
  ClaimedCalibration c{s.int64(0), s.text(1)};
  s.run();
  return c;
}

void update_calibration_progress(Db& db, std::int64_t id, const CalibrationProgress& p, const std::string& now) {
  Statement s = db.prepare(
      "UPDATE calibrations SET stage = ?2, simulations_done = ?3, simulations_total = ?4, jobs_submitted = ?5, "
      "cache_hits = ?6, updated_at = ?7, revision = revision + 1 WHERE id = ?1 AND status = 'running'");
  s.bind(1, id).bind(2, p.stage).bind(3, p.simulations_done).bind(4, p.simulations_total);
  s.bind(5, p.jobs_submitted).bind(6, p.cache_hits).bind(7, now);
  s.run();
}

void link_calibration_job(Db& db, std::int64_t calibration_id, std::int64_t job_id) {
  Statement s = db.prepare("INSERT OR IGNORE INTO calibration_jobs (calibration_id, job_id) VALUES (?1, ?2)");
  s.bind(1, calibration_id).bind(2, job_id);
  s.run();
}

std::vector<std::int64_t> calibration_job_ids(Db& db, std::int64_t calibration_id) {
  Statement s = db.prepare("SELECT job_id FROM calibration_jobs WHERE calibration_id = ?1 ORDER BY job_id");
  s.bind(1, calibration_id);
  std::vector<std::int64_t> out;
  while (s.step()) out.push_back(s.int64(0));
  return out;
}

bool calibration_cancel_requested(Db& db, std::int64_t id) {
  Statement s = db.prepare("SELECT cancel_requested FROM calibrations WHERE id = ?1");
  s.bind(1, id);
  return s.step() && s.int64(0) != 0;
}

void complete_calibration(Db& db, std::int64_t id, const CalibrationOutcome& o, const std::string& now) {
  Statement s = db.prepare(
      "UPDATE calibrations SET status = CASE WHEN cancel_requested = 1 THEN 'cancelled' ELSE ?2 END, "
      "error = CASE WHEN cancel_requested = 1 THEN NULL ELSE ?3 END, "
      "finished_at = CASE WHEN ?2 = 'queued' AND cancel_requested = 0 THEN NULL ELSE ?4 END, "
      "started_at = CASE WHEN ?2 = 'queued' AND cancel_requested = 0 THEN NULL ELSE started_at END, "
      "stage = CASE WHEN ?2 = 'succeeded' AND cancel_requested = 0 THEN 'done' ELSE stage END, "
      "verdict = ?5, report = ?6, report_markdown = ?7, report_files = ?8, "
      "updated_at = ?4, revision = revision + 1 WHERE id = ?1 AND status = 'running'");
  s.bind(1, id).bind(2, o.status).bind(3, o.error).bind(4, now);
  s.bind(5, o.verdict).bind(6, o.report).bind(7, o.report_markdown).bind(8, o.report_files);
  s.run();
}

std::optional<CalibrationReportTexts> find_calibration_report(Db& db, std::int64_t id) {
  Statement s = db.prepare("SELECT status, report, report_markdown, report_files FROM calibrations WHERE id = ?1");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return CalibrationReportTexts{s.text(0), s.opt_text(1), s.opt_text(2), s.opt_text(3)};
}

CalibrationCancelResult request_calibration_cancel(Db& db, std::int64_t id, const std::string& now) {
  Statement q = db.prepare("SELECT status FROM calibrations WHERE id = ?1");
  q.bind(1, id);
  if (!q.step()) return {CalibrationCancelOutcome::not_found, "", {}};
  CalibrationCancelResult r;
  r.status = q.text(0);
  if (r.status == "queued") {
    Statement u = db.prepare(
        "UPDATE calibrations SET status = 'cancelled', cancel_requested = 1, finished_at = ?2, updated_at = ?2, "
        "revision = revision + 1 WHERE id = ?1");
    u.bind(1, id).bind(2, now);
    u.run();
    r.outcome = CalibrationCancelOutcome::cancelled;
  } else if (r.status == "running") {
    Statement u = db.prepare(
        "UPDATE calibrations SET cancel_requested = 1, updated_at = ?2, revision = revision + 1 WHERE id = ?1");
    u.bind(1, id).bind(2, now);
    u.run();
    r.outcome = CalibrationCancelOutcome::cancel_requested;
  } else {
    r.outcome = CalibrationCancelOutcome::already_final;
    return r;
  }
  // Its unfinished jobs, unless another unfinished calibration (not being cancelled) waits for them.
  Statement j = db.prepare(
      "SELECT cj.job_id FROM calibration_jobs cj JOIN jobs ON jobs.id = cj.job_id "
      "WHERE cj.calibration_id = ?1 AND jobs.status IN ('queued', 'running') AND NOT EXISTS ("
      "  SELECT 1 FROM calibration_jobs o JOIN calibrations c ON c.id = o.calibration_id "
      "  WHERE o.job_id = cj.job_id AND o.calibration_id <> ?1 AND c.status IN ('queued', 'running') "
      "  AND c.cancel_requested = 0) ORDER BY cj.job_id");
  j.bind(1, id);
  while (j.step()) r.jobs_to_cancel.push_back(j.int64(0));
  return r;
}

int requeue_running_calibrations(Db& db, const std::string& now) {
  Statement c = db.prepare(
      "UPDATE calibrations SET status = 'cancelled', finished_at = ?1, updated_at = ?1, revision = revision + 1 "
      "WHERE status = 'running' AND cancel_requested = 1");
  c.bind(1, now);
  c.run();
  Statement s = db.prepare(
      "UPDATE calibrations SET status = 'queued', started_at = NULL, updated_at = ?1, revision = revision + 1 "
      "WHERE status = 'running'");
  s.bind(1, now);
  s.run();
  return db.changes();
}

}  // namespace scree::server
